// geometry/project.cpp reuses OCCT's global searches per thread and entity, and skips the trim
// tests of extrema that cannot be nearer than the best found: a global projection must answer the
// same, bit for bit, whatever the thread projected before (here: every point onto every face in
// one order, then again in the reverse order, with another model loaded in between).
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "tests/geometry/test_util.h"

namespace geode {
namespace {

using test::sample;

bool same_bits(const Projection& a, const Projection& b) {
  return a.ok == b.ok && std::memcmp(a.p.data(), b.p.data(), 3 * sizeof(double)) == 0 &&
         std::memcmp(&a.u, &b.u, sizeof a.u) == 0 && std::memcmp(&a.v, &b.v, sizeof a.v) == 0 &&
         std::memcmp(&a.distance, &b.distance, sizeof a.distance) == 0;
}

std::vector<Vec3> points_near_faces(const CadModel& m, int per_face) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const double d = m.bbox().diagonal();
  std::vector<Vec3> pts;
  for (Index f = 0; f < m.num_faces(); ++f) {
    const auto r = m.face_range(f);
    for (int k = 0; k < per_face; ++k) {
      const Vec3 q = m.eval_face(f, r[0].lo + u01(rng) * (r[0].hi - r[0].lo),
                                 r[1].lo + u01(rng) * (r[1].hi - r[1].lo)).p;
      pts.push_back(q + 0.1 * d * Vec3(u01(rng) - 0.5, u01(rng) - 0.5, u01(rng) - 0.5));
    }
  }
  return pts;
}

void expect_projections_repeat(const std::string& path, int per_face) {
  std::vector<Projection> first, first_curves;
  std::vector<Vec3> pts;
  {
    const CadModel m = test::load_ok(path);
    pts = points_near_faces(m, per_face);
    for (const Vec3& p : pts) {
      for (Index f = 0; f < m.num_faces(); ++f) first.push_back(m.project_to_face(f, p));
      for (Index c = 0; c < m.num_curves(); ++c) first_curves.push_back(m.project_to_curve(c, p));
    }
  }
  (void)test::load_ok(sample("cylinder.step")).project_to_face(0, Vec3(1, 2, 3));
  const CadModel m = test::load_ok(path);  // a new model: the thread's searches are rebuilt
  const Index nf = m.num_faces(), nc = m.num_curves();
  Index found = 0;
  for (std::size_t i = pts.size(); i-- > 0;) {
    for (Index f = nf; f-- > 0;) {
      const Projection& a = first[i * nf + f];
      ASSERT_TRUE(same_bits(a, m.project_to_face(f, pts[i]))) << path << " face " << f << " point " << i;
      found += a.ok;
    }
    for (Index c = nc; c-- > 0;)
      ASSERT_TRUE(same_bits(first_curves[i * nc + c], m.project_to_curve(c, pts[i])))
          << path << " curve " << c << " point " << i;
  }
  EXPECT_GT(found, static_cast<Index>(pts.size()));
}

TEST(ProjectCache, GlobalProjectionsRepeatBitForBit) {
  expect_projections_repeat(sample("l_bracket.step"), 4);
  expect_projections_repeat(sample("cylinder.step"), 6);
}

TEST(ProjectCache, SplineFacesOfASharedModelRepeatBitForBit) {
  const std::string path = test::shared("cone_ideas.igs");  // two B-spline faces
  if (!test::exists(path)) GTEST_SKIP() << path << " not found";
  expect_projections_repeat(path, 3);
}

}  // namespace
}  // namespace geode
