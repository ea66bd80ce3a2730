#include "mesher/core/quality.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <random>

#include "mesher/core/hex_table.h"
#include "tests/core/analytic_cylinder.h"

namespace geode {
namespace {

using Hex8 = std::array<Vec3, 8>;

Hex8 unit_cube() {
  Hex8 p;
  for (int k = 0; k < 8; ++k)
    p[k] = Vec3(kHexCornerRef[k][0], kHexCornerRef[k][1], kHexCornerRef[k][2]);
  return p;
}

// Parallelepiped with edge vectors a, b, c from the origin.
Hex8 parallelepiped(const Vec3& a, const Vec3& b, const Vec3& c) {
  Hex8 p;
  for (int k = 0; k < 8; ++k)
    p[k] = kHexCornerRef[k][0] * a + kHexCornerRef[k][1] * b + kHexCornerRef[k][2] * c;
  return p;
}

// Bottom square [-1,1]^2 at z = 0; top face the bottom rotated by 180 degrees about z and scaled by
// s in x and t in y, at z = 1. The corner Jacobians are 4 (bottom) and 4 s t (top), but on the
// axis x = y = 0 the Jacobian is 4 (1 - (1+s) zeta)(1 - (1+t) zeta), negative between its roots.
Hex8 inside_negative_hex(double s, double t) {
  return {Vec3(-1, -1, 0), Vec3(1, -1, 0), Vec3(1, 1, 0), Vec3(-1, 1, 0),
          Vec3(s, t, 1),   Vec3(-s, t, 1), Vec3(-s, -t, 1), Vec3(s, -t, 1)};
}

double sampled_min_det(const Hex8& p, int n) {
  double m = std::numeric_limits<double>::infinity();
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        m = std::min(m, hex_jacobian_det(p, i / (n - 1.0), j / (n - 1.0), k / (n - 1.0)));
  return m;
}

double bernstein2(int i, double t) {
  return i == 0 ? (1 - t) * (1 - t) : i == 1 ? 2 * t * (1 - t) : t * t;
}

TEST(HexQuality, UnitCubeAndBoxes) {
  EXPECT_DOUBLE_EQ(hex_scaled_jacobian(unit_cube()), 1.0);
  EXPECT_DOUBLE_EQ(hex_volume(unit_cube()), 1.0);
  const Hex8 box = parallelepiped({3, 0, 0}, {0, 0.5, 0}, {0, 0, 2});
  EXPECT_NEAR(hex_scaled_jacobian(box), 1.0, 1e-15);
  EXPECT_NEAR(hex_volume(box), 3.0, 1e-14);
  EXPECT_NEAR(hex_min_corner_jacobian(box), 3.0, 1e-14);
  EXPECT_FALSE(hex_inverted(box));
  EXPECT_TRUE(hex_valid_exact(box));
}

TEST(HexQuality, ShearedParallelepipedByHand) {
  // Every corner and the centre see the edges a, b, c: SJ = det / (|a||b||c|) = 1/sqrt(2).
  const Hex8 p = parallelepiped({2, 0, 0}, {1, 1, 0}, {0, 0, 1});
  EXPECT_NEAR(hex_scaled_jacobian(p), 1.0 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(hex_volume(p), 2.0, 1e-14);
}

TEST(HexQuality, RaisedCornerByHand) {
  // Unit cube with corner 6 at (1, 1, h): corner 6 gives 1 / (1 + (1-h)^2), corners 5 and 7
  // 1 / sqrt(1 + (h-1)^2), the centre 16 / (16 + (h-1)^2); the volume is 1 + (h-1)/4.
  for (double h : {0.5, 2.0, 3.0}) {
    Hex8 p = unit_cube();
    p[6] = Vec3(1, 1, h);
    const double c6 = 1.0 / (1.0 + (1 - h) * (1 - h));
    const double c5 = 1.0 / std::sqrt(1.0 + (h - 1) * (h - 1));
    const double cc = 16.0 / (16.0 + (h - 1) * (h - 1));
    EXPECT_NEAR(hex_scaled_jacobian(p), std::min({c6, c5, cc}), 1e-15) << h;
    EXPECT_NEAR(hex_volume(p), 1.0 + (h - 1) / 4.0, 1e-14) << h;
  }
}

TEST(HexQuality, MirroredHexIsMinusOne) {
  Hex8 p = unit_cube();
  for (auto& q : p) q.z() = -q.z();
  EXPECT_NEAR(hex_scaled_jacobian(p), -1.0, 1e-15);
  EXPECT_TRUE(hex_inverted(p));
  EXPECT_FALSE(hex_valid_exact(p));
  EXPECT_NEAR(hex_volume(p), -1.0, 1e-14);
}

TEST(HexQuality, DegenerateCornerScoresZero) {
  Hex8 p = unit_cube();
  p[1] = p[0];  // collapsed edge 0-1: corners 0 and 1 score 0 (hexq.py), the others are positive
  EXPECT_EQ(hex_scaled_jacobian(p), 0.0);
  EXPECT_TRUE(hex_inverted(p));  // the corner Jacobians at 0 and 1 are 0
  Hex8 flat = unit_cube();
  for (auto& q : flat) q.z() = 0.0;
  EXPECT_EQ(hex_scaled_jacobian(flat), 0.0);
}

TEST(HexQuality, BernsteinCoefficientsReproduceDetJ) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-0.4, 0.4);
  for (int trial = 0; trial < 50; ++trial) {
    Hex8 p = unit_cube();
    for (auto& q : p) q += Vec3(d(rng), d(rng), d(rng));
    const auto c = hex_jacobian_bernstein(p);
    double sum = 0.0;
    for (double v : c) sum += v;
    EXPECT_NEAR(sum / 27.0, hex_volume(p), 1e-13);  // each B_i integrates to 1/3 on [0,1]
    for (int s = 0; s < 20; ++s) {
      const double a = (d(rng) + 0.4) / 0.8, b = (d(rng) + 0.4) / 0.8, g = (d(rng) + 0.4) / 0.8;
      double f = 0.0;
      for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 3; ++j)
          for (int i = 0; i < 3; ++i)
            f += c[i + 3 * j + 9 * k] * bernstein2(i, a) * bernstein2(j, b) * bernstein2(k, g);
      EXPECT_NEAR(f, hex_jacobian_det(p, a, b, g), 1e-13);
    }
    // corner coefficients are the corner Jacobians
    for (int k = 0; k < 8; ++k) {
      const auto& r = kHexCornerRef[k];
      const auto& nb = kHexCornerNeighbours[k];
      const double cj = (p[nb[0]] - p[k]).dot((p[nb[1]] - p[k]).cross(p[nb[2]] - p[k]));
      EXPECT_NEAR(c[2 * r[0] + 6 * r[1] + 18 * r[2]], cj, 1e-13);
    }
  }
}

