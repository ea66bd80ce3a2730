#include "mesher/curve/size_field.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>

#include "mesher/curve/interval_problem.h"
#include "mesher/curve/intervals.h"
#include "tests/curve/analytic_cad.h"

namespace geode {
namespace {

using test::make_box;
using test::make_cylinder;

TEST(SizeField, KdTreeEqualsBruteForceClosure) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0), uh(0.01, 0.5);
  std::vector<Vec3> pts;
  std::vector<double> h;
  for (int i = 0; i < 3000; ++i) { pts.emplace_back(u(rng), u(rng), u(rng)); h.push_back(uh(rng)); }
  const double H = 0.4, hmin = 0.02, g = 1.25;
  SizeField sf;
  sf.build(pts, h, H, hmin, g);
  for (int q = 0; q < 2000; ++q) {
    const Vec3 p(1.5 * u(rng), 1.5 * u(rng), 1.5 * u(rng));
    double expect = H;
    for (std::size_t i = 0; i < pts.size(); ++i)
      expect = std::min(expect, std::max(h[i], hmin) + (g - 1.0) * (p - pts[i]).norm());
    expect = std::max(expect, hmin);
    ASSERT_NEAR(sf.at(p), expect, 1e-14) << q;
  }
}

TEST(SizeField, GradationLimitHolds) {
  SizeField sf;
  sf.build({Vec3::Zero()}, {0.01}, 1.0, 0.001, 1.2);
  EXPECT_DOUBLE_EQ(sf.at(Vec3::Zero()), 0.01);
  EXPECT_NEAR(sf.at(Vec3(1, 0, 0)), 0.01 + 0.2, 1e-15);
  EXPECT_DOUBLE_EQ(sf.at(Vec3(10, 0, 0)), 1.0);  // capped at H
  EXPECT_EQ(SizeField(0.5).at(Vec3(3, 4, 5)), 0.5);
}

TEST(SizeField, BaseSizeFromTargetHexes) {
  SizeOptions o;
  o.target_hexes = 1000;
  o.volume = 8.0;
  EXPECT_NEAR(base_size(o), 0.2, 1e-15);
  o.size = 0.3;
  EXPECT_EQ(base_size(o), 0.3);
  SizeOptions bad;
  SizeField sf;
  EXPECT_EQ(build_size_field(make_box(1, 1, 1), bad, sf, {}).code, StatusCode::kBadInput);
}

// The pipeline the lead calls: size field -> interval program -> counts.
IntervalResult intervals_for(const CadQuery& cad, const SizeOptions& so, SizeField& sf) {
  EXPECT_TRUE(build_size_field(cad, so, sf, {}).ok());
  IntervalProblem pb;
  IntervalBuildOptions bo;
  bo.max_angle_deg = so.max_angle_deg;
  EXPECT_TRUE(build_interval_problem(cad, sf.fn(), bo, pb, {}).ok());
  IntervalResult r;
  const Status st = assign_intervals(pb, {}, r, {});
  EXPECT_TRUE(st.ok()) << st.message;
  return r;
}

TEST(SizeField, UniformBoxGetsLengthOverH) {
  const auto box = make_box(2.0, 1.0, 0.5);
  SizeOptions so;
  so.size = 0.25;
  SizeField sf;
  const IntervalResult r = intervals_for(box, so, sf);
  EXPECT_EQ(sf.num_sources(), 0);
  for (Index c = 0; c < box.num_curves(); ++c) {
    const double len = box.curves[c].hi;
    EXPECT_EQ(r.count[c], std::lround(len / 0.25)) << "curve " << c;
  }
}

TEST(SizeField, CurvatureGivesAtLeastTwoPiOverMaxAngle) {
  const double r = 1.0;
  const auto cyl = make_cylinder(r, 3.0);
  SizeOptions so;
  so.size = 10.0;            // far coarser than the circle
  so.max_angle_deg = 20.0;
  so.min_size_ratio = 0.01;  // the floor (H / 100 = 0.1) must not hide the curvature size
  SizeField sf;
  const IntervalResult res = intervals_for(cyl, so, sf);
  EXPECT_GE(res.count[0], 18);  // 360 / 20
  EXPECT_GE(res.count[1], 18);
  EXPECT_EQ(res.count[0] % 2, 0);  // a disk alone needs an even count
  // The size on the lateral face is bounded by angle * radius.
  EXPECT_LE(sf.at(Vec3(r, 0, 1.5)), 20.0 * M_PI / 180.0 * r + 1e-12);
}

