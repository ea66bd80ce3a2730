// The HTML quality report; see report.h. The page's CSS and script are in report_page.cpp, three.js
// in the generated three_js.cpp (cli/CMakeLists.txt).
#include "cli/report.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <numeric>
#include <set>

#include "cli/report_page.h"
#include "io/atomic_file.h"
#include "mesher/core/quality.h"
#include "mesher/core/topology.h"

namespace geode::cli {
namespace {

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&') o += "&amp;";
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

std::string fmt(double v, const char* f = "%.4g") {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string base64(const void* data, std::size_t n) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = static_cast<const unsigned char*>(data);
  std::string o;
  o.reserve((n + 2) / 3 * 4);
  for (std::size_t i = 0; i < n; i += 3) {
    const std::uint32_t v = (std::uint32_t(p[i]) << 16) | (i + 1 < n ? std::uint32_t(p[i + 1]) << 8 : 0) |
                            (i + 2 < n ? std::uint32_t(p[i + 2]) : 0);
    o += t[(v >> 18) & 63];
    o += t[(v >> 12) & 63];
    o += i + 1 < n ? t[(v >> 6) & 63] : '=';
    o += i + 2 < n ? t[v & 63] : '=';
  }
  return o;
}

// JSON safe inside <script>: "</" cannot end the element early.
std::string script_json(const nlohmann::json& j) {
  std::string s = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string o;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '<' && i + 1 < s.size() && s[i + 1] == '/') { o += "<\\/"; ++i; }
    else o += s[i];
  }
  return o;
}

// Boundary faces (quads of a quad mesh, or hex boundary faces) with the quality of their element,
// sorted by quality ascending, as the 3D view's data.
nlohmann::json view_data(const Mesh& mesh, const std::vector<double>& q, const ReportOptions& opt) {
  std::vector<Quad> faces;
  std::vector<Index> elem;
  if (mesh.num_hexes() > 0) {
    Context ctx;
    ctx.threads = opt.threads;
    BoundaryFaces b = boundary_faces(build_faces(mesh.hexes, ctx));
    faces = std::move(b.quads);
    elem = std::move(b.hex);
  } else {
    faces = mesh.quads;
    elem.resize(faces.size());
    std::iota(elem.begin(), elem.end(), 0);
  }
  std::vector<std::size_t> order(faces.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return q[elem[a]] < q[elem[b]]; });
  const std::size_t shown = std::min(order.size(), opt.max_view_faces);
  Vec3 lo = Vec3::Constant(1e300), hi = -lo;
  std::vector<Index> local(mesh.nodes.size(), kNone);
  std::vector<float> pos;
  std::vector<std::uint32_t> idx;
  std::vector<float> fq;
  for (std::size_t k = 0; k < shown; ++k) {
    for (Index n : faces[order[k]]) {
      if (local[n] == kNone) {
        local[n] = static_cast<Index>(pos.size() / 3);
        const Vec3 p = mesh.nodes.point(n);
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
        pos.insert(pos.end(), {float(p.x()), float(p.y()), float(p.z())});
      }
      idx.push_back(static_cast<std::uint32_t>(local[n]));
    }
    fq.push_back(static_cast<float>(q[elem[order[k]]]));
  }
  const Vec3 c = pos.empty() ? Vec3::Zero() : Vec3(0.5 * (lo + hi));
  for (std::size_t i = 0; i < pos.size(); ++i) pos[i] -= static_cast<float>(c[i % 3]);
  return {{"center", {c.x(), c.y(), c.z()}},
          {"radius", pos.empty() ? 1.0 : 0.5 * (hi - lo).norm()},
          {"faces_total", faces.size()}, {"faces_shown", shown},
          {"positions", base64(pos.data(), pos.size() * 4)},
          {"faces", base64(idx.data(), idx.size() * 4)},
          {"quality", base64(fq.data(), fq.size() * 4)}};
}

