// `geode grid` end to end on a shared model (skipped when the models are absent).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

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

}  // namespace
