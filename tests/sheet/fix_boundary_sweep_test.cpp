// fix-boundary on a real defect: a coarse sweep of the project's sample cylinder (`geode mesh
// cylinder.step --size 8`, made at test time: 147 hexes). The cap is paved with few quads, so the
// quads at its rim have two edges on the circle and the swept hexes there have two sides on the
// lateral cylinder (at nearly 180 degrees): 21 such hexes. A pillow sheet under the boundary gives
// every boundary hex exactly one boundary side (Mitchell and Tautges 1995), all valid.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "geometry/cad_model.h"
#include "mesher/core/quality.h"
#include "mesher/core/validate.h"
#include "mesher/sheet/fix_boundary.h"
#include "tests/sheet/geode_case.h"

namespace geode {
namespace {

TEST(FixBoundarySweep, CoarseCylinderSweepLosesItsHexesWithTwoSidesOnTheCylinder) {
  namespace fs = std::filesystem;
  const std::string step = std::string(GEODE_SAMPLE_DIR) + "/cylinder.step";
  if (!fs::exists(GEODE_EXE) || !fs::exists(step)) GTEST_SKIP() << "geode or cylinder.step not built";
  const fs::path dir = fs::temp_directory_path() / "geode_sheet_fix_sweep";
  fs::create_directories(dir);
  const std::string exo = (dir / "cylinder_s8.exo").string();
  const std::string cmd = std::string("\"") + GEODE_EXE + "\" mesh \"" + step +
                          "\" --size 8 --quiet -o \"" + exo + "\"";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  Mesh mesh;
  CadModel cad;
  AssociateReport ar;
  ASSERT_TRUE(test::load_geode_case(exo, step, mesh, cad, ar));
  ASSERT_EQ(ar.without_face, 0);
  Context two;
  two.threads = 2;
  ASSERT_EQ(hex_quality(mesh, two).invalid, 0u);
  Mesh out;
  FixBoundaryReport r;
  ASSERT_TRUE(fix_boundary(mesh, &cad, {}, out, &r, two).ok());
  // The defect is there (the count depends on the paving of the cap, so only a lower bound).
  EXPECT_GE(r.before.same_face_hexes, 4) << "no hex with two sides on one CAD face to fix";
  EXPECT_EQ(r.before.unknown_face_quads, 0);
  EXPECT_TRUE(r.changed);
  EXPECT_EQ(r.after.same_face_hexes, 0);
  EXPECT_EQ(r.after.bad_dihedral_hexes, 0);
  EXPECT_EQ(find_boundary_defects(out).same_face_hexes, 0);  // measured anew on the result
  // One pillow hex per boundary quad, and every boundary hex has exactly one boundary side.
  const std::vector<HexSide> before = boundary_sides_on_faces(mesh, {});
  EXPECT_EQ(out.num_hexes(), mesh.num_hexes() + static_cast<Index>(before.size()));
  std::vector<int> per(out.num_hexes(), 0);
  for (const HexSide& s : boundary_sides_on_faces(out, {})) ++per[s.first];
  EXPECT_EQ(std::count_if(per.begin(), per.end(), [](int c) { return c >= 2; }), 0);
  const HexQuality hq = hex_quality(out, two);
  EXPECT_EQ(hq.invalid, 0u);
  EXPECT_GT(hq.sj.min, 0.1);
  EXPECT_TRUE(check_conformity(out).ok());
  CadCheckOptions co;
  co.bbox_diagonal = cad.bbox().diagonal();
  const CadCheckReport c = check_cad(out, cad, co);
  EXPECT_TRUE(c.ok()) << c.off_owner << " off owner, first " << c.first_off_owner;
  EXPECT_LE(c.max_distance, 1e-6);
  std::printf("cylinder --size 8: %d hexes, %d with two sides on one CAD face -> %d hexes, %d, "
              "min SJ %.4f\n", static_cast<int>(mesh.num_hexes()),
              static_cast<int>(r.before.same_face_hexes), static_cast<int>(out.num_hexes()),
              static_cast<int>(r.after.same_face_hexes), hq.sj.min);
}

}  // namespace
}  // namespace geode
