// `geode graft` end to end: a 100 x 60 x 10 plate swept by `geode mesh --scheme sweep`, then a
// cylinder boss (r 12, h 20) grafted on its top. The two STEP files are made with OCCT through
// Gmsh's Python API (Debian python3-gmsh); skipped when that is not installed.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

const char* kMakeModels = R"(
import sys, gmsh
out = sys.argv[1]
gmsh.initialize(); gmsh.option.setNumber("General.Terminal", 0)
gmsh.model.add("plate"); gmsh.model.occ.addBox(0, 0, 0, 100, 60, 10); gmsh.model.occ.synchronize()
gmsh.write(out + "/graft_plate.step"); gmsh.model.remove()
gmsh.model.add("boss"); gmsh.model.occ.addCylinder(50, 30, 10, 0, 0, 20, 12); gmsh.model.occ.synchronize()
gmsh.write(out + "/graft_boss.step"); gmsh.finalize()
)";

TEST(CliGraft, CylinderBossOnASweptPlate) {
  if (std::system("/usr/bin/python3 -c 'import gmsh' >/dev/null 2>&1") != 0) GTEST_SKIP() << "no python3-gmsh";
  const std::string dir = ::testing::TempDir() + "geode_graft";
  std::filesystem::create_directories(dir);
  {
    std::ofstream py(dir + "/make.py");
    py << kMakeModels;
  }
  ASSERT_EQ(std::system(("/usr/bin/python3 " + dir + "/make.py " + dir + " >/dev/null 2>&1").c_str()), 0);
  const std::string exe = GEODE_EXE;
  const std::string plate = dir + "/plate.vtu", plate_js = dir + "/plate.json";
  std::string cmd = exe + " mesh " + dir + "/graft_plate.step --scheme sweep --hexes 3000 -o " + plate +
                    " --json " + plate_js + " 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const std::string out = dir + "/grafted.vtu", js = dir + "/grafted.json";
  cmd = exe + " graft " + plate + " " + dir + "/graft_boss.step -o " + out + " --json " + js + " 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream f(js);
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_EQ(j["quality"]["invalid"], 0);
  EXPECT_TRUE(j["conformity"]["ok"].get<bool>());
  EXPECT_TRUE(j["boundary"]["closed"].get<bool>());
  EXPECT_EQ(j["blocks"].size(), 2u);
  const nlohmann::json& g = j["graft"];
  EXPECT_GT(g["footprint_quads"].get<int>(), 10);
  EXPECT_GT(g["branch_hexes"].get<int>(), 0);
  EXPECT_LT(g["changed_fraction"].get<double>(), 0.10);
  EXPECT_LT(j["branch_cad_distance"]["max_rel"].get<double>(), 1e-6);
}

}  // namespace
