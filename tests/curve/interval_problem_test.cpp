// build_interval_problem: the parity rows. Regression case from l_bracket.stp face 1, a plane with
// holes of 19 intervals each: the face's total was even, each hole odd, and paving got stuck
// between two odd fronts far apart. With even_loops (the default) every hole loop is even.
#include "mesher/curve/interval_problem.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/curve/analytic_cad.h"

namespace geode {
namespace {

// A 20 x 10 x 1 box whose top face (normal +z) has two circular holes, each 19 unit intervals
// long (radius 19 / 2 pi about (5, 5, 1) and (15, 5, 1)). Returns the two circles' ids.
std::array<Index, 2> add_two_holes(test::AnalyticCad& cad) {
  Index top = kNone;
  for (Index f = 0; f < cad.num_faces(); ++f)
    if (cad.faces[f].ez.z() > 0.5) top = f;
  EXPECT_NE(top, kNone);
  std::array<Index, 2> circles{};
  const double r = 19.0 / (2 * M_PI);
  for (int i = 0; i < 2; ++i) {
    circles[i] = cad.add_circle(Vec3(5 + 10 * i, 5, 1), Vec3::UnitX(), Vec3::UnitY(), r);
    // A hole is walked clockwise about the outward normal (the face on the left): reversed.
    cad.faces[top].loops.push_back(FaceLoop{{{circles[i], true, 0}}, false});
  }
  return circles;
}

IntervalResult solve(const test::AnalyticCad& cad, bool even_loops, IntervalProblem& pb) {
  IntervalBuildOptions bo;
  bo.even_loops = even_loops;
  EXPECT_TRUE(build_interval_problem(cad, [](const Vec3&) { return 1.0; }, bo, pb, {}).ok());
  IntervalResult r;
  EXPECT_TRUE(assign_intervals(pb, {}, r, {}).ok());
  return r;
}

TEST(IntervalProblem, HoleLoopsAreEvenByDefault) {
  auto cad = test::make_box(20, 10, 1);
  const auto holes = add_two_holes(cad);
  IntervalProblem plain, loops;
  const IntervalResult without = solve(cad, false, plain);
  const IntervalResult with = solve(cad, true, loops);
  // Face parity alone keeps both holes at their goal of 19 (19 + 19 + 60 is even)...
  EXPECT_EQ(plain.faces.size(), static_cast<std::size_t>(cad.num_faces()));
  EXPECT_EQ(without.count[holes[0]], 19);
  EXPECT_EQ(without.count[holes[1]], 19);
  // ... one row per hole makes each even, at the nearest even count.
  EXPECT_EQ(loops.faces.size(), static_cast<std::size_t>(cad.num_faces()) + 2);
  for (Index c : holes) {
    EXPECT_EQ(with.count[c] % 2, 0) << "curve " << c;
    EXPECT_LE(std::abs(with.count[c] - 19), 1) << "curve " << c;
  }
  // Every face row stays even.
  for (std::size_t f = 0; f < loops.faces.size(); ++f) {
    Index sum = 0;
    for (Index c : loops.faces[f].uses) sum += with.count[c];
    EXPECT_EQ(sum % 2, 0) << "row " << f;
  }
}

}  // namespace
}  // namespace geode
