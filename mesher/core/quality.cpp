// Element quality and validity; see quality.h for the definitions and their sources.
#include "mesher/core/quality.h"

#include <Eigen/Geometry>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "mesher/core/hex_table.h"

namespace geode {
namespace {

using Hex8 = std::array<Vec3, 8>;
using Coeffs = std::array<double, 27>;

double det3(const Vec3& a, const Vec3& b, const Vec3& c) { return a.dot(b.cross(c)); }

double clamp_unit(double v) { return std::min(1.0, std::max(-1.0, v)); }

// The 4 edges of each parallel class, as in Verdict's calc_hex_efg and hexq.py's _edge_c:
// along xi (0-1, 3-2, 4-5, 7-6), along eta (0-3, 1-2, 4-7, 5-6), along zeta (0-4, 1-5, 2-6, 3-7).
struct HexEdges {
  std::array<Vec3, 4> u, v, w;
};
HexEdges hex_edges(const Hex8& p) {
  return {{p[1] - p[0], p[2] - p[3], p[5] - p[4], p[6] - p[7]},
          {p[3] - p[0], p[2] - p[1], p[7] - p[4], p[6] - p[5]},
          {p[4] - p[0], p[5] - p[1], p[6] - p[2], p[7] - p[3]}};
}

// The derivatives of the trilinear map: x_xi interpolates the xi edges bilinearly in (eta, zeta),
// x_eta the eta edges in (xi, zeta), x_zeta the zeta edges in (xi, eta).
Vec3 x_xi(const HexEdges& e, double b, double c) {
  return (1 - b) * (1 - c) * e.u[0] + b * (1 - c) * e.u[1] + (1 - b) * c * e.u[2] + b * c * e.u[3];
}
Vec3 x_eta(const HexEdges& e, double a, double c) {
  return (1 - a) * (1 - c) * e.v[0] + a * (1 - c) * e.v[1] + (1 - a) * c * e.v[2] + a * c * e.v[3];
}
Vec3 x_zeta(const HexEdges& e, double a, double b) {
  return (1 - a) * (1 - b) * e.w[0] + a * (1 - b) * e.w[1] + a * b * e.w[2] + (1 - a) * b * e.w[3];
}

// det J of the trilinear map at (a, b, c).
double det_from_edges(const HexEdges& e, double a, double b, double c) {
  return det3(x_xi(e, b, c), x_eta(e, a, c), x_zeta(e, a, b));
}

double bbox_diagonal(const Vec3* p, int n) {
  Vec3 lo = p[0], hi = p[0];
  for (int k = 1; k < n; ++k) {
    lo = lo.cwiseMin(p[k]);
    hi = hi.cwiseMax(p[k]);
  }
  return (hi - lo).norm();
}

// kCornerEdge[c][j]: the hex edge (kHexEdges) joining corner c to kHexCornerNeighbours[c][j].
constexpr std::array<std::array<int, 3>, 8> corner_edges() {
  std::array<std::array<int, 3>, 8> t{};
  for (int c = 0; c < 8; ++c)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 12; ++k)
        if ((kHexEdges[k][0] == c && kHexEdges[k][1] == kHexCornerNeighbours[c][j]) ||
            (kHexEdges[k][1] == c && kHexEdges[k][0] == kHexCornerNeighbours[c][j]))
          t[c][j] = k;
  return t;
}
constexpr std::array<std::array<int, 3>, 8> kCornerEdge = corner_edges();

double corner_det(const Hex8& p, int c) {
  const auto& nb = kHexCornerNeighbours[c];
  return det3(p[nb[0]] - p[c], p[nb[1]] - p[c], p[nb[2]] - p[c]);
}

}  // namespace

// ---------------------------------------------------------------------------- scaled Jacobians

double hex_scaled_jacobian(const Hex8& p) {
  return hex_scaled_jacobian(p, 1e-14 * bbox_diagonal(p.data(), 8));
}

// Verdict v_hex_scaled_jacobian (SAND2007-1751, section 5.9 and verdict/V_HexMetric.cpp): the
// centre Jacobian from the principal axes (sums of the four parallel edges) and the 8 corner
// Jacobians, each normalised by its three edge lengths; the minimum of the nine.
double hex_scaled_jacobian(const Hex8& p, double eps) {
  const std::array<double, 9> t = hex_scaled_jacobian_terms(p, eps);
  return clamp_unit(*std::min_element(t.begin(), t.end()));  // Hadamard: |det| <= product of
                                                             // lengths; the clamp removes rounding
}

