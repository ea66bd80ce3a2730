// See template_embedding.h for the parameterization and the method.
#include "mesher/volume/geode/template_embedding.h"

#include <glpk.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "mesher/core/hex_table.h"
#include "mesher/core/quality.h"

namespace geode {
namespace {

constexpr double kTol = 1e-9;
constexpr double kEps = 1e-14;  // the unit cube's scaled-Jacobian length floor (quality.h)

// Node i = base + sum over its terms of q[k] * direction: linear in the parameters q.
struct Param {
  Vec3 base = Vec3::Zero();
  std::vector<std::pair<int, Vec3>> terms;
};

struct Problem {
  std::vector<Param> nodes;
  const std::vector<std::array<int, 8>>* hexes = nullptr;
  std::vector<std::vector<int>> param_hexes;  // hexes that move with each parameter
  std::vector<std::pair<int, int>> edges;     // unique hex edges

  double edge_length(const std::vector<double>& q, int e) const {
    return (point(q, edges[e].first) - point(q, edges[e].second)).norm();
  }
  // Lengths below `floor`: the constraint violation kept from growing (0 when every edge is
  // at least floor long, or no longer than it was in `ref`).
  bool edges_ok(const std::vector<double>& q, const std::vector<double>& ref, double floor) const {
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const double l = edge_length(q, static_cast<int>(e));
      if (l < floor && l < edge_length(ref, static_cast<int>(e)) - 1e-15) return false;
    }
    return true;
  }

