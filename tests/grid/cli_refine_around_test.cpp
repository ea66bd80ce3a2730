// `geode refine MESH --around plane:... --sheets 3` end to end on a box mesh written inline, and
// `--around face:ID --cad MODEL` on a box mesh through the shared cylinder's lateral face.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "io/mesh_io.h"
#include "mesher/core/quality.h"
#include "mesher/core/validate.h"
#include "tests/core/test_meshes.h"

namespace geode {
namespace {

std::string tmp(const std::string& name) {
  return ::testing::TempDir() + "geode_refine_around_" + name;
}

TEST(CliRefineAround, ObliquePlaneThreeSheetsEachSide) {
  Mesh box = test::grid_mesh(5, 5, 5);
  Block b;
  b.id = 1;
  b.name = "box";
  box.blocks = {b};
  const Status ws = write_mesh(tmp("box.vtu"), box);
  ASSERT_TRUE(ws.ok()) << ws.message;
  const std::string out = tmp("box_around.vtu"), js = tmp("box_around.json");
  std::remove(out.c_str());
  const std::string cmd = std::string(GEODE_EXE) + " refine " + tmp("box.vtu") + " -o " + out +
                          " --around plane:2.4,2.6,2.5,0.3,-1,0.7 --sheets 3 --json " + js +
                          " 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream f(js);
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_EQ(j["quality"]["invalid"], 0);
  EXPECT_TRUE(j["conformity"]["ok"].get<bool>());
  EXPECT_EQ(j["refine_around"]["sheets_diced"], 2);
  const Index cut = j["refine_around"]["cut_quads"];
  EXPECT_EQ(j["hexes"], 125 + 8 * cut);
  EXPECT_LT(j["refine_around"]["max_surface_distance"].get<double>(), 1e-9);
  // The written mesh: valid, conformal, and its "cut" side set faces on the plane.
  Mesh m;
  ASSERT_TRUE(read_mesh(out, m).ok());
  EXPECT_EQ(hex_quality(m).invalid, 0u);
  EXPECT_TRUE(check_conformity(m).ok());
  const Vec3 o(2.4, 2.6, 2.5), n = Vec3(0.3, -1, 0.7).normalized();
  Index on = 0;
  for (const SideSet& s : m.side_sets)
    if (s.name == "cut")
      for (std::size_t i = 0; i < s.hex.size(); ++i)
        for (int c = 0; c < 4; ++c) {
          EXPECT_LT(std::abs((m.nodes.point(m.hexes[s.hex[i]][kHexFaces[s.side[i]][c]]) - o).dot(n)), 1e-9);
          ++on;
        }
  EXPECT_EQ(on, 4 * cut);
}

// A 8 x 4 x 8 box of 10-unit cells at x 53..133, |y| <= 20, z 100..180, through which the lateral
// face of cylinder.brep (r 100 about the z axis, z 0..300) passes at x 98.0..100, meeting the
// box's y sides at 78 degrees, 3.0 to 5.0 units from the grid plane x = 103. NOT valid yet with
// |y| <= 40 (66 degrees at the sides; 6 hexes stay invalid where the cut meets the y sides) nor
// with the box at x 50..130, where the face runs within 2 units of the grid plane x = 100 (240).
TEST(CliRefineAround, CadFaceThroughABox) {
  const std::string cad = std::string(GEODE_MODELS_DIR) + "/cylinder.brep";
  if (!std::filesystem::exists(cad)) GTEST_SKIP() << "no shared models";
  Mesh box = test::grid_mesh(8, 4, 8);
  for (Index v = 0; v < box.nodes.size(); ++v)
    box.nodes.set_point(v, Vec3(53, -20, 100) + 10.0 * box.nodes.point(v));
  Block b;
  b.id = 1;
  b.name = "box";
  box.blocks = {b};
  ASSERT_TRUE(write_mesh(tmp("cylbox.vtu"), box).ok());
  // The lateral face is the one whose cut is non-empty; ids are the CAD's (0..2).
  int found = 0;
  for (int face = 0; face < 3; ++face) {
    const std::string out = tmp("cylbox_around.vtu"), js = tmp("cylbox_around.json");
    std::remove(js.c_str());
    const std::string cmd = std::string(GEODE_EXE) + " refine " + tmp("cylbox.vtu") + " -o " + out +
                            " --cad " + cad + " --around face:" + std::to_string(face) +
                            " --sheets 2 --json " + js + " 2>/dev/null";
    const int rc = std::system(cmd.c_str());
    if (!std::filesystem::exists(js)) continue;
    std::ifstream f(js);
    const nlohmann::json j = nlohmann::json::parse(f);
    const Index cut = j["refine_around"]["cut_quads"];
    if (cut == 0) continue;
    ++found;
    EXPECT_EQ(rc, 0) << cmd;
    EXPECT_EQ(j["quality"]["invalid"], 0);
    EXPECT_TRUE(j["conformity"]["ok"].get<bool>());
    EXPECT_GE(cut, 32);  // the face crosses all 4 x 8 columns of cells along x
    EXPECT_LT(j["refine_around"]["max_surface_distance"].get<double>(), 1e-9 * 100);
    Mesh m;
    ASSERT_TRUE(read_mesh(out, m).ok());
    EXPECT_EQ(hex_quality(m).invalid, 0u);
    Index on = 0;
    for (const SideSet& s : m.side_sets)
      if (s.name == "cut")
        for (std::size_t i = 0; i < s.hex.size(); ++i)
          for (int c = 0; c < 4; ++c) {
            const Vec3 p = m.nodes.point(m.hexes[s.hex[i]][kHexFaces[s.side[i]][c]]);
            EXPECT_NEAR(std::hypot(p.x(), p.y()), 100.0, 1e-7);
            ++on;
          }
    EXPECT_EQ(on, 4 * cut);
  }
  EXPECT_EQ(found, 1);
}

}  // namespace
}  // namespace geode
