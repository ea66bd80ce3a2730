#include "mesher/volume/route/revolve_route.h"
#include "mesher/volume/route/face_shared.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

namespace geode::route {
namespace {

constexpr int kSamples = 7;
constexpr double kRel = 1e-6;  // geometric tolerance, relative to the model's size

std::vector<Vec3> samples(const CadQuery& cad, Index c) {
  const ParamRange r = cad.curve_range(c);
  std::vector<Vec3> p;
  const double hi = r.periodic && r.period > 0 ? r.lo + r.period * (kSamples - 1) / kSamples : r.hi;
  for (int i = 0; i < kSamples; ++i)
    p.push_back(cad.eval_curve(c, r.lo + (hi - r.lo) * i / (kSamples - 1)).p);
  return p;
}

struct Circle { Vec3 c, n; double r = 0; };

// The circle through the samples (first, middle, last), if every sample lies on it.
std::optional<Circle> circle_of(const std::vector<Vec3>& p, double scale) {
  const Vec3 a = p.front(), b = p[p.size() / 2], c = p.back();
  const Vec3 ab = b - a, ac = c - a, n = ab.cross(ac);
  if (n.norm() < 1e-9 * ab.norm() * ac.norm() + 1e-300) return std::nullopt;
  const Vec3 o = a + (ac.squaredNorm() * n.cross(ab) + ab.squaredNorm() * ac.cross(n)) / (2 * n.squaredNorm());
  Circle k{o, n.normalized(), (a - o).norm()};
  for (const Vec3& q : p)
    if (std::abs((q - o).norm() - k.r) > kRel * scale || std::abs((q - o).dot(k.n)) > kRel * scale)
      return std::nullopt;
  return k;
}

struct Axis {
  Vec3 o, a;
  Vec3 perp(const Vec3& p) const { const Vec3 d = p - o; return d - d.dot(a) * a; }
};

bool about_axis(const Circle& k, const Axis& ax, double scale) {
  return k.n.cross(ax.a).norm() < kRel && ax.perp(k.c).norm() < kRel * scale;
}

// The unit meridian direction of a curve lying in one half-plane of the axis, if it does.
std::optional<Vec3> meridian_of(const std::vector<Vec3>& p, const Axis& ax, double scale) {
  std::optional<Vec3> dir;
  for (const Vec3& q : p) {
    const Vec3 d = ax.perp(q);
    if (d.norm() < kRel * scale) return std::nullopt;  // on the axis
    if (!dir) { dir = d.normalized(); continue; }
    if (d.normalized().cross(*dir).norm() > kRel || d.dot(*dir) < 0) return std::nullopt;
  }
  return dir;
}

// Sample points of the face, turned about the axis into the half-plane `dir`, lie on `curve`.
bool revolves_curve(const CadQuery& cad, Index face, Index curve, const Axis& ax, const Vec3& dir,
                    double scale) {
  const std::array<ParamRange, 2> r = cad.face_range(face);
  for (double s : {0.3, 0.5, 0.7})
    for (double t : {0.3, 0.5, 0.7}) {
      const Vec3 p = cad.eval_face(face, r[0].lo + s * (r[0].hi - r[0].lo), r[1].lo + t * (r[1].hi - r[1].lo)).p;
      const Vec3 d = ax.perp(p);
      const Vec3 q = p - d + d.norm() * dir;
      const Projection pr = cad.project_to_curve(curve, q);
      if (!pr.ok || pr.distance > 1e-5 * scale) return false;
    }
  return true;
}

double angle(const Axis& ax, const Vec3& e1, const Vec3& p) {
  const Vec3 d = ax.perp(p);
  return std::atan2(d.dot(ax.a.cross(e1)), d.dot(e1));
}

// The vertex angles of a cap loop, sorted (merged within the tolerance).
std::vector<double> loop_angles(const CadQuery& cad, const FaceLoop& l, const Axis& ax, const Vec3& e1) {
  std::vector<double> a;
  for (const FaceLoop::Use& u : l.uses)
    for (Index v : cad.vertices_of_curve(u.curve))
      if (v != kNone) {
        const double x = angle(ax, e1, cad.vertex_point(v));
        a.push_back(x > M_PI - 1e-7 ? x - 2 * M_PI : x);  // [-pi, pi): the cut's opposite once
      }
  std::sort(a.begin(), a.end());
  std::vector<double> out;
  for (double x : a)
    if (out.empty() || x - out.back() > 1e-7) out.push_back(x);
  if (out.size() > 1 && out.back() - out.front() > 2 * M_PI - 1e-7) out.pop_back();
  return out;
}

bool find_axis(const CadQuery& cad, const std::vector<FaceCorners>& corners, double scale,
               Axis& ax, std::map<Index, std::optional<Circle>>& circ, std::string& why) {
  bool have = false;
  for (const FaceCorners& fc : corners)
    for (const FaceLoop& l : fc.loops)
      for (const FaceLoop::Use& u : l.uses) {
        if (circ.count(u.curve)) continue;
        circ[u.curve] = circle_of(samples(cad, u.curve), scale);
        if (circ[u.curve] && !have) { ax = {circ[u.curve]->c, circ[u.curve]->n}; have = true; }
      }
  if (!have) { why = "no circle arc"; return false; }
  return true;
}

}  // namespace

bool revolvable(const CadQuery& cad, Index volume, const std::vector<FaceCorners>& corners,
                RevolveSpec& spec, std::vector<Index>& sides, std::string& why) {
  double scale = 0;
  for (const FaceCorners& fc : corners)
    for (const FaceLoop& l : fc.loops)
      for (const FaceLoop::Use& u : l.uses)
        for (Index v : cad.vertices_of_curve(u.curve))
          if (v != kNone) scale = std::max(scale, cad.vertex_point(v).norm());
  scale = std::max(scale, 1e-9);
  Axis ax;
  std::map<Index, std::optional<Circle>> circ;
  if (!find_axis(cad, corners, scale, ax, circ, why)) return false;
  auto arc = [&](Index c) { return circ[c] && about_axis(*circ[c], ax, scale); };
  std::optional<Vec3> e1;
  std::vector<Index> caps;
  sides.clear();
  for (const FaceCorners& fc : corners) {
    const std::string f = "face " + std::to_string(fc.face);
    bool all_arcs = true;
    for (const FaceLoop& l : fc.loops)
      for (const FaceLoop::Use& u : l.uses) all_arcs = all_arcs && arc(u.curve);
    if (all_arcs) {
      // Planar and normal to the axis: every arc's centre at one axial position.
      std::optional<double> z;
      for (const FaceLoop& l : fc.loops)
        for (const FaceLoop::Use& u : l.uses) {
          const double zc = (circ[u.curve]->c - ax.o).dot(ax.a);
          if (!z) z = zc;
          all_arcs = all_arcs && std::abs(zc - *z) < kRel * scale;
        }
    }
    if (all_arcs) {
      if (fc.loops.size() != 2) { why = f + " reaches the axis (not an annulus)"; return false; }
      if (face_shared(cad, volume, fc.face)) { why = f + " is a cap another volume shares"; return false; }
      caps.push_back(fc.face);
      continue;
    }
    if (!fc.four_sided()) { why = f + " is neither a side nor an annular cap"; return false; }
    int arcs = -1;
    for (int s = 0; s < 2 && arcs < 0; ++s) {
      bool ok = true;
      for (int t : {s, s + 2})
        for (Index u : fc.side_uses(t)) ok = ok && arc(fc.loops[0].uses[u].curve);
      if (ok) arcs = s;
    }
    if (arcs < 0) { why = f + ": no two opposite sides are arcs about one axis"; return false; }
    bool on_cut = false;
    for (int t : {arcs + 1, (arcs + 3) % 4}) {
      const std::vector<Index> uses = fc.side_uses(t);
      if (uses.size() != 1) { why = f + ": a meridian side of several curves"; return false; }
      const Index c = fc.loops[0].uses[uses[0]].curve;
      const std::optional<Vec3> d = meridian_of(samples(cad, c), ax, scale);
      if (!d) { why = f + ": curve " + std::to_string(c) + " is not in a meridian half-plane"; return false; }
      if (!revolves_curve(cad, fc.face, c, ax, *d, scale)) { why = f + " is not a surface of revolution"; return false; }
      if (!e1) e1 = *d;
      on_cut = on_cut || (d->cross(*e1).norm() < kRel && d->dot(*e1) > 0);
    }
    if (!on_cut) { why = f + " is not cut at the common meridian"; return false; }
    sides.push_back(fc.face);
  }
  if (!e1 || sides.empty()) { why = "no side face"; return false; }
  for (const FaceCorners& fc : corners) {
    if (!std::binary_search(caps.begin(), caps.end(), fc.face)) continue;
    const std::vector<double> a = loop_angles(cad, fc.loops[0], ax, *e1);
    const std::vector<double> b = loop_angles(cad, fc.loops[1], ax, *e1);
    bool same = a.size() == b.size();
    for (std::size_t i = 0; same && i < a.size(); ++i) same = std::abs(a[i] - b[i]) < 1e-6;
    if (!same) {
      why = "cap face " + std::to_string(fc.face) + ": loops split at different angles (";
      for (double x : a) why += std::to_string(x * 180 / M_PI) + " ";
      why += "/";
      for (double x : b) why += " " + std::to_string(x * 180 / M_PI);
      why += ")";
      return false;
    }
  }
  spec.origin = ax.o;
  spec.axis = ax.a;
  spec.radial0 = *e1;
  spec.caps = caps;
  std::sort(sides.begin(), sides.end());
  return true;
}

Index add_revolve_constraints(const CadQuery& cad, const RevolveSpec& spec, IntervalProblem& pb) {
  const Axis ax{spec.origin, spec.axis};
  Index added = 0;
  for (Index f : spec.caps) {
    const std::vector<FaceLoop> loops = cad.face_loops(f);
    if (loops.size() != 2) continue;
    const std::vector<double> cuts = loop_angles(cad, loops[0], ax, spec.radial0);
    // Sector of a curve: the cut interval holding its mid point.
    auto sector = [&](Index c) {
      const ParamRange r = cad.curve_range(c);
      const double a = angle(ax, spec.radial0, cad.eval_curve(c, 0.5 * (r.lo + r.hi)).p);
      std::size_t s = 0;
      while (s < cuts.size() && cuts[s] < a) ++s;
      return s % std::max<std::size_t>(cuts.size(), 1);
    };
    std::map<std::size_t, std::array<std::vector<Index>, 2>> rows;
    for (int l = 0; l < 2; ++l)
      for (const FaceLoop::Use& u : loops[l].uses) rows[sector(u.curve)][l].push_back(u.curve);
    for (const auto& [s, r] : rows) {
      if (r[0].empty() || r[1].empty()) continue;
      IntervalProblem::Face row;
      row.even = false;
      row.sides[0] = r[0];
      row.sides[2] = r[1];
      pb.faces.push_back(row);
      ++added;
    }
  }
  return added;
}

}  // namespace geode::route