// At an H far above the model (the sizes `geode mesh --hexes N` tries on a part whose count has a
// floor) the floor min_size_ratio x H (here 5) is coarser than the circles' edges, which their
// turning sets at any H (16 edges of ~0.4). The curvature sources keep their size below that
// floor (SizeOptions::curve_curvature_floor), so the lateral face is graded from the circles'
// edges instead of being sized at the floor.
TEST(SizeField, CurveCurvatureIsNotHiddenByTheFloor) {
  const double r = 1.0;
  const auto cyl = make_cylinder(r, 3.0);
  SizeOptions so;
  so.size = 100.0;
  SizeField sf;
  const IntervalResult res = intervals_for(cyl, so, sf);
  const double curvature = 25.0 * M_PI / 180.0 * r;
  EXPECT_GE(res.count[0], 15);  // 360 / 25
  EXPECT_LE(sf.at(Vec3(r, 0, 0)), curvature + 1e-9);
  EXPECT_LE(sf.at(Vec3(r, 0, 1.5)), curvature + 0.3 * 1.5 + 1e-9);
  // Without it, the floor.
  so.curve_curvature_floor = 10.0;  // x the diagonal (4.1): the floor is min_size_ratio x H
  SizeField floored;
  ASSERT_TRUE(build_size_field(cyl, so, floored, {}).ok());
  EXPECT_NEAR(floored.at(Vec3(r, 0, 0)), 5.0, 1e-12);
}

TEST(SizeField, ThinSlabGetsTwoIntervalsAcross) {
  const double t = 0.2;
  const auto slab = make_box(5.0, 4.0, t);
  SizeOptions so;
  so.size = 1.0;
  SizeField sf;
  const IntervalResult r = intervals_for(slab, so, sf);
  for (Index c = 0; c < slab.num_curves(); ++c) {
    if (std::abs(slab.curves[c].dir.z()) > 0.5) {
      EXPECT_GE(r.count[c], 2) << "curve " << c << " across the thickness";
    }
  }
  // Wall thickness: the size in the middle of the big faces is about t / 2 (not H).
  EXPECT_LE(sf.at(Vec3(2.5, 2.0, t)), 0.5 * t + 0.3 * 5.0 / 12.0);
}

TEST(SizeField, SliverDoesNotBlowUp) {
  // A 1 x 1 x 1e-4 plate: the floor H / 20 bounds the refinement; 2 across is impossible.
  const auto plate = make_box(1.0, 1.0, 1e-4);
  SizeOptions so;
  so.size = 0.5;
  SizeField sf;
  const IntervalResult r = intervals_for(plate, so, sf);
  EXPECT_GE(sf.at(Vec3(0.5, 0.5, 0)), 0.5 / 20 - 1e-15);
  Index total = 0;
  for (Index n : r.count) total += n;
  EXPECT_LE(total, 8 * 1 / (0.5 / 20) + 4 * 2);  // 8 long edges at the floor size at most
  for (Index c = 0; c < plate.num_curves(); ++c)
    if (std::abs(plate.curves[c].dir.z()) > 0.5) { EXPECT_EQ(r.count[c], 1); }
}

// A wedge prism: a right triangle in x-z (legs l along x, l tan(alpha) along z, the apex at x = l)
// extruded d along y. Its top and bottom faces share the apex line (x = l, z = 0) at alpha.
test::AnalyticCad make_wedge(double l, double alpha, double d) {
  test::AnalyticCad cad;
  const double w = l * std::tan(alpha);
  for (double y : {0.0, d}) {
    cad.add_vertex(Vec3(0, y, 0));
    cad.add_vertex(Vec3(0, y, w));
    cad.add_vertex(Vec3(l, y, 0));
  }
  for (auto [a, b] :
       {std::pair{0, 1}, {1, 2}, {0, 2}, {3, 4}, {4, 5}, {3, 5}, {0, 3}, {1, 4}, {2, 5}})
    cad.add_line(a, b);
  const Vec3 center(l / 3, d / 2, w / 3);
  std::vector<Index> fs;
  for (std::vector<Index> c :
       {std::vector<Index>{0, 1, 2}, {3, 4, 5}, {0, 2, 5, 3}, {1, 2, 5, 4}, {0, 1, 4, 3}}) {
    Vec3 mid = Vec3::Zero();
    for (Index v : c) mid += cad.verts[v] / static_cast<double>(c.size());
    const Vec3 n = (cad.verts[c[1]] - cad.verts[c[0]]).cross(cad.verts[c.back()] - cad.verts[c[0]]);
    if (n.dot(mid - center) < 0) std::reverse(c.begin() + 1, c.end());
    fs.push_back(cad.add_plane_polygon(c));
  }
  cad.add_volume(fs);
  return cad;
}

TEST(SizeField, WedgeEdgeIsNoWall) {
  // Top and bottom meet at the apex line at 10 degrees. Within min_across x H (2) of that line
  // they form a wedge, not a wall: the size is not pulled down towards the line, where the
  // thickness goes to 0. Farther than that the wedge is a wall again: at x = 2.5, 3.5 from the
  // line, it is 3.5 tan 10 deg = 0.62 thick, so the size there is about 0.62 / 2.
  const auto wedge = make_wedge(6.0, 10.0 * 3.14159265358979323846 / 180.0, 4.0);
  SizeOptions so;
  so.size = 1.0;
  SizeField sf;
  ASSERT_TRUE(build_size_field(wedge, so, sf, {}).ok());
  for (int k = 1; k < 8; ++k) {
    const double y = 4.0 * k / 8;
    EXPECT_GE(sf.at(Vec3(5.9, y, 0.0)), 0.5) << "the wedge's edge was sized as a wall at y = " << y;
    EXPECT_LE(sf.at(Vec3(2.5, y, 0.0)), 0.45)
        << "the wedge's body was not sized as a wall at y = " << y;
  }
}

}  // namespace
}  // namespace geode