namespace {

// Corner c's term of hex_scaled_jacobian_terms from the edge vectors ev[k] = p[b] - p[a] of
// kHexEdges[k] = {a, b} and their lengths el: det[e1,e2,e3] / (|e1||e2||e3|), without the
// degenerate-edge test. p[b] - p[a] negated is exactly p[a] - p[b], so the term is bit for bit
// that of the per-corner differences.
inline double corner_term(const std::array<Vec3, 12>& ev, const std::array<double, 12>& el, int c,
                          double& shortest) {
  Vec3 e[3];
  double l[3];
  for (int j = 0; j < 3; ++j) {
    const int k = kCornerEdge[c][j];
    e[j] = kHexEdges[k][0] == c ? ev[k] : Vec3(-ev[k]);
    l[j] = el[k];
  }
  shortest = std::min(l[0], std::min(l[1], l[2]));
  return det3(e[0], e[1], e[2]) / (l[0] * l[1] * l[2]);
}

// The centre term of hex_scaled_jacobian_terms (the principal axes: the sums of hex_edges' four
// parallel edges, which are ev's 0 2 4 6, 3 1 7 5 and 8 9 10 11, added in that order).
inline double centre_term(const std::array<Vec3, 12>& ev, double eps) {
  const Vec3 au = ev[0] + ev[2] + ev[4] + ev[6];
  const Vec3 av = ev[3] + ev[1] + ev[7] + ev[5];
  const Vec3 aw = ev[8] + ev[9] + ev[10] + ev[11];
  const double l = au.norm() * av.norm() * aw.norm();
  const double four_eps = 4 * eps;
  return l <= four_eps * four_eps * four_eps ? 0.0 : det3(au, av, aw) / l;
}

// kMovedCorners[c]: the corners whose terms involve p[c] (c and its edge neighbours); the other
// four, kFixedCorners[c], use no edge of c.
constexpr std::array<std::array<int, 4>, 8> moved_corners(bool moved) {
  std::array<std::array<int, 4>, 8> t{};
  for (int c = 0; c < 8; ++c) {
    int n = 0;
    for (int d = 0; d < 8; ++d) {
      const auto& nb = kHexCornerNeighbours[c];
      const bool m = d == c || d == nb[0] || d == nb[1] || d == nb[2];
      if (m == moved) t[c][n++] = d;
    }
  }
  return t;
}
constexpr std::array<std::array<int, 4>, 8> kMovedCorners = moved_corners(true);
constexpr std::array<std::array<int, 4>, 8> kFixedCorners = moved_corners(false);

// Bit c of kCornerEdgeMask[d]: corner d's three edges (kCornerEdge).
constexpr std::array<unsigned, 8> corner_edge_masks() {
  std::array<unsigned, 8> t{};
  for (int d = 0; d < 8; ++d)
    for (int j = 0; j < 3; ++j) t[d] |= 1u << kCornerEdge[d][j];
  return t;
}
constexpr std::array<unsigned, 8> kCornerEdgeMask = corner_edge_masks();

// The 12 edge vectors, and the lengths of the edges in `mask` (bit k: kHexEdges[k]).
inline void edge_vectors(const Hex8& p, unsigned mask, std::array<Vec3, 12>& ev,
                         std::array<double, 12>& el) {
  for (int k = 0; k < 12; ++k) {
    ev[k] = p[kHexEdges[k][1]] - p[kHexEdges[k][0]];
    if (mask >> k & 1u) el[k] = ev[k].norm();
  }
}

}  // namespace

std::array<double, 9> hex_scaled_jacobian_terms(const Hex8& p, double eps) {
  // The 12 edge vectors and lengths once (each corner uses 3, every edge is used at both ends: the
  // hot path of improve_hex_mesh).
  std::array<Vec3, 12> ev;
  std::array<double, 12> el;
  edge_vectors(p, 0xfffu, ev, el);
  std::array<double, 9> t;
  for (int c = 0; c < 8; ++c) {
    double shortest = 0.0;
    const double v = corner_term(ev, el, c, shortest);
    t[c] = shortest <= eps ? 0.0 : v;
  }
  t[8] = centre_term(ev, eps);
  return t;
}

