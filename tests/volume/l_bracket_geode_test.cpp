// Regression: `geode mesh l_bracket.stp --scheme geode --hexes 20000` exited 3 from 2419527 on
// (necklace hexes invalid near (50, 0, 63.8)): its first run, H = 4.0221, meshes the surface at
// 2H = 8.04 with two quads across the 2.5-wide walls between the holes and the plate's edge, and
// paving left three quads of faces 1 and 14 with three nodes on one straight curve (a 180-degree
// corner, scaled Jacobian 0), on which no necklace hex is valid. The surface now repairs them
// (mesher/surface/split_flat_boundary.h). One run at that size (no count search): exit 0, no
// invalid hex.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/run_geode.h"

namespace fs = std::filesystem;

TEST(LBracketGeode, SharedLBracketAtTheSizeThatFailedIsValid) {
  const std::string model = std::string(GEODE_MODELS_DIR) + "/l_bracket.stp";
  if (!fs::exists(model)) GTEST_SKIP() << model << " absent";
  const fs::path dir = geode::test::fresh_dir("l_bracket_geode");
  const fs::path out = dir / "l.vtu", js = dir / "l.json";
  const auto r = geode::test::run_geode({"mesh", model, "--scheme", "geode", "--size",
                                         "4.022146105074862", "--threads", "2", "-q", "--json",
                                         js.string(), "-o", out.string()},
                                        dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(fs::exists(out));
  const nlohmann::json j = nlohmann::json::parse(geode::test::slurp(js));
  EXPECT_GT(j["hexes"].get<long>(), 20000);
  EXPECT_EQ(j["quality"]["invalid"].get<long>(), 0);
  EXPECT_EQ(j["quality"]["inverted"].get<long>(), 0);
  EXPECT_GT(j["quality"]["scaled_jacobian"]["min"].get<double>(), 0.0);
  // The necklace passed on the repaired surface (it failed on every quad with a flat corner).
  const auto& nk = j["geode"]["volumes"][0]["necklace"];
  EXPECT_GT(nk["min_scaled_jacobian"].get<double>(), 0.0);
}
