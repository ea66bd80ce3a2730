// Regression: `geode mesh l_bracket.stp --scheme geode --hexes 20000` exited 3 from 2419527 on
// (necklace hexes invalid near (50, 0, 63.8)): its first run, H = 4.0221, meshes the surface at
// 2H = 8.04 with two quads across the 2.5-wide walls between the holes and the plate's edge, and
// paving left three quads of faces 1 and 14 with three nodes on one straight curve (a 180-degree
// corner, scaled Jacobian 0), on which no necklace hex is valid. The surface now repairs them
// (mesher/surface/split_flat_boundary.h). One run at that size (no count search) without the
// improvement, which took 66-354 s wall of this test on the loaded machine (the whole run, valid
// after improvement, is measured by hand: README Geode row): the necklace must pass and the dicing
// must give the mesh; the exit is 3 when some diced hex is invalid before improvement.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/run_geode.h"

namespace fs = std::filesystem;

TEST(LBracketGeode, SharedLBracketAtTheSizeThatFailedGetsItsNecklace) {
  const std::string model = std::string(GEODE_MODELS_DIR) + "/l_bracket.stp";
  if (!fs::exists(model)) GTEST_SKIP() << model << " absent";
  const fs::path dir = geode::test::fresh_dir("l_bracket_geode");
  const fs::path out = dir / "l.vtu", js = dir / "l.json";
  const auto r = geode::test::run_geode({"mesh", model, "--scheme", "geode", "--size",
                                         "4.022146105074862", "--threads", "2", "-q",
                                         "--improve-rounds", "0", "--allow-invalid", "--json",
                                         js.string(), "-o", out.string()},
                                        dir);
  // 3 only for invalid hexes (then written, --allow-invalid); a failed necklace writes no JSON.
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 3) << r.err;
  ASSERT_TRUE(fs::exists(js)) << r.err;
  ASSERT_TRUE(fs::exists(out));
  const nlohmann::json j = nlohmann::json::parse(geode::test::slurp(js));
  EXPECT_GT(j["hexes"].get<long>(), 20000);
  // The necklace passed on the repaired surface (it failed on every quad with a flat corner).
  const auto& nk = j["geode"]["volumes"][0]["necklace"];
  EXPECT_GT(nk["min_scaled_jacobian"].get<double>(), 0.0);
  EXPECT_EQ(j["geode"]["improve"]["rounds"].get<int>(), 0);
}