// An SVG bar chart of `values` in 20 bins of 0.1 over [-1, 1].
std::string svg_histogram(const std::string& title, const std::vector<double>& values) {
  std::array<std::size_t, 20> bins{};
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    int b = static_cast<int>(std::floor((std::clamp(v, -1.0, 1.0) + 1.0) / 0.1));
    ++bins[std::clamp(b, 0, 19)];
  }
  const std::size_t top = std::max<std::size_t>(1, *std::max_element(bins.begin(), bins.end()));
  const double W = 440, H = 170, x0 = 48, y0 = 20, bw = 18;
  std::string s = "<figure class=\"hist\"><svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
                  fmt(W + 20) + "\" height=\"" + fmt(H + 60) + "\" role=\"img\"><title>" +
                  esc(title) + "</title>";
  s += "<line x1=\"" + fmt(x0) + "\" y1=\"" + fmt(y0 + H) + "\" x2=\"" + fmt(x0 + 20 * bw + 4) +
       "\" y2=\"" + fmt(y0 + H) + "\" stroke=\"#333\"/>";
  for (int b = 0; b < 20; ++b) {
    const double h = H * double(bins[b]) / double(top);
    const double x = x0 + 2 + b * bw;
    s += "<rect class=\"bar\" x=\"" + fmt(x) + "\" y=\"" + fmt(y0 + H - h) + "\" width=\"" +
         fmt(bw - 2) + "\" height=\"" + fmt(h) + "\" fill=\"" + quality_colour(-0.95 + 0.1 * b) +
         "\"><title>[" + fmt(-1.0 + 0.1 * b, "%.1f") + ", " + fmt(-0.9 + 0.1 * b, "%.1f") +
         (b == 19 ? "]" : ")") + ": " + std::to_string(bins[b]) + "</title></rect>";
    if (bins[b] > 0)
      s += "<text x=\"" + fmt(x + bw / 2 - 1) + "\" y=\"" + fmt(y0 + H - h - 3) +
           "\" class=\"count\">" + std::to_string(bins[b]) + "</text>";
  }
  for (int t = 0; t <= 4; ++t) {
    const double x = x0 + 2 + t * 5 * bw;
    s += "<text x=\"" + fmt(x) + "\" y=\"" + fmt(y0 + H + 16) + "\" class=\"tick\">" +
         fmt(-1.0 + 0.5 * t, "%.1f") + "</text>";
  }
  s += "<text x=\"" + fmt(x0 + 10 * bw) + "\" y=\"" + fmt(y0 + H + 36) +
       "\" class=\"axis\">scaled Jacobian</text></svg><figcaption>" + esc(title) + ", " +
       std::to_string(values.size()) + " elements</figcaption></figure>\n";
  return s;
}

std::string histograms(const Mesh& mesh, const std::vector<double>& q) {
  std::string s = "<section id=\"histograms\"><h2>Scaled Jacobian per block</h2>\n";
  if (mesh.num_hexes() == 0) return s + svg_histogram("all quads", q) + "</section>\n";
  std::vector<std::vector<double>> per(mesh.blocks.size());
  for (Index h = 0; h < mesh.num_hexes(); ++h) per[mesh.hex_block[h]].push_back(q[h]);
  for (std::size_t b = 0; b < per.size(); ++b) {
    const Block& bl = mesh.blocks[b];
    s += svg_histogram("block " + std::to_string(bl.id) + (bl.name.empty() ? "" : " " + bl.name) +
                           (bl.scheme.empty() ? "" : " (" + bl.scheme + ")"),
                       per[b]);
  }
  return s + "</section>\n";
}

// The CAD entities an element touches: its volume, and the faces, curves and vertices owning its
// nodes.
std::string cad_owner(const Mesh& mesh, const std::vector<Index>& nodes, Index volume, Index face) {
  std::map<OwnerDim, std::set<Index>> by;
  for (Index n : nodes)
    if (mesh.nodes.owner_dim[n] != OwnerDim::kVolume && mesh.nodes.owner_dim[n] != OwnerDim::kNone &&
        mesh.nodes.owner_id[n] != kNone)
      by[mesh.nodes.owner_dim[n]].insert(mesh.nodes.owner_id[n]);
  if (face != kNone) by[OwnerDim::kSurface].insert(face);
  std::string s = volume != kNone ? "volume " + std::to_string(volume) : "";
  const std::pair<OwnerDim, const char*> kinds[] = {
      {OwnerDim::kSurface, "face"}, {OwnerDim::kCurve, "curve"}, {OwnerDim::kVertex, "vertex"}};
  for (const auto& [dim, name] : kinds) {
    if (!by.count(dim)) continue;
    if (!s.empty()) s += "; ";
    s += std::string(name) + (by[dim].size() > 1 ? "s " : " ");
    bool first = true;
    for (Index id : by[dim]) { s += (first ? "" : ", ") + std::to_string(id); first = false; }
  }
  return s.empty() ? "unknown (no owners in the file)" : s;
}

