// CadModel::load: counts of the sample and third-party models (CATALOGUE.md), names and
// placements from STEP assemblies, deterministic ids, and bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/geometry/test_util.h"

namespace geode {
namespace {

using test::data;
using test::sample;
using test::shared;

struct Counts {
  const char* file;
  Index solids, faces;
};

TEST(LoadModel, SampleModelCounts) {
  const Counts expected[] = {{"box_hole.step", 1, 7},     {"cylinder.step", 1, 3},
                             {"l_bracket.step", 1, 9},    {"cube_circles.step", 1, 12},
                             {"square_duct.step", 1, 22}, {"cone.step", 1, 3},
                             {"assembly3.step", 3, 15}};
  for (const Counts& c : expected) {
    SCOPED_TRACE(c.file);
    CadModel m = test::load_ok(sample(c.file));
    EXPECT_EQ(m.num_volumes(), c.solids);
    EXPECT_EQ(m.num_faces(), c.faces);
    for (const CadVolume& v : m.volumes()) EXPECT_GT(v.volume, 0.0);
  }
}

TEST(LoadModel, SampleModelGeometry) {
  CadModel box = test::load_ok(sample("box_hole.step"));
  // 100 x 60 x 40 box minus a r = 12 through-hole.
  EXPECT_NEAR(box.volumes()[0].volume, 100 * 60 * 40 - M_PI * 144 * 40, 1e-6 * 240000);
  EXPECT_NEAR(box.bbox().hi.x() - box.bbox().lo.x(), 100, 1e-6);
  EXPECT_EQ(box.volumes()[0].name, "box_hole");
  CadModel cc = test::load_ok(sample("cube_circles.step"));
  int circles = 0;
  for (const CadCurve& c : cc.curves()) circles += c.type == CurveType::kCircle;
  EXPECT_EQ(circles, 6);
  EXPECT_NEAR(cc.volumes()[0].volume, 1e6, 1e-3);
}

TEST(LoadModel, AssemblyNamesAndPlacements) {
  CadModel m = test::load_ok(sample("assembly3.step"));
  ASSERT_EQ(m.num_volumes(), 3);
  EXPECT_EQ(m.volumes()[0].name, "base");
  EXPECT_EQ(m.volumes()[1].name, "block");
  EXPECT_EQ(m.volumes()[2].name, "boss");
  // The block is modelled at its origin and placed at (30, 30, 10) by the assembly.
  EXPECT_NEAR(m.volumes()[1].bbox.lo.x(), 30, 1e-6);
  EXPECT_NEAR(m.volumes()[1].bbox.lo.z(), 10, 1e-6);
  EXPECT_NEAR(m.volumes()[2].bbox.hi.z(), 60, 1e-6);
}

TEST(LoadModel, SharedModelsMatchCatalogue) {
  // Solids and faces from ../shared/models/CATALOGUE.md (cube_iges_faces: after sewing).
  const Counts expected[] = {
      {"cylinder.brep", 1, 3},         {"l_bracket.stp", 1, 16},       {"plate_holes.stp", 1, 18},
      {"pocket_block.stp", 1, 23},     {"gmsh_part.step", 1, 26},      {"cone.brep", 1, 2},
      {"cone_ideas.igs", 1, 2},        {"torus.brep", 1, 1},           {"sg1_revolved.stp", 1, 16},
      {"screw.step", 1, 10},           {"bent_pipe.brep", 1, 3},       {"square_duct.brep", 1, 14},
      {"exhaust_manifold.brep", 3, 55}, {"box_split_top.brep", 1, 14}, {"compsolid_blocks.brep", 2, 13},
      {"boxes8.brep", 8, 60},          {"box_sphere_imprint.brep", 3, 14},
      {"as1_assembly.stp", 18, 160},   {"motor_assembly.brep", 17, 223},
      {"cube_cyl_pair.step", 2, 9},    {"pump_housing.stp", 1, 119}, {"piattello.stp", 1, 313},
      {"cube_iges_faces.igs", 1, 6}};
  if (!test::exists(test::models_dir())) GTEST_SKIP() << "no " << test::models_dir();
  for (const Counts& c : expected) {
    SCOPED_TRACE(c.file);
    if (!test::exists(shared(c.file))) continue;
    CadModel m = test::load_ok(shared(c.file));
    EXPECT_EQ(m.num_volumes(), c.solids);
    EXPECT_EQ(m.num_faces(), c.faces);
  }
}

TEST(LoadModel, IgesFacesSewnIntoOneSolid) {
  const std::string p = shared("cube_iges_faces.igs");
  GEODE_REQUIRE_FILE(p);
  CadModel m = test::load_ok(p);
  EXPECT_EQ(m.num_volumes(), 1);
  EXPECT_EQ(m.num_faces(), 6);
  EXPECT_EQ(m.num_curves(), 12);
  EXPECT_EQ(m.num_vertices(), 8);
  EXPECT_NEAR(m.volumes()[0].volume, 500.0 * 500 * 500, 1e-3 * 1.25e8);
}

TEST(LoadModel, DegenerateAndPeriodicEntities) {
  const std::string p = shared("cone.brep");
  GEODE_REQUIRE_FILE(p);
  CadModel m = test::load_ok(p);
  int degenerate = 0;
  for (const CadCurve& c : m.curves()) degenerate += c.degenerate;
  EXPECT_EQ(degenerate, 1);  // the apex
  const Index cone = test::first_face_of_type(m, SurfaceType::kCone);
  ASSERT_NE(cone, kNone);
  EXPECT_TRUE(m.faces()[cone].periodic_u);
  EXPECT_TRUE(m.face_range(cone)[0].periodic);
  EXPECT_NEAR(m.face_range(cone)[0].period, 2 * M_PI, 1e-12);
}

TEST(LoadModel, IdsAreDeterministic) {
  std::string p = shared("as1_assembly.stp");
  if (!test::exists(p)) p = sample("assembly3.step");
  CadModel a = test::load_ok(p), b = test::load_ok(p);
  ASSERT_EQ(a.num_faces(), b.num_faces());
  ASSERT_EQ(a.num_curves(), b.num_curves());
  for (Index f = 0; f < a.num_faces(); ++f) {
    EXPECT_EQ(a.faces()[f].area, b.faces()[f].area);
    EXPECT_EQ(a.faces()[f].curves, b.faces()[f].curves);
  }
  for (Index c = 0; c < a.num_curves(); ++c) EXPECT_EQ(a.curves()[c].vertices, b.curves()[c].vertices);
  for (Index v = 0; v < a.num_volumes(); ++v) EXPECT_EQ(a.volumes()[v].name, b.volumes()[v].name);
}

TEST(LoadModel, AdjacencyIsConsistent) {
  CadModel m = test::load_ok(sample("box_hole.step"));
  for (Index f = 0; f < m.num_faces(); ++f) {
    for (Index c : m.curves_of_face(f)) {
      const auto fs = m.faces_of_curve(c);
      EXPECT_NE(std::find(fs.begin(), fs.end(), f), fs.end());
    }
    EXPECT_EQ(m.faces()[f].volumes, std::vector<Index>{0});
  }
  // A closed solid: every non-degenerate curve bounds two faces, or one face twice (a seam).
  for (const CadCurve& c : m.curves()) EXPECT_GE(c.faces.size(), 1u);
  EXPECT_EQ(m.faces_of_volume(0).size(), 7u);
}

void expect_bad(const std::string& path, const std::string& what) {
  SCOPED_TRACE(path);
  CadModel m;
  Status s = CadModel::load(path, m);
  EXPECT_EQ(s.code, StatusCode::kBadInput) << s.message;
  EXPECT_NE(s.message.find(path), std::string::npos) << s.message;
  EXPECT_NE(s.message.find(what), std::string::npos) << s.message;
  EXPECT_EQ(s.message.find('\n'), std::string::npos);
}

TEST(LoadModel, BadInput) {
  expect_bad("/nonexistent/part.step", "no such file");
  expect_bad(std::filesystem::temp_directory_path().string(), "directory");
  expect_bad(test::temp_file("empty.step", ""), "empty");
  expect_bad(test::temp_file("part.stl", "solid x\nendsolid x\n"), "unknown extension");
  expect_bad(test::temp_file("garbage.step", "this is not a STEP file\n\x01\x02garbage;\n"), "STEP");
  expect_bad(test::temp_file("garbage.stp",
                             "ISO-10303-21;\nHEADER;\nENDSEC;\nDATA;\n#1=FOO(#2);\nENDSEC;\n"
                             "END-ISO-10303-21;\n"),
             "STEP");
  expect_bad(test::temp_file("garbage.igs", std::string(400, 'x') + "\n"), "IGES");
  expect_bad(test::temp_file("garbage.brep", "DBRep_DrawableShape\n\nCASCADE Topology V1\n???\n"),
             "BREP");
  expect_bad(data("edge_only.step"), "no solid");
  expect_bad(data("open_shell.step"), "no solid");
  expect_bad(data("open_shell.brep"), "closed shell");
  expect_bad(data("open_faces.igs"), "closed shell");
  expect_bad(data("open_solid.brep"), "open shell");
}

TEST(LoadModel, OpenSolidWithoutHealing) {
  CadModel m;
  LoadOptions opt;
  opt.heal = false;
  Status s = CadModel::load(data("open_solid.brep"), m, opt);
  EXPECT_EQ(s.code, StatusCode::kBadInput);
  EXPECT_NE(s.message.find("free edges"), std::string::npos) << s.message;
}

}  // namespace
}  // namespace geode