HexSjFixedPart hex_scaled_jacobian_fixed_part(const Hex8& p, int corner) {
  HexSjFixedPart f;
  f.corner = corner;
  unsigned mask = 0;
  for (int d : kFixedCorners[corner]) mask |= kCornerEdgeMask[d];
  std::array<Vec3, 12> ev;
  std::array<double, 12> el;
  edge_vectors(p, mask, ev, el);
  f.min_term = std::numeric_limits<double>::infinity();
  f.shortest = std::numeric_limits<double>::infinity();
  for (int d : kFixedCorners[corner]) {
    double shortest = 0.0;
    f.min_term = std::min(f.min_term, corner_term(ev, el, d, shortest));
    f.shortest = std::min(f.shortest, shortest);
  }
  return f;
}

double hex_scaled_jacobian_moved(const Hex8& p, const HexSjFixedPart& f) {
  const double eps = 1e-14 * bbox_diagonal(p.data(), 8);
  // A fixed corner with an edge this short scores 0 in the full evaluation (the test depends on
  // eps, so on the moved corner): leave such rare hexes to it.
  if (!(f.shortest > eps)) return hex_scaled_jacobian(p, eps);
  unsigned mask = 0;
  for (int d : kMovedCorners[f.corner]) mask |= kCornerEdgeMask[d];
  std::array<Vec3, 12> ev;
  std::array<double, 12> el;
  edge_vectors(p, mask, ev, el);
  double m = f.min_term;
  for (int d : kMovedCorners[f.corner]) {
    double shortest = 0.0;
    const double v = corner_term(ev, el, d, shortest);
    m = std::min(m, shortest <= eps ? 0.0 : v);
  }
  return clamp_unit(std::min(m, centre_term(ev, eps)));
}

double quad_scaled_jacobian(const std::array<Vec3, 4>& p) {
  return quad_scaled_jacobian(p, 1e-14 * bbox_diagonal(p.data(), 4));
}

// Verdict v_quad_scaled_jacobian (SAND2007-1751, section 5.19): corner areas signed by the unit
// normal of the principal axes (e0 - e2) x (e1 - e3), over the two adjacent edge lengths.
double quad_scaled_jacobian(const std::array<Vec3, 4>& p, double eps) {
  std::array<Vec3, 4> e;
  std::array<double, 4> len;
  for (int k = 0; k < 4; ++k) {
    e[k] = p[(k + 1) % 4] - p[k];
    len[k] = e[k].norm();
  }
  Vec3 n = (e[0] - e[2]).cross(e[1] - e[3]);
  const double nn = n.norm();
  if (nn <= eps * eps) return 0.0;
  n /= nn;
  double sj = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 4; ++k) {
    const int prev = (k + 3) % 4;
    const bool degenerate = len[k] <= eps || len[prev] <= eps;
    sj = std::min(sj, degenerate ? 0.0 : e[prev].cross(e[k]).dot(n) / (len[k] * len[prev]));
  }
  return clamp_unit(sj);
}

double oriented_quad_scaled_jacobian(const std::array<Vec3, 4>& p, const Vec3& normal) {
  return oriented_quad_scaled_jacobian(p, normal, 1e-14 * bbox_diagonal(p.data(), 4));
}

double oriented_quad_scaled_jacobian(const std::array<Vec3, 4>& p, const Vec3& normal, double eps) {
  const double sj = quad_scaled_jacobian(p, eps);
  const Vec3 axes = (p[1] - p[0] + p[2] - p[3]).cross(p[3] - p[0] + p[2] - p[1]);
  return axes.dot(normal) < 0 ? -std::abs(sj) : sj;
}

double hex_min_corner_jacobian(const Hex8& p) {
  double m = corner_det(p, 0);
  for (int c = 1; c < 8; ++c) m = std::min(m, corner_det(p, c));
  return m;
}

bool hex_inverted(const Hex8& p) { return !(hex_min_corner_jacobian(p) > 0.0); }

// ---------------------------------------------------------------------------- det J, Bernstein

double hex_jacobian_det(const Hex8& p, double xi, double eta, double zeta) {
  return det_from_edges(hex_edges(p), xi, eta, zeta);
}