TEST(HexQuality, NegativeInsideWithPositiveCorners) {
  const Hex8 p = inside_negative_hex(1.0, 3.0);
  EXPECT_NEAR(hex_min_corner_jacobian(p), 4.0, 1e-14);  // 4 at the bottom, 4 s t = 12 on top
  EXPECT_FALSE(hex_inverted(p));
  EXPECT_NEAR(hex_jacobian_det(p, 0.5, 0.5, 3.0 / 8.0), -0.5, 1e-14);  // 4 (1-2z)(1-4z) at z=3/8
  EXPECT_LT(sampled_min_det(p, 33), -0.49);
  const HexValidity v = hex_validity(p);
  EXPECT_FALSE(v.valid);
  EXPECT_TRUE(v.decided);
  EXPECT_LE(hex_jacobian_det(p, v.witness[0], v.witness[1], v.witness[2]), 0.0);
  EXPECT_FALSE(hex_valid_exact(p));
  const auto bounds = hex_jacobian_bounds(p);
  EXPECT_LT(bounds[0], -0.5);
  // s = t = 1 is a pure 180-degree twist: det J = 4 (1 - 2 zeta)^2 >= 0 with a zero inside, which
  // is not "> 0 everywhere": invalid.
  EXPECT_FALSE(hex_valid_exact(inside_negative_hex(1.0, 1.0)));
}

TEST(HexQuality, UndecidedAtTheBoundCountsInvalid) {
  ValidityOptions no_split;
  no_split.max_depth = 0;  // the root box is inconclusive (negative interior coefficient)
  const HexValidity v = hex_validity(inside_negative_hex(1.0, 3.0), no_split);
  EXPECT_FALSE(v.valid);
  EXPECT_FALSE(v.decided);
  EXPECT_EQ(v.boxes, 1);
  EXPECT_TRUE(hex_validity(unit_cube(), no_split).valid);  // all coefficients positive: no split
}

