#include "mesher/curve/intervals.h"

#include <glpk.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

namespace geode {

namespace {

struct UnionFind {
  std::vector<Index> parent;
  explicit UnionFind(Index n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  Index find(Index x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(Index a, Index b) {
    a = find(a); b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

struct Component {
  std::vector<Index> curves;  // ascending
  std::vector<Index> faces;   // ascending
};

// A sparse GLPK model under construction (1-based triplets, as glp_load_matrix wants).
struct Model {
  glp_prob* lp = glp_create_prob();
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  ~Model() { glp_delete_prob(lp); }
  int col(int kind, int type, double lb, double ub, double cost) {
    const int j = glp_add_cols(lp, 1);
    glp_set_col_kind(lp, j, kind);
    glp_set_col_bnds(lp, j, type, lb, ub);
    glp_set_obj_coef(lp, j, cost);
    return j;
  }
  int row(int type, double lb, double ub) {
    const int i = glp_add_rows(lp, 1);
    glp_set_row_bnds(lp, i, type, lb, ub);
    return i;
  }
  void add(int i, int j, double a) { ia.push_back(i); ja.push_back(j); ar.push_back(a); }
  void load() {
    glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  }
};

double weight(const IntervalProblem::Curve& c) {
  return c.weight > 0.0 ? c.weight : 1.0 / std::max(c.goal, 1e-3);
}

// Adds the terms of one row, summing repeated columns (a seam used twice, a curve on two sides).
void add_merged(Model& m, int row, std::vector<std::pair<int, double>>& terms) {
  std::sort(terms.begin(), terms.end());
  for (std::size_t i = 0; i < terms.size(); ++i) {
    double a = terms[i].second;
    while (i + 1 < terms.size() && terms[i + 1].first == terms[i].first) a += terms[++i].second;
    if (a != 0.0) m.add(row, terms[i].first, a);
  }
}

// A named constraint of the elastic program, for the infeasibility message.
struct Named {
  std::vector<int> slacks;
  std::string name;
};

// Builds the program of one component. With `elastic`, every constraint but n >= 0 gets
// penalised slack columns, so the program is always feasible and the slacks in use name the
// constraints in conflict.
void build(const IntervalProblem& pb, const Component& comp, bool elastic, Model& m,
           std::vector<int>& ncol, std::vector<Named>& named) {
  glp_set_obj_dir(m.lp, GLP_MIN);
  const double big = 1e4;
  auto slack_pair = [&](int row, Named& nm) {
    const int ep = m.col(GLP_CV, GLP_LO, 0.0, 0.0, big);
    const int em = m.col(GLP_CV, GLP_LO, 0.0, 0.0, big);
    m.add(row, ep, 1.0);
    m.add(row, em, -1.0);
    nm.slacks.push_back(ep);
    nm.slacks.push_back(em);
  };
  for (Index c : comp.curves) {
    const IntervalProblem::Curve& cv = pb.curves[c];
    double lb = cv.fixed >= 0 ? cv.fixed : std::max<Index>(cv.min_count, 0);
    double ub = cv.fixed >= 0 ? cv.fixed : (cv.max_count >= 0 ? cv.max_count : 0.0);
    int type = cv.fixed >= 0 ? GLP_FX : (cv.max_count >= 0 ? GLP_DB : GLP_LO);
    if (type == GLP_DB && ub <= lb) type = ub == lb ? GLP_FX : GLP_DB;
    if (elastic) { type = GLP_LO; lb = 0.0; ub = 0.0; }
    const int n = m.col(GLP_IV, type, lb, ub, 0.0);
    ncol[c] = n;
    const double w = weight(cv);
    const int dp = m.col(GLP_CV, GLP_LO, 0.0, 0.0, w);
    const int dm = m.col(GLP_CV, GLP_LO, 0.0, 0.0, w);
    const int r = m.row(GLP_FX, cv.goal, cv.goal);  // n - d+ + d- = goal
    m.add(r, n, 1.0); m.add(r, dp, -1.0); m.add(r, dm, 1.0);
    if (!elastic) continue;
    auto bound_row = [&](double value, const std::string& what) {
      Named nm{{}, "curve " + std::to_string(c) + " " + what + " " + std::to_string(int(value))};
      const int br = m.row(GLP_FX, value, value);
      m.add(br, n, 1.0);
      slack_pair(br, nm);
      if (what == "min") glp_set_row_bnds(m.lp, br, GLP_LO, value, 0.0);
      if (what == "max") glp_set_row_bnds(m.lp, br, GLP_UP, 0.0, value);
      named.push_back(nm);
    };
    if (cv.fixed >= 0) bound_row(cv.fixed, "fixed");
    else {
      if (cv.min_count > 0) bound_row(cv.min_count, "min");
      if (cv.max_count >= 0) bound_row(cv.max_count, "max");
    }
  }
  for (Index f : comp.faces) {
    const IntervalProblem::Face& fc = pb.faces[f];
    if (fc.even) {
      const int k = m.col(GLP_IV, GLP_LO, 0.0, 0.0, 0.0);
      const int r = m.row(GLP_FX, 0.0, 0.0);  // sum of uses - 2 k = 0
      std::vector<std::pair<int, double>> terms;
      for (Index c : fc.uses)
        if (ncol[c] > 0) terms.push_back({ncol[c], 1.0});
      add_merged(m, r, terms);
      m.add(r, k, -2.0);
      if (elastic) {
        Named nm{{}, "face " + std::to_string(f) + " even boundary"};
        slack_pair(r, nm);
        named.push_back(nm);
      }
    }
    if (!fc.mapped()) continue;
    for (int s = 0; s < 2; ++s) {
      const int r = m.row(GLP_FX, 0.0, 0.0);  // side s - opposite side = 0
      std::vector<std::pair<int, double>> terms;
      for (Index c : fc.sides[s]) if (ncol[c] > 0) terms.push_back({ncol[c], 1.0});
      for (Index c : fc.sides[s + 2]) if (ncol[c] > 0) terms.push_back({ncol[c], -1.0});
      add_merged(m, r, terms);
      if (elastic) {
        Named nm{{}, "face " + std::to_string(f) + " mapped sides " + std::to_string(s) + "/" +
                         std::to_string(s + 2)};
        slack_pair(r, nm);
        named.push_back(nm);
      }
    }
  }
  m.load();
}

int solve(Model& m, const IntervalOptions& opt) {
  glp_iocp parm;
  glp_init_iocp(&parm);
  parm.presolve = GLP_ON;
  parm.msg_lev = GLP_MSG_OFF;
  parm.mip_gap = opt.mip_gap;
  parm.tm_lim = static_cast<int>(std::min(opt.time_limit_s * 1000.0, 2.0e9));
  parm.fp_heur = GLP_ON;
  const int ret = glp_intopt(m.lp, &parm);
  if (ret != 0 && ret != GLP_ETMLIM) return GLP_NOFEAS;
  return glp_mip_status(m.lp);
}

std::string diagnose(const IntervalProblem& pb, const Component& comp, const IntervalOptions& opt) {
  Model m;
  std::vector<int> ncol(pb.curves.size(), 0);
  std::vector<Named> named;
  build(pb, comp, true, m, ncol, named);
  const int st = solve(m, opt);
  std::string names;
  int shown = 0;
  if (st == GLP_OPT || st == GLP_FEAS) {
    for (const Named& nm : named) {
      double s = 0.0;
      for (int j : nm.slacks) s += glp_mip_col_val(m.lp, j);
      if (s > 1e-6 && shown < 12) {
        names += (shown++ ? ", " : "") + nm.name;
      }
    }
  }
  if (names.empty()) names = "(could not isolate them)";
  return names;
}

std::vector<Component> components(const IntervalProblem& pb, bool decompose) {
  const Index nc = static_cast<Index>(pb.curves.size());
  UnionFind uf(nc);
  auto faces_curves = [&](const IntervalProblem::Face& f, auto&& fn) {
    for (Index c : f.uses) fn(c);
    for (const auto& s : f.sides) for (Index c : s) fn(c);
  };
  for (const auto& f : pb.faces) {
    Index first = kNone;
    faces_curves(f, [&](Index c) {
      if (pb.curves[c].degenerate) return;
      if (first == kNone) first = c;
      else if (decompose) uf.unite(first, c);
    });
  }
  std::vector<Index> comp_of(nc, kNone);
  std::vector<Component> comps;
  for (Index c = 0; c < nc; ++c) {
    if (pb.curves[c].degenerate) continue;
    const Index root = decompose ? uf.find(c) : 0;
    if (comp_of[root] == kNone) { comp_of[root] = static_cast<Index>(comps.size()); comps.emplace_back(); }
    comps[comp_of[root]].curves.push_back(c);
  }
  for (Index f = 0; f < static_cast<Index>(pb.faces.size()); ++f) {
    Index first = kNone;
    faces_curves(pb.faces[f], [&](Index c) { if (first == kNone && !pb.curves[c].degenerate) first = c; });
    if (first != kNone) comps[comp_of[decompose ? uf.find(first) : 0]].faces.push_back(f);
  }
  return comps;
}

}  // namespace

Status assign_intervals(const IntervalProblem& pb, const IntervalOptions& opt, IntervalResult& out,
                        const Context& ctx) {
  out = {};
  const Index nc = static_cast<Index>(pb.curves.size());
  for (Index f = 0; f < static_cast<Index>(pb.faces.size()); ++f) {
    auto check = [&](Index c) { return c >= 0 && c < nc; };
    bool ok = std::all_of(pb.faces[f].uses.begin(), pb.faces[f].uses.end(), check);
    for (const auto& s : pb.faces[f].sides) ok = ok && std::all_of(s.begin(), s.end(), check);
    if (!ok) return Status::BadInput("interval assignment: face " + std::to_string(f) +
                                     " uses a curve id out of range");
  }
  for (Index c = 0; c < nc; ++c)
    if (!std::isfinite(pb.curves[c].goal) || pb.curves[c].goal < 0.0)
      return Status::BadInput("interval assignment: curve " + std::to_string(c) + " has a bad goal");
  out.count.assign(nc, 0);
  const int term = glp_term_out(GLP_OFF);
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<Component> comps = components(pb, opt.decompose);
  Status status = Status::Ok();
  for (std::size_t k = 0; k < comps.size() && status.ok(); ++k) {
    if (ctx.stop()) { status = Status::Failed("interval assignment: cancelled"); break; }
    const Component& comp = comps[k];
    Model m;
    std::vector<int> ncol(nc, 0);
    std::vector<Named> unused;
    build(pb, comp, false, m, ncol, unused);
    const int st = solve(m, opt);
    if (st != GLP_OPT && st != GLP_FEAS) {
      status = Status::Failed("interval assignment infeasible (component of curve " +
                              std::to_string(comp.curves.front()) + ", " +
                              std::to_string(comp.curves.size()) + " curves); conflicting: " +
                              diagnose(pb, comp, opt));
      break;
    }
    if (st != GLP_OPT) out.optimal = false;
    for (Index c : comp.curves) out.count[c] = static_cast<Index>(std::lround(glp_mip_col_val(m.lp, ncol[c])));
    out.components++;
    out.largest_component = std::max<Index>(out.largest_component, static_cast<Index>(comp.curves.size()));
  }
  glp_term_out(term);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (Index c = 0; c < nc; ++c) {
    const auto& cv = pb.curves[c];
    if (cv.degenerate) continue;
    const double dev = std::abs(out.count[c] - cv.goal);
    out.objective += weight(cv) * dev;
    out.max_rel_deviation = std::max(out.max_rel_deviation, dev / std::max(cv.goal, 1.0));
  }
  if (status.ok() && !out.optimal)
    return Status::Warning("interval assignment: time limit reached; best solution found kept");
  return status;
}

}  // namespace geode