// det J has degree 2 in each variable (x_xi does not depend on xi, etc.), so it is fixed by its
// values on {0, 1/2, 1}^3. In 1D, f(0) = c0, f(1) = c2, f(1/2) = (c0 + 2 c1 + c2) / 4, hence
// c1 = 2 f(1/2) - (f(0) + f(1)) / 2: the inverse of the degree-2 Bernstein collocation matrix,
// applied along each axis in turn. The half-point weights are exact in floating point.
Coeffs hex_jacobian_bernstein(const Hex8& p) {
  // Each derivative depends on two of the three coordinates, so the 27 values of det J need 9 of
  // each (det_from_edges' expressions: the same bits, a third of the arithmetic; it is the hot
  // path of the exact test in improve_hex_mesh).
  const HexEdges e = hex_edges(p);
  std::array<Vec3, 9> xu, xv, xw;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      xu[i + 3 * j] = x_xi(e, 0.5 * i, 0.5 * j);    // (eta, zeta)
      xv[i + 3 * j] = x_eta(e, 0.5 * i, 0.5 * j);   // (xi, zeta)
      xw[i + 3 * j] = x_zeta(e, 0.5 * i, 0.5 * j);  // (xi, eta)
    }
  Coeffs c;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
        c[i + 3 * j + 9 * k] = det3(xu[j + 3 * k], xv[i + 3 * k], xw[i + 3 * j]);
  for (int axis = 0; axis < 3; ++axis) {
    const int stride = axis == 0 ? 1 : axis == 1 ? 3 : 9;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        // the line along `axis` through the other two indices (a, b)
        int base = axis == 0 ? 3 * a + 9 * b : axis == 1 ? a + 9 * b : a + 3 * b;
        double f0 = c[base], fh = c[base + stride], f1 = c[base + 2 * stride];
        c[base + stride] = 2.0 * fh - 0.5 * (f0 + f1);
      }
  }
  return c;
}

std::array<double, 2> hex_jacobian_bounds(const Hex8& p) {
  const Coeffs c = hex_jacobian_bernstein(p);
  const auto mm = std::minmax_element(c.begin(), c.end());
  return {*mm.first, *mm.second};
}

double hex_volume(const Hex8& p) {
  // 2x2x2 Gauss is exact for degree 2 per axis: points 1/2 -+ 1/(2 sqrt 3), weights 1/8.
  const double g = 0.5 / std::sqrt(3.0);
  const double q[2] = {0.5 - g, 0.5 + g};
  const HexEdges e = hex_edges(p);
  double v = 0.0;
  for (double c : q)
    for (double b : q)
      for (double a : q) v += det_from_edges(e, a, b, c);
  return v / 8.0;
}

// ---------------------------------------------------------------------------- exact validity
namespace {

struct Box {
  Coeffs c;
  std::array<double, 3> lo, hi;  // the box in reference coordinates
  int depth;
};

int stride_of(int axis) { return axis == 0 ? 1 : axis == 1 ? 3 : 9; }
int line_base(int axis, int a, int b) {
  return axis == 0 ? 3 * a + 9 * b : axis == 1 ? a + 9 * b : a + 3 * b;
}

// The axis along which the coefficients vary most (sum of |differences| along its 9 lines).
int split_axis(const Coeffs& c) {
  int best = 0;
  double best_var = -1.0;
  for (int axis = 0; axis < 3; ++axis) {
    const int s = stride_of(axis);
    double var = 0.0;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        const int i = line_base(axis, a, b);
        var += std::abs(c[i + s] - c[i]) + std::abs(c[i + 2 * s] - c[i + s]);
      }
    if (var > best_var) { best_var = var; best = axis; }
  }
  return best;
}

// de Casteljau at 1/2 along `axis`: (c0, c1, c2) -> (c0, (c0+c1)/2, m) and (m, (c1+c2)/2, c2)
// with m = (c0 + 2 c1 + c2) / 4.
void split(const Box& box, int axis, Box& left, Box& right) {
  const int s = stride_of(axis);
  left = box;
  right = box;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const int i = line_base(axis, a, b);
      const double c0 = box.c[i], c1 = box.c[i + s], c2 = box.c[i + 2 * s];
      const double m = 0.25 * (c0 + 2.0 * c1 + c2);
      left.c[i + s] = 0.5 * (c0 + c1);
      left.c[i + 2 * s] = m;
      right.c[i] = m;
      right.c[i + s] = 0.5 * (c1 + c2);
    }
  const double mid = 0.5 * (box.lo[axis] + box.hi[axis]);
  left.hi[axis] = mid;
  right.lo[axis] = mid;
  left.depth = right.depth = box.depth + 1;
}