// The one-corner form an optimizer uses (fixed part once, then each trial point of the corner)
// must give hex_scaled_jacobian's bits, for good, folded and inverted hexes alike, and where a
// fixed corner's edge collapses (the degenerate-edge test, whose eps moves with the corner).
TEST(HexQuality, MovedCornerFormEqualsTheFullEvaluation) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> d(-0.7, 0.7);
  int checked = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Hex8 p = unit_cube();
    for (auto& q : p) q += Vec3(d(rng), d(rng), d(rng));
    if (trial % 50 == 0) p[6] = p[7];  // a collapsed edge, away from corner 0's terms below
    for (int c = 0; c < 8; ++c) {
      const HexSjFixedPart f = hex_scaled_jacobian_fixed_part(p, c);
      Hex8 q = p;
      for (int move = 0; move < 4; ++move) {
        q[c] = p[c] + Vec3(d(rng), d(rng), d(rng));
        const double full = hex_scaled_jacobian(q), moved = hex_scaled_jacobian_moved(q, f);
        ASSERT_EQ(std::memcmp(&full, &moved, sizeof full), 0)
            << "trial " << trial << " corner " << c << ": " << full << " vs " << moved;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 400 * 8 * 4);
}

TEST(HexQuality, RandomSmallPerturbationsAreValid) {
  // Perturbations below 1/6 keep J = I + E diagonally dominant everywhere: provably valid.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> d(-0.16, 0.16);
  for (int trial = 0; trial < 500; ++trial) {
    Hex8 p = unit_cube();
    for (auto& q : p) q += Vec3(d(rng), d(rng), d(rng));
    EXPECT_TRUE(hex_valid_exact(p)) << trial;
    EXPECT_FALSE(hex_inverted(p));
    EXPECT_GT(hex_scaled_jacobian(p), 0.0);
  }
}

TEST(HexQuality, ExactValidityAgreesWithDenseSampling) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> d(-0.55, 0.55);
  int sampled_invalid = 0, exact_invalid = 0, undecided = 0, positive_corner_invalid = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    Hex8 p = unit_cube();
    for (auto& q : p) q += Vec3(d(rng), d(rng), d(rng));
    const double smin = sampled_min_det(p, 10);
    const HexValidity v = hex_validity(p);
    const auto bounds = hex_jacobian_bounds(p);
    EXPECT_LE(bounds[0], smin + 1e-12);
    if (smin <= 0.0) {
      ++sampled_invalid;
      EXPECT_FALSE(v.valid) << trial;
    }
    if (!v.valid) {
      ++exact_invalid;
      positive_corner_invalid += !hex_inverted(p);
      if (v.decided) {
        EXPECT_LE(hex_jacobian_det(p, v.witness[0], v.witness[1], v.witness[2]), 0.0);
      } else {
        ++undecided;
        EXPECT_LE(sampled_min_det(p, 60), 1e-6 * std::max(std::abs(bounds[0]), bounds[1]));
      }
    }
  }
  EXPECT_GT(sampled_invalid, 50);  // the sample exercises both outcomes
  EXPECT_LT(exact_invalid, 1000);
  EXPECT_GE(exact_invalid, sampled_invalid);
  EXPECT_LE(undecided, 2);
  EXPECT_GE(positive_corner_invalid, 1);  // the case the corner test misses (4 with this seed)
  RecordProperty("invalid_with_positive_corners", positive_corner_invalid);
}

TEST(QuadQuality, ByHand) {
  const std::array<Vec3, 4> square = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  EXPECT_DOUBLE_EQ(quad_scaled_jacobian(square), 1.0);
  const double c = std::cos(M_PI / 3), s = std::sin(M_PI / 3);
  const std::array<Vec3, 4> rhombus = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1 + c, s, 0),
                                       Vec3(c, s, 0)};
  EXPECT_NEAR(quad_scaled_jacobian(rhombus), s, 1e-15);
  // A dart: corner 2 pushed past the diagonal 1-3 is reflex, its signed corner area is negative.
  const std::array<Vec3, 4> dart = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0.5, 0.5, 0),
                                    Vec3(0, 2, 0)};
  // corner 2: e1 = p2 - p1 = (-1.5, 0.5), e2 = p3 - p2 = (-0.5, 1.5): cross = -2.25 + 0.25 = -2,
  // lengths sqrt(2.5) each, normal +z: SJ = -2 / 2.5 = -0.8.
  EXPECT_NEAR(quad_scaled_jacobian(dart), -0.8, 1e-15);
  const std::array<Vec3, 4> collapsed = {Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(1, 1, 0),
                                         Vec3(0, 1, 0)};
  EXPECT_EQ(quad_scaled_jacobian(collapsed), 0.0);
}