std::string worst_table(const Mesh& mesh, const std::vector<double>& q, std::size_t k) {
  const bool hexes = mesh.num_hexes() > 0;
  std::vector<Index> order(q.size());
  std::iota(order.begin(), order.end(), 0);
  k = std::min(k, order.size());
  std::partial_sort(order.begin(), order.begin() + k, order.end(),
                    [&](Index a, Index b) { return q[a] < q[b] || (q[a] == q[b] && a < b); });
  std::string s = "<section id=\"worst\"><h2>Worst " + std::to_string(k) +
                  (hexes ? " hexes" : " quads") + "</h2>\n<p class=\"note\">Click a row to aim "
                  "the 3D view at the element.</p>\n<table class=\"data\"><thead><tr><th>" +
                  (hexes ? "hex" : "quad") + "</th><th>scaled Jacobian</th><th>" +
                  (hexes ? "block" : "CAD face") + "</th><th>centroid x</th><th>y</th><th>z</th>"
                  "<th>CAD owner</th></tr></thead><tbody>\n";
  for (std::size_t r = 0; r < k; ++r) {
    const Index e = order[r];
    std::vector<Index> nodes;
    Vec3 c = Vec3::Zero();
    Index volume = kNone, face = kNone;
    std::string where;
    if (hexes) {
      nodes.assign(mesh.hexes[e].begin(), mesh.hexes[e].end());
      const Block& b = mesh.blocks[mesh.hex_block[e]];
      volume = b.volume;
      where = std::to_string(b.id) + (b.name.empty() ? "" : " " + esc(b.name));
    } else {
      nodes.assign(mesh.quads[e].begin(), mesh.quads[e].end());
      face = mesh.quad_face.empty() ? kNone : mesh.quad_face[e];
      where = face == kNone ? "-" : std::to_string(face);
    }
    for (Index n : nodes) c += mesh.nodes.point(n) / double(nodes.size());
    s += "<tr data-x=\"" + fmt(c.x(), "%.9g") + "\" data-y=\"" + fmt(c.y(), "%.9g") +
         "\" data-z=\"" + fmt(c.z(), "%.9g") + "\"><td>" + std::to_string(e) +
         "</td><td style=\"background:" + quality_colour(q[e]) + "\">" + fmt(q[e], "%.4f") +
         "</td><td>" + where + "</td><td>" + fmt(c.x()) + "</td><td>" + fmt(c.y()) + "</td><td>" +
         fmt(c.z()) + "</td><td>" + esc(cad_owner(mesh, nodes, volume, face)) + "</td></tr>\n";
  }
  return s + "</tbody></table></section>\n";
}

}  // namespace

std::string quality_colour(double sj) {
  struct Stop { double at; int r, g, b; };
  static const Stop stops[] = {{-1.0, 0x5e, 0x1f, 0x7a}, {0.0, 0xb2, 0x18, 0x2b},
                               {0.2, 0xef, 0x65, 0x48}, {0.4, 0xfd, 0xae, 0x61},
                               {0.6, 0xfe, 0xe0, 0x8b}, {0.8, 0xa6, 0xd9, 0x6a},
                               {1.0, 0x1a, 0x98, 0x50}};
  const double v = std::isfinite(sj) ? std::clamp(sj, -1.0, 1.0) : -1.0;
  std::size_t i = 0;
  while (i + 2 < std::size(stops) && v > stops[i + 1].at) ++i;
  const Stop &a = stops[i], &b = stops[i + 1];
  const double t = (v - a.at) / (b.at - a.at);
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", int(std::lround(a.r + t * (b.r - a.r))),
                int(std::lround(a.g + t * (b.g - a.g))), int(std::lround(a.b + t * (b.b - a.b))));
  return buf;
}

bool report_has_3d_view() { return std::strlen(three_js()) > 0; }

Status write_html_report(const std::string& path, const Mesh& mesh, const nlohmann::json& summary,
                         const ReportOptions& opt) {
  const bool hexes = mesh.num_hexes() > 0;
  if (!hexes && mesh.num_quads() == 0) return Status::BadInput(path + ": the mesh has no elements");
  std::vector<double> own;
  const std::vector<double>* q = opt.quality;
  const std::size_t n = hexes ? mesh.hexes.size() : mesh.quads.size();
  if (!q || q->size() != n) {
    Context ctx;
    ctx.threads = opt.threads;
    own = hexes ? hex_quality(mesh, ctx).scaled_jacobian : quad_quality(mesh, ctx).scaled_jacobian;
    q = &own;
  }
  const std::string title =
      opt.title.empty() ? "geode: " + summary.value("input", std::string("mesh")) : opt.title;
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" +
                  esc(title) + "</title>\n<style>" + report_css() + "</style></head>\n<body>\n";
  h += "<h1>" + esc(title) + "</h1>\n<p class=\"note\">" + std::to_string(mesh.nodes.size()) +
       " nodes, " + std::to_string(mesh.num_hexes()) + " hexes, " + std::to_string(mesh.num_quads()) +
       " quads. Written by geode 0.1.0; this file needs nothing else to be viewed.</p>\n";
  // The 3D view first, so it is what a reader (and the headless-browser test) sees on opening.
  h += "<section id=\"view-section\"><h2>Boundary coloured by scaled Jacobian</h2>\n" +
       view_controls() + "<div id=\"view\"></div></section>\n";
  h += summary_tables(summary);
  h += histograms(mesh, *q);
  h += worst_table(mesh, *q, opt.worst);
  h += "<details><summary>JSON summary</summary><pre id=\"json\">" + esc(summary.dump(2)) +
       "</pre></details>\n";
  h += "<script type=\"application/json\" id=\"geode-view-data\">" +
       script_json(view_data(mesh, *q, opt)) + "</script>\n";
  if (report_has_3d_view())
    h += std::string("<script>") + three_js() + "</script>\n<script>" + orbit_controls_js() +
         "</script>\n";
  h += std::string("<script>") + report_script() + "</script>\n</body></html>\n";
  return write_atomically(path, [&](const std::string& tmp) -> Status {
    std::ofstream f(tmp, std::ios::binary);
    f.write(h.data(), static_cast<std::streamsize>(h.size()));
    f.close();
    if (!f) return Status::Failed(path + ": cannot write the report");
    return Status::Ok();
  });
}

}  // namespace geode::cli