// A corner coefficient <= 0 of the box, as a witness point; false when all are > 0.
bool negative_corner(const Box& box, HexValidity& out) {
  for (int k = 0; k < 3; k += 2)
    for (int j = 0; j < 3; j += 2)
      for (int i = 0; i < 3; i += 2) {
        const double v = box.c[i + 3 * j + 9 * k];
        if (!(v > 0.0)) {
          out.witness = {i ? box.hi[0] : box.lo[0], j ? box.hi[1] : box.lo[1],
                         k ? box.hi[2] : box.lo[2]};
          out.witness_det = v;
          return true;
        }
      }
  return false;
}

}  // namespace

HexValidity hex_validity(const Hex8& p, const ValidityOptions& options) {
  HexValidity out;
  Box root{hex_jacobian_bernstein(p), {0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, 0};
  if (*std::min_element(root.c.begin(), root.c.end()) > 0.0) {  // the common case: no allocation
    out.valid = true;
    out.boxes = 1;
    return out;
  }
  std::vector<Box> stack{root};
  while (!stack.empty()) {
    Box box = stack.back();
    stack.pop_back();
    ++out.boxes;
    if (*std::min_element(box.c.begin(), box.c.end()) > 0.0) continue;  // positive on this box
    if (negative_corner(box, out)) return out;                          // valid = false, decided
    if (box.depth >= options.max_depth || out.boxes >= options.max_boxes) {
      out.decided = false;  // undecided: counted invalid (conservative)
      return out;
    }
    Box left, right;
    split(box, split_axis(box.c), left, right);
    stack.push_back(right);
    stack.push_back(left);
  }
  out.valid = true;
  return out;
}

bool hex_valid_exact(const Hex8& p) { return hex_validity(p).valid; }

// ---------------------------------------------------------------------------- statistics

Stats compute_stats(std::vector<double> values) {
  Stats s;
  s.count = values.size();
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  // numpy.percentile, method "linear": position q/100 (n - 1), interpolated.
  auto percentile = [&](double q) {
    const double pos = q / 100.0 * static_cast<double>(n - 1);
    const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
    const std::size_t hi = std::min(lo + 1, n - 1);
    const double t = pos - static_cast<double>(lo);
    const double a = values[lo], b = values[hi];
    return t >= 0.5 ? b - (b - a) * (1.0 - t) : a + (b - a) * t;  // numpy's _lerp
  };
  s.min = values.front();
  s.max = values.back();
  s.p1 = percentile(1.0);
  s.p5 = percentile(5.0);
  s.median = percentile(50.0);
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(n);
  // Bin edges -1 + 0.1 b computed as (b - 10) / 10, the correctly rounded decimals (so a value
  // 0.2 falls in [0.2, 0.3), consistently with below_02 counting values < 0.2).
  std::array<double, 21> edges;
  for (int b = 0; b <= 20; ++b) edges[b] = (b - 10) / 10.0;
  for (double v : values) {
    const double c = std::min(1.0, std::max(-1.0, v));
    int b = static_cast<int>(std::upper_bound(edges.begin(), edges.end(), c) - edges.begin()) - 1;
    s.histogram[std::min(19, std::max(0, b))] += 1;
    s.below_0 += v < 0.0;
    s.below_02 += v < 0.2;
    s.below_03 += v < 0.3;
  }
  return s;
}

// ---------------------------------------------------------------------------- over a mesh
namespace {

// hexq.py's length tolerance: 1e-14 times the bounding-box diagonal of the nodes used by the
// hexes (or, without hexes, by the quads).
double mesh_eps(const Mesh& mesh) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  bool any = false;
  auto add = [&](Index n) {
    const Vec3 q = mesh.nodes.point(n);
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
    any = true;
  };
  if (!mesh.hexes.empty())
    for (const Hex& h : mesh.hexes) for (Index n : h) add(n);
  else
    for (const Quad& q : mesh.quads) for (Index n : q) add(n);
  return any ? 1e-14 * (hi - lo).norm() : 0.0;
}

// Runs body(i) for i in [0, n) on ctx.threads workers; body writes only to slot i.
template <class Body>
void for_each_index(Index n, const Context& ctx, const Body& body) {
  tbb::task_arena arena(std::max(1, ctx.threads));
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<Index>(0, n, 1024), [&](const tbb::blocked_range<Index>& r) {
      for (Index i = r.begin(); i != r.end(); ++i) body(i);
    });
  });
}

}  // namespace