TEST(Stats, KnownVector) {
  const Stats s = compute_stats({0.1, 0.5, -0.2, 0.9, 0.3, 0.2, 1.0, 0.7});
  // sorted: -0.2 0.1 0.2 0.3 0.5 0.7 0.9 1.0; position q/100 * 7.
  EXPECT_EQ(s.count, 8u);
  EXPECT_DOUBLE_EQ(s.min, -0.2);
  EXPECT_DOUBLE_EQ(s.max, 1.0);
  EXPECT_NEAR(s.median, 0.4, 1e-15);
  EXPECT_NEAR(s.p1, -0.2 + 0.07 * 0.3, 1e-15);
  EXPECT_NEAR(s.p5, -0.2 + 0.35 * 0.3, 1e-15);
  EXPECT_NEAR(s.mean, 3.5 / 8, 1e-15);
  EXPECT_EQ(s.below_0, 1u);
  EXPECT_EQ(s.below_02, 2u);
  EXPECT_EQ(s.below_03, 3u);
  std::array<std::size_t, 20> h{};
  h[8] = 1;   // -0.2 in [-0.2, -0.1)
  h[11] = 1;  // 0.1
  h[12] = 1;  // 0.2 in [0.2, 0.3)
  h[13] = 1;
  h[15] = 1;
  h[17] = 1;
  h[19] = 2;  // 0.9 and 1.0
  EXPECT_EQ(s.histogram, h);
  const Stats one = compute_stats({0.25});
  EXPECT_EQ(one.p1, 0.25);
  EXPECT_EQ(one.median, 0.25);
  EXPECT_EQ(compute_stats({}).count, 0u);
}

// n^3 unit cubes, the interior nodes jittered, plus one inside-negative hex appended.
Mesh grid_mesh(int n, double jitter, unsigned seed) {
  Mesh m;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-jitter, jitter);
  auto id = [n](int i, int j, int k) { return static_cast<Index>(i + (n + 1) * (j + (n + 1) * k)); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const bool inner = i > 0 && j > 0 && k > 0 && i < n && j < n && k < n;
        m.nodes.add(Vec3(i, j, k) + (inner ? Vec3(d(rng), d(rng), d(rng)) : Vec3::Zero()));
      }
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        Hex h;
        for (int c = 0; c < 8; ++c)
          h[c] = id(i + kHexCornerRef[c][0], j + kHexCornerRef[c][1], k + kHexCornerRef[c][2]);
        m.hexes.push_back(h);
      }
  return m;
}

TEST(HexQuality, MeshDeterministicAcrossThreads) {
  Mesh m = grid_mesh(12, 0.16, 2);  // jitter < 1/6: every grid hex is valid
  Hex bad;
  const Hex8 q = inside_negative_hex(1.0, 3.0);
  for (int c = 0; c < 8; ++c) bad[c] = m.nodes.add(q[c] + Vec3(100, 0, 0));
  m.hexes.push_back(bad);
  Context one, two;
  one.threads = 1;
  two.threads = 2;
  const HexQuality a = hex_quality(m, one), b = hex_quality(m, two);
  EXPECT_EQ(a.scaled_jacobian, b.scaled_jacobian);
  EXPECT_EQ(a.volume, b.volume);
  EXPECT_EQ(a.sj.mean, b.sj.mean);
  EXPECT_EQ(a.invalid, b.invalid);
  EXPECT_EQ(a.inverted, 0u);
  EXPECT_EQ(a.invalid, 1u);  // the appended hex
  EXPECT_NEAR(a.volume, 12.0 * 12 * 12 + hex_volume(q), 1e-9);
  for (Index h = 0; h < m.num_hexes(); ++h)
    EXPECT_NEAR(a.scaled_jacobian[h], hex_scaled_jacobian(m.hex_points(h)), 1e-12);
  EXPECT_EQ(a.sj.min, a.scaled_jacobian[a.worst]);
  EXPECT_EQ(a.sj.count, static_cast<std::size_t>(m.num_hexes()));
}

