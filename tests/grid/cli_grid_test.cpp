// `geode grid` end to end on a shared model (skipped when the models are absent) and on an STL box
// written inline.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "io/stl_reader.h"

namespace {

std::string model(const std::string& name) { return std::string(GEODE_MODELS_DIR) + "/" + name; }

TEST(CliGrid, TorusValidOnTheCad) {
  if (!std::filesystem::exists(model("torus.brep"))) GTEST_SKIP() << "no shared models";
  const std::string out = ::testing::TempDir() + "geode_grid_torus.vtu";
  const std::string js = ::testing::TempDir() + "geode_grid_torus.json";
  const std::string cmd = std::string(GEODE_EXE) + " grid " + model("torus.brep") + " -o " + out +
                          " --hexes 5000 --json " + js + " 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream f(js);
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_EQ(j["quality"]["invalid"], 0);
  EXPECT_GE(j["quality"]["scaled_jacobian"]["min"].get<double>(), 0.3);
  EXPECT_TRUE(j["conformity"]["ok"].get<bool>());
  EXPECT_TRUE(j["boundary"]["closed"].get<bool>());
  EXPECT_LT(j["cad_distance"]["max_rel"].get<double>(), 1e-6);
  EXPECT_LT(std::abs(j["volume"]["rel_error"].get<double>()), 0.01);
  EXPECT_EQ(j["blocks"].size(), 1u);
}

// A 3 x 2 x 1.5 box as 12 triangles: its creases become 12 curves and 8 corners, all captured;
// the mesh is valid and its boundary on the triangles.
TEST(CliGrid, StlBoxCreasesCaptured) {
  std::vector<geode::Vec3> p;
  for (int k = 0; k < 8; ++k) p.emplace_back(3.0 * (k & 1), 2.0 * (k >> 1 & 1), 1.5 * (k >> 2 & 1));
  const std::vector<std::array<geode::Index, 3>> t = {
      {0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
      {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  const std::string stl = ::testing::TempDir() + "geode_grid_box.stl";
  ASSERT_TRUE(geode::write_stl(stl, p, t).ok());
  const std::string out = ::testing::TempDir() + "geode_grid_box.vtu";
  const std::string js = ::testing::TempDir() + "geode_grid_box.json";
  const std::string cmd = std::string(GEODE_EXE) + " grid " + stl + " -o " + out +
                          " --size 0.25 --json " + js + " 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream f(js);
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_EQ(j["quality"]["invalid"], 0);
  EXPECT_EQ(j["grid"]["stl_features"]["faces"], 6);
  EXPECT_EQ(j["grid"]["stl_features"]["curves"], 12);
  EXPECT_EQ(j["grid"]["stl_features"]["vertices"], 8);
  EXPECT_EQ(j["grid"]["skin"]["curves_captured"], 12);
  EXPECT_EQ(j["grid"]["skin"]["vertices_captured"], 8);
  EXPECT_LT(j["triangle_distance"]["max_rel"].get<double>(), 1e-12);
  EXPECT_TRUE(j["conformity"]["ok"].get<bool>());
  EXPECT_LT(std::abs(j["volume"]["rel_error"].get<double>()), 0.01);
}

// --fill-notches was the opt-in before filling became the default (65eeda3); old command lines
// that pass it still run.
TEST(CliGrid, FillNotchesIsStillAccepted) {
  std::vector<geode::Vec3> p;
  for (int k = 0; k < 8; ++k) p.emplace_back(3.0 * (k & 1), 2.0 * (k >> 1 & 1), 1.5 * (k >> 2 & 1));
  const std::vector<std::array<geode::Index, 3>> t = {
      {0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
      {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  const std::string stl = ::testing::TempDir() + "geode_grid_fill.stl";
  ASSERT_TRUE(geode::write_stl(stl, p, t).ok());
  const std::string out = ::testing::TempDir() + "geode_grid_fill.vtu";
  const std::string cmd = std::string(GEODE_EXE) + " grid " + stl + " -o " + out +
                          " --size 0.5 --fill-notches 2>/dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

}  // namespace