HexQuality hex_quality(const Mesh& mesh, const Context& ctx) {
  HexQuality q;
  const Index n = mesh.num_hexes();
  const double eps = mesh_eps(mesh);
  q.scaled_jacobian.resize(n);
  std::vector<double> volume(n);
  std::vector<std::uint8_t> inverted(n), invalid(n);
  for_each_index(n, ctx, [&](Index h) {
    const Hex8 p = mesh.hex_points(h);
    q.scaled_jacobian[h] = hex_scaled_jacobian(p, eps);
    volume[h] = hex_volume(p);
    inverted[h] = hex_inverted(p);
    invalid[h] = inverted[h] || !hex_valid_exact(p);
  });
  // Reductions in index order: the same result at any thread count.
  for (Index h = 0; h < n; ++h) {
    q.volume += volume[h];
    q.inverted += inverted[h];
    q.invalid += invalid[h];
    if (q.worst == kNone || q.scaled_jacobian[h] < q.scaled_jacobian[q.worst]) q.worst = h;
  }
  q.sj = compute_stats(q.scaled_jacobian);
  return q;
}

double quad_area(const std::array<Vec3, 4>& p) {
  const double g = 0.5 / std::sqrt(3.0);
  const double q[2] = {0.5 - g, 0.5 + g};
  double a = 0.0;
  for (double s : q)
    for (double t : q) {
      const Vec3 xs = (1 - t) * (p[1] - p[0]) + t * (p[2] - p[3]);
      const Vec3 xt = (1 - s) * (p[3] - p[0]) + s * (p[2] - p[1]);
      a += xs.cross(xt).norm();
    }
  return a / 4.0;
}

namespace {

// The CAD face's normal at quad q, summed over its nodes (quad_quality(mesh, cad) says how).
Vec3 quad_face_normal(const Mesh& mesh, const CadQuery& cad, Index q) {
  const Index face = mesh.quad_face[q];
  Vec3 n = Vec3::Zero();
  for (Index g : mesh.quads[q]) {
    const Owner o = mesh.nodes.owner(g);
    // Ids checked: a mesh read from a file may carry owners of another model.
    const bool on_face = (o.dim == OwnerDim::kVertex && o.id >= 0 && o.id < cad.num_vertices()) ||
                         (o.dim == OwnerDim::kCurve && o.id >= 0 && o.id < cad.num_curves()) ||
                         (o.dim == OwnerDim::kSurface && o.id == face);
    std::array<double, 2> uv;
    if (on_face) {
      uv = owner_uv_on_face(cad, o, face);
    } else {
      const Projection pr = cad.project_to_face(face, mesh.nodes.point(g));
      uv = {pr.u, pr.v};
    }
    n += face_normal(cad, face, uv[0], uv[1]);
  }
  return n;
}

QuadQuality quad_quality_of(const Mesh& mesh, const CadQuery* cad, const Context& ctx) {
  QuadQuality q;
  const Index n = mesh.num_quads();
  const double eps = mesh_eps(mesh);
  const bool orient = cad && mesh.quad_face.size() == mesh.quads.size();
  q.scaled_jacobian.resize(n);
  std::vector<double> area(n);
  for_each_index(n, ctx, [&](Index i) {
    const std::array<Vec3, 4> p = mesh.quad_points(i);
    q.scaled_jacobian[i] =
        orient && mesh.quad_face[i] >= 0 && mesh.quad_face[i] < cad->num_faces()
            ? oriented_quad_scaled_jacobian(p, quad_face_normal(mesh, *cad, i), eps)
            : quad_scaled_jacobian(p, eps);
    area[i] = quad_area(p);
  });
  for (Index i = 0; i < n; ++i) {
    q.area += area[i];
    q.inverted += !(q.scaled_jacobian[i] > 0.0);
    if (q.worst == kNone || q.scaled_jacobian[i] < q.scaled_jacobian[q.worst]) q.worst = i;
  }
  q.sj = compute_stats(q.scaled_jacobian);
  return q;
}

}  // namespace

QuadQuality quad_quality(const Mesh& mesh, const Context& ctx) {
  return quad_quality_of(mesh, nullptr, ctx);
}

QuadQuality quad_quality(const Mesh& mesh, const CadQuery& cad, const Context& ctx) {
  return quad_quality_of(mesh, &cad, ctx);
}

}  // namespace geode
