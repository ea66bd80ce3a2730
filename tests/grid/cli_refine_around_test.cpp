// `geode refine MESH --around plane:... --sheets 3` end to end on a box mesh written inline.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "io/mesh_io.h"
#include "mesher/core/quality.h"
#include "mesher/core/validate.h"
#include "tests/core/test_meshes.h"

namespace geode {
namespace {

std::string tmp(const std::string& name) { return ::testing::TempDir() + "geode_grid_" + name; }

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

}  // namespace
}  // namespace geode