  Vec3 point(const std::vector<double>& q, int i) const {
    Vec3 p = nodes[i].base;
    for (const auto& [k, d] : nodes[i].terms) p += q[k] * d;
    return p;
  }
  std::array<double, 9> hex_terms(const std::vector<double>& q, int h) const {
    std::array<Vec3, 8> c;
    for (int k = 0; k < 8; ++k) c[k] = point(q, (*hexes)[h][k]);
    return hex_scaled_jacobian_terms(c, kEps);
  }
  std::vector<double> terms(const std::vector<double>& q) const {
    std::vector<double> t(9 * hexes->size());
    for (std::size_t h = 0; h < hexes->size(); ++h) {
      const auto th = hex_terms(q, static_cast<int>(h));
      std::copy(th.begin(), th.end(), t.begin() + 9 * h);
    }
    return t;
  }
};

// A side node: the face's normal axis and its position along the face; -1 when not a side-face
// inner node (on the bottom, the top or a vertical edge).
bool side_frame(const Vec3& p, int& along) {
  if (p.z() < kTol || p.z() > 1 - kTol) return false;
  for (int a = 0; a < 2; ++a)
    if (p[a] < kTol || p[a] > 1 - kTol) {
      along = 1 - a;
      return p[along] > kTol && p[along] < 1 - kTol;
    }
  return false;
}

// The parameterization of boundary node p: side inner nodes depend on (s, t, t_c) = q[0..2]
// (their current values are written to q when q is given), every other boundary node is fixed.
Param boundary_param(const Vec3& p, std::vector<double>* q) {
  Param n;
  n.base = p;
  int along = -1;
  if (!side_frame(p, along)) return n;
  Vec3 da = Vec3::Zero();
  da[along] = 1.0;
  n.base.z() = 0.0;
  if (std::abs(p[along] - 0.5) < kTol) {  // C: on the mid-line
    n.terms = {{2, Vec3::UnitZ()}};
    if (q) (*q)[2] = p.z();
  } else {  // L at (s, t) or its mirror R at (1 - s, t)
    const bool low = p[along] < 0.5;
    n.base[along] = low ? 0.0 : 1.0;
    n.terms = {{0, low ? da : Vec3(-da)}, {1, Vec3::UnitZ()}};
    if (q) {
      (*q)[0] = low ? p[along] : 1.0 - p[along];
      (*q)[1] = p.z();
    }
  }
  return n;
}

Problem build(const std::vector<Vec3>& boundary, const std::vector<std::array<int, 8>>& hexes,
              int num_inner, std::vector<double>& q) {
  Problem pr;
  pr.hexes = &hexes;
  const int nb = static_cast<int>(boundary.size());
  pr.nodes.resize(nb + num_inner);
  q.assign(3 + 3 * num_inner, 0.0);
  for (int i = 0; i < nb; ++i) pr.nodes[i] = boundary_param(boundary[i], &q);
  for (int i = 0; i < num_inner; ++i) {
    const int k = 3 + 3 * i;
    pr.nodes[nb + i].terms = {{k, Vec3::UnitX()}, {k + 1, Vec3::UnitY()}, {k + 2, Vec3::UnitZ()}};
  }
  // Barycentric start for the inside nodes (Gauss-Seidel on the edge-neighbour means).
  std::vector<std::set<int>> nbrs(pr.nodes.size());
  for (const auto& h : hexes)
    for (const auto& e : kHexEdges) {
      nbrs[h[e[0]]].insert(h[e[1]]);
      nbrs[h[e[1]]].insert(h[e[0]]);
    }
  for (int i = 0; i < num_inner; ++i) q[3 + 3 * i] = q[4 + 3 * i] = q[5 + 3 * i] = 0.5;
  for (int it = 0; it < 2000; ++it)
    for (int i = 0; i < num_inner; ++i) {
      Vec3 s = Vec3::Zero();
      for (int j : nbrs[nb + i]) s += pr.point(q, j);
      s /= static_cast<double>(nbrs[nb + i].size());
      for (int d = 0; d < 3; ++d) q[3 + 3 * i + d] = s[d];
    }
  std::set<std::pair<int, int>> es;
  for (const auto& h : hexes)
    for (const auto& e : kHexEdges) es.insert(std::minmax(h[e[0]], h[e[1]]));
  pr.edges.assign(es.begin(), es.end());
  pr.param_hexes.resize(q.size());
  for (std::size_t h = 0; h < hexes.size(); ++h)
    for (int c : hexes[h])
      for (const auto& t : pr.nodes[c].terms) {
        auto& v = pr.param_hexes[t.first];
        if (v.empty() || v.back() != static_cast<int>(h)) v.push_back(static_cast<int>(h));
      }
  return pr;
}

double min_of(const std::vector<double>& t) { return *std::min_element(t.begin(), t.end()); }

// One LP step: max z s.t. t_j + g_j . d >= z for the near-active terms, |d_k| <= radius.
std::vector<double> lp_step(const Problem& pr, std::vector<double> q, const std::vector<double>& t,
                            double radius, double band, double min_edge) {
  const int n = static_cast<int>(q.size()), m = static_cast<int>(t.size());
  const double cur = min_of(t);
  std::vector<int> rows;
  for (int j = 0; j < m; ++j)
    if (t[j] < cur + band) rows.push_back(j);
  std::vector<int> row_of(m, -1);
  for (std::size_t r = 0; r < rows.size(); ++r) row_of[rows[r]] = static_cast<int>(r);
  // Central differences, recomputing only the hexes each parameter moves.
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  const double h = 1e-7;
  for (int k = 0; k < n; ++k) {
    const double keep = q[k];
    for (int hex : pr.param_hexes[k]) {
      q[k] = keep + h;
      const auto tp = pr.hex_terms(q, hex);
      q[k] = keep - h;
      const auto tm = pr.hex_terms(q, hex);
      q[k] = keep;
      for (int s = 0; s < 9; ++s) {
        const int r = row_of[9 * hex + s];
        const double g = (tp[s] - tm[s]) / (2 * h);
        if (r < 0 || g == 0.0) continue;
        ia.push_back(r + 1);
        ja.push_back(k + 1);
        ar.push_back(g);
      }
    }
  }
  glp_prob* lp = glp_create_prob();
  glp_set_obj_dir(lp, GLP_MAX);
  glp_add_cols(lp, n + 1);
  for (int k = 0; k < n; ++k) glp_set_col_bnds(lp, k + 1, GLP_DB, -radius, radius);
  glp_set_col_bnds(lp, n + 1, GLP_FR, 0.0, 0.0);
  glp_set_obj_coef(lp, n + 1, 1.0);
  glp_add_rows(lp, static_cast<int>(rows.size()));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    glp_set_row_bnds(lp, static_cast<int>(r) + 1, GLP_LO, -t[rows[r]], 0.0);
    ia.push_back(static_cast<int>(r) + 1);
    ja.push_back(n + 1);
    ar.push_back(-1.0);
  }
  // Edges near the floor: l + grad l . d >= min(floor, l), so no edge shortens below the floor.
  for (std::size_t e = 0; e < pr.edges.size(); ++e) {
    const Vec3 a = pr.point(q, pr.edges[e].first), b = pr.point(q, pr.edges[e].second);
    const double l = (a - b).norm();
    if (l > min_edge + radius * 4) continue;
    const Vec3 u = (a - b) / l;
    const int r = glp_add_rows(lp, 1);
    glp_set_row_bnds(lp, r, GLP_LO, std::min(min_edge, l) - l, 0.0);
    std::map<int, double> g;
    for (const auto& [k, d] : pr.nodes[pr.edges[e].first].terms) g[k] += u.dot(d);
    for (const auto& [k, d] : pr.nodes[pr.edges[e].second].terms) g[k] -= u.dot(d);
    for (const auto& [k, v] : g) {
      if (v == 0.0) continue;
      ia.push_back(r);
      ja.push_back(k + 1);
      ar.push_back(v);
    }
  }
  glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.it_lim = 20000;  // a degenerate LP late in the run must not stall the loop
  parm.tm_lim = 2000;   // ms
  const bool solved = glp_simplex(lp, &parm) == 0 && glp_get_status(lp) == GLP_OPT;
  if (solved)
    for (int k = 0; k < n; ++k) q[k] += glp_get_col_prim(lp, k + 1);
  glp_delete_prob(lp);
  return q;
}

}  // namespace

