#include "mesher/curve/size_field.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "mesher/curve/size_sources.h"

namespace geode {

namespace {

constexpr Index kLeafSize = 8;

double box_distance(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  const Vec3 d = (lo - p).cwiseMax(p - hi).cwiseMax(Vec3::Zero());
  return d.norm();
}

}  // namespace

void SizeField::build(std::vector<Vec3> points, std::vector<double> sizes, double H,
                      double h_min, double gradation) {
  H_ = H;
  h_min_ = std::min(h_min, H);
  g_ = std::max(1.0, gradation);
  pts_.clear();
  h_.clear();
  nodes_.clear();
  // Sources at or above H change nothing: the field is capped at H anyway.
  for (std::size_t i = 0; i < points.size() && i < sizes.size(); ++i) {
    if (!(sizes[i] < H_) || !std::isfinite(points[i].squaredNorm())) continue;
    pts_.push_back(points[i]);
    h_.push_back(std::max(sizes[i], h_min_));
  }
  if (!pts_.empty()) build_node(0, static_cast<Index>(pts_.size()));
}

Index SizeField::build_node(Index begin, Index end) {
  const Index id = static_cast<Index>(nodes_.size());
  nodes_.emplace_back();
  Node n;
  n.begin = begin;
  n.end = end;
  n.lo = n.hi = pts_[begin];
  n.h_min = h_[begin];
  for (Index i = begin; i < end; ++i) {
    n.lo = n.lo.cwiseMin(pts_[i]);
    n.hi = n.hi.cwiseMax(pts_[i]);
    n.h_min = std::min(n.h_min, h_[i]);
  }
  if (end - begin > kLeafSize) {
    int axis = 0;
    (n.hi - n.lo).maxCoeff(&axis);
    const Index mid = begin + (end - begin) / 2;
    // Permute points and sizes together around the median along the longest axis.
    std::vector<Index> order(end - begin);
    std::iota(order.begin(), order.end(), begin);
    std::nth_element(order.begin(), order.begin() + (mid - begin), order.end(),
                     [&](Index a, Index b) { return pts_[a][axis] < pts_[b][axis]; });
    std::vector<Vec3> p(order.size());
    std::vector<double> h(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
      p[k] = pts_[order[k]];
      h[k] = h_[order[k]];
    }
    std::copy(p.begin(), p.end(), pts_.begin() + begin);
    std::copy(h.begin(), h.end(), h_.begin() + begin);
    n.left = build_node(begin, mid);
    n.right = build_node(mid, end);
  }
  nodes_[id] = n;
  return id;
}

double SizeField::at(const Vec3& p) const {
  double best = H_;
  if (nodes_.empty()) return best;
  const double slope = g_ - 1.0;
  Index stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (n.h_min + slope * box_distance(p, n.lo, n.hi) >= best) continue;
    if (n.left == kNone) {
      for (Index i = n.begin; i < n.end; ++i)
        best = std::min(best, h_[i] + slope * (p - pts_[i]).norm());
      continue;
    }
    const Node& a = nodes_[n.left];
    const Node& b = nodes_[n.right];
    const double la = a.h_min + slope * box_distance(p, a.lo, a.hi);
    const double lb = b.h_min + slope * box_distance(p, b.lo, b.hi);
    // Push the farther child first so the nearer one is searched first and tightens `best`.
    if (la < lb) {
      stack[top++] = n.right;
      stack[top++] = n.left;
    } else {
      stack[top++] = n.left;
      stack[top++] = n.right;
    }
  }
  return std::max(best, h_min_);
}

double base_size(const SizeOptions& opt) {
  if (opt.size > 0.0) return opt.size;
  if (opt.target_hexes > 0.0 && opt.volume > 0.0) return std::cbrt(opt.volume / opt.target_hexes);
  return 0.0;
}

Status build_size_field(const CadQuery& cad, const SizeOptions& opt, SizeField& out,
                        const Context& ctx) {
  const double H = base_size(opt);
  if (!(H > 0.0) || !std::isfinite(H))
    return Status::BadInput("size field: give a positive size H, or a target hex count with the "
                            "CAD volume");
  if (opt.gradation < 1.0)
    return Status::BadInput("size field: gradation must be >= 1");
  SizeSources src;
  Status st = size_sources(cad, opt, H, src, ctx);
  if (!st.ok()) return st;
  const double floor = src.floor;
  out.build(std::move(src.points), std::move(src.sizes), H, floor, opt.gradation);
  ctx.info("size field: H " + std::to_string(H) + ", " + std::to_string(out.num_sources()) +
           " sources");
  return st;
}

}  // namespace geode