TEST(QuadQuality, MeshAreaAndCounts) {
  Mesh m;
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i <= 2; ++i) m.nodes.add(Vec3(i, j, 0));
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i)
      m.quads.push_back({i + 3 * j, i + 1 + 3 * j, i + 1 + 3 * (j + 1), i + 3 * (j + 1)});
  m.nodes.set_point(4, Vec3(1.3, 1.2, 0));
  const QuadQuality q = quad_quality(m);
  EXPECT_NEAR(q.area, 4.0, 1e-12);  // a planar patch: moving an interior node keeps the total area
  EXPECT_EQ(q.inverted, 0u);
  EXPECT_GT(q.sj.min, 0.0);
  EXPECT_LT(q.sj.min, 1.0);
  m.nodes.set_point(4, Vec3(1.9, 1.9, 0));  // the corner of quad 3 at node 4 becomes reflex
  const QuadQuality r = quad_quality(m);
  EXPECT_EQ(r.inverted, 1u);
  EXPECT_EQ(r.worst, 3);
  EXPECT_LT(r.sj.min, 0.0);
}

TEST(QuadQuality, OrientedSignsByTheNormal) {
  const std::array<Vec3, 4> sq = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  EXPECT_DOUBLE_EQ(oriented_quad_scaled_jacobian(sq, Vec3(0, 0, 1)), 1.0);
  EXPECT_DOUBLE_EQ(oriented_quad_scaled_jacobian(sq, Vec3(0, 0, -1)), -1.0);
  EXPECT_DOUBLE_EQ(quad_scaled_jacobian({sq[0], sq[3], sq[2], sq[1]}), 1.0);  // Verdict: unsigned
}

// Four quads of the analytic cylinder across its seam (u -0.2..0.2, z 0..1), nodes owned as a
// surface mesher leaves them: the bottom and top rows by the circles (vertices 0 and 1 at u = 0),
// the middle node at u = 0 by the seam line, the rest by the face. One quad is then written
// clockwise about the outward normal: Verdict's SJ does not change, the oriented one is negative.
TEST(QuadQuality, QuadFlippedAgainstTheCadFaceIsInverted) {
  const test::UnitCylinder cad;
  Mesh m;
  const double us[3] = {-0.2, 0.0, 0.2};
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      const double u = us[i] < 0 ? us[i] + test::UnitCylinder::kTwoPi : us[i], z = 0.5 * j;
      Owner o{OwnerDim::kSurface, 0, u, z};
      if (j != 1) o = i == 1 ? Owner{OwnerDim::kVertex, j / 2} : Owner{OwnerDim::kCurve, j / 2, u};
      else if (i == 1) o = {OwnerDim::kCurve, 2, z};
      m.nodes.add(Vec3(std::cos(u), std::sin(u), z), o);
    }
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      m.quads.push_back({i + 3 * j, i + 1 + 3 * j, i + 1 + 3 * (j + 1), i + 3 * (j + 1)});
      m.quad_face.push_back(0);
    }
  const QuadQuality good = quad_quality(m, cad);
  EXPECT_EQ(good.inverted, 0u);
  const QuadQuality plain = quad_quality(m);
  for (Index q = 0; q < 4; ++q) EXPECT_DOUBLE_EQ(good.scaled_jacobian[q], plain.scaled_jacobian[q]);
  std::swap(m.quads[2][1], m.quads[2][3]);  // quad 2 (u -0.2..0, z 0.5..1) now clockwise
  EXPECT_EQ(quad_quality(m).inverted, 0u);  // unoriented: not seen
  const QuadQuality flipped = quad_quality(m, cad);
  EXPECT_EQ(flipped.inverted, 1u);
  EXPECT_EQ(flipped.worst, 2);
  EXPECT_DOUBLE_EQ(flipped.scaled_jacobian[2], -plain.scaled_jacobian[2]);
  m.quad_face.clear();  // no CAD face known: the plain quality
  EXPECT_EQ(quad_quality(m, cad).inverted, 0u);
}

}  // namespace
}  // namespace geode