std::vector<Vec3> place_side_nodes(const std::vector<Vec3>& boundary,
                                   const std::array<double, 3>& side) {
  std::vector<double> q = {side[0], side[1], side[2]};
  std::vector<Vec3> out(boundary.size());
  for (std::size_t i = 0; i < boundary.size(); ++i) {
    const Param n = boundary_param(boundary[i], nullptr);
    out[i] = n.base;
    for (const auto& [k, d] : n.terms) out[i] += q[k] * d;
  }
  return out;
}

EmbeddingResult optimize_template_embedding(const std::vector<Vec3>& boundary,
                                            const std::vector<std::array<int, 8>>& hexes,
                                            int num_inner, const EmbeddingOptions& opt) {
  std::vector<double> q;
  const Problem pr = build(boundary, hexes, num_inner, q);
  std::vector<double> t = pr.terms(q);
  EmbeddingResult res;
  res.min_sj_start = std::clamp(min_of(t), -1.0, 1.0);
  double radius = opt.start_radius, cur = min_of(t);
  for (res.iterations = 0; res.iterations < opt.max_iterations && radius > opt.min_radius;
       ++res.iterations) {
    const std::vector<double> qn = lp_step(pr, q, t, radius, opt.active_band, opt.min_edge);
    const std::vector<double> tn = pr.terms(qn);
    if (min_of(tn) > cur && pr.edges_ok(qn, q, opt.min_edge)) {
      q = qn;
      t = tn;
      cur = min_of(t);
      radius = std::min(1.5 * radius, opt.max_radius);
    } else {
      radius *= 0.5;
    }
  }
  res.points.resize(pr.nodes.size());
  for (std::size_t i = 0; i < pr.nodes.size(); ++i) res.points[i] = pr.point(q, static_cast<int>(i));
  res.min_sj = std::clamp(cur, -1.0, 1.0);
  res.side = {q[0], q[1], q[2]};
  res.shortest_edge = std::numeric_limits<double>::infinity();
  for (std::size_t e = 0; e < pr.edges.size(); ++e)
    res.shortest_edge = std::min(res.shortest_edge, pr.edge_length(q, static_cast<int>(e)));
  return res;
}

}  // namespace geode
