// CadModel::imprint_merge: shared faces after the general fuse (CATALOGUE.md figures), overlap
// detection and the three policies.
#include <gtest/gtest.h>

#include "tests/geometry/test_util.h"

namespace geode {
namespace {

using test::sample;
using test::shared;

ImprintReport imprint(CadModel& m, OverlapPolicy p, Status* st = nullptr) {
  ImprintOptions opt;
  opt.overlap = p;
  ImprintReport r;
  Status s = m.imprint_merge(opt, r);
  if (st) *st = s;
  else EXPECT_TRUE(s.ok()) << s.message;
  return r;
}

std::size_t count_shared(const CadModel& m) {
  std::size_t n = 0;
  for (const CadFace& f : m.faces()) n += f.volumes.size() == 2;
  return n;
}

TEST(ImprintMerge, Assembly3PartsShareFaces) {
  CadModel m = test::load_ok(sample("assembly3.step"));
  EXPECT_EQ(count_shared(m), 0u);
  ImprintReport r = imprint(m, OverlapPolicy::kError);
  EXPECT_EQ(r.volumes_before, 3u);
  EXPECT_EQ(r.shared_faces, 2u);  // base/block and block/boss
  EXPECT_EQ(count_shared(m), 2u);
  EXPECT_TRUE(r.overlaps.empty());
  ASSERT_EQ(m.num_volumes(), 3);
  EXPECT_EQ(m.volumes()[0].name, "base");
  EXPECT_EQ(m.volumes()[2].name, "boss");
  // A shared face bounds both volumes, and both list it.
  for (Index f = 0; f < m.num_faces(); ++f)
    for (Index v : m.faces()[f].volumes) {
      const auto fs = m.faces_of_volume(v);
      EXPECT_NE(std::find(fs.begin(), fs.end(), f), fs.end());
    }
  EXPECT_NEAR(m.volumes()[1].volume, 48000, 1e-6);
}

TEST(ImprintMerge, Boxes8Has12SharedFaces) {
  const std::string p = shared("boxes8.brep");
  GEODE_REQUIRE_FILE(p);
  CadModel m = test::load_ok(p);
  ImprintReport r = imprint(m, OverlapPolicy::kError);
  EXPECT_EQ(r.shared_faces, 12u);
  EXPECT_EQ(m.num_volumes(), 8);
  EXPECT_TRUE(r.overlaps.empty());
}

TEST(ImprintMerge, BoxSphereOverlapPolicies) {
  const std::string p = shared("box_sphere_imprint.brep");
  GEODE_REQUIRE_FILE(p);
  {
    CadModel m = test::load_ok(p);
    ImprintReport r = imprint(m, OverlapPolicy::kKeep);
    EXPECT_EQ(m.num_volumes(), 4);  // fragment -> 4 solids
    EXPECT_EQ(r.shared_faces, 5u);
    ASSERT_EQ(r.overlaps.size(), 1u);
    EXPECT_EQ(r.overlaps[0].a, 0);
    EXPECT_EQ(r.overlaps[0].b, 2);
    // The sphere r = 10 is centred on a box corner: one octant lies inside the box.
    EXPECT_NEAR(r.overlaps[0].common_volume, 4.0 / 3.0 * M_PI * 1000 / 8, 1e-3);
  }
  {
    CadModel m = test::load_ok(p);
    Status s;
    ImprintReport r = imprint(m, OverlapPolicy::kError, &s);
    EXPECT_EQ(s.code, StatusCode::kBadInput);
    EXPECT_NE(s.message.find(p), std::string::npos) << s.message;
    EXPECT_NE(s.message.find("volumes 0 (volume0) and 2 (volume2) overlap by 523.6 mm^3"),
              std::string::npos) << s.message;
    EXPECT_EQ(r.overlaps.size(), 1u);
  }
  {
    CadModel m = test::load_ok(p);
    ImprintReport r = imprint(m, OverlapPolicy::kSubtract);
    EXPECT_EQ(m.num_volumes(), 3);
    EXPECT_EQ(r.overlaps.size(), 1u);  // reported, then removed
    double total = 0;
    for (const CadVolume& v : m.volumes()) total += v.volume;
    // Nothing counted twice: the sum is the union's volume.
    double before = 0;
    CadModel orig = test::load_ok(p);
    for (const CadVolume& v : orig.volumes()) before += v.volume;
    EXPECT_NEAR(total, before - r.overlaps[0].common_volume, 1e-3);
  }
}

TEST(ImprintMerge, As1Has88SharedFaces) {
  const std::string p = shared("as1_assembly.stp");
  GEODE_REQUIRE_FILE(p);
  CadModel m = test::load_ok(p);
  ImprintReport r = imprint(m, OverlapPolicy::kError);
  EXPECT_EQ(r.shared_faces, 88u);
  EXPECT_EQ(m.num_volumes(), 18);
  EXPECT_TRUE(r.overlaps.empty());
}

TEST(ImprintMerge, MotorOverlapsReported) {
  const std::string p = shared("motor_assembly.brep");
  GEODE_REQUIRE_FILE(p);
  CadModel m = test::load_ok(p);
  Status s;
  ImprintReport r = imprint(m, OverlapPolicy::kError, &s);
  EXPECT_EQ(s.code, StatusCode::kBadInput);
  EXPECT_NE(s.message.find("use --overlap subtract|keep"), std::string::npos);
  ASSERT_EQ(r.overlaps.size(), 2u);  // fragment 17 -> 19 solids
  EXPECT_EQ(m.num_volumes(), 19);
  for (const Overlap& o : r.overlaps) {
    EXPECT_LT(o.a, o.b);
    EXPECT_GT(o.common_volume, 0.0);
    EXPECT_NE(s.message.find("volumes " + std::to_string(o.a) + " "), std::string::npos) << s.message;
  }
}

TEST(ImprintMerge, CompsolidSharedFaceKept) {
  const std::string p = shared("compsolid_blocks.brep");
  GEODE_REQUIRE_FILE(p);
  CadModel m = test::load_ok(p);
  EXPECT_EQ(count_shared(m), 1u);  // shared in the file already
  ImprintReport r = imprint(m, OverlapPolicy::kError);
  EXPECT_EQ(r.shared_faces, 1u);
  EXPECT_EQ(m.num_volumes(), 2);
}

TEST(ImprintMerge, DeterministicIds) {
  CadModel a = test::load_ok(sample("assembly3.step")), b = test::load_ok(sample("assembly3.step"));
  imprint(a, OverlapPolicy::kError);
  imprint(b, OverlapPolicy::kError);
  ASSERT_EQ(a.num_faces(), b.num_faces());
  for (Index f = 0; f < a.num_faces(); ++f) {
    EXPECT_EQ(a.faces()[f].area, b.faces()[f].area);
    EXPECT_EQ(a.faces()[f].volumes, b.faces()[f].volumes);
  }
}

}  // namespace
}  // namespace geode
