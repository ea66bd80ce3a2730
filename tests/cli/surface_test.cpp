// `geode surface` on the project's sample models: exit 0, every quad positive, every volume's
// boundary watertight, every node on the CAD, and the mesh read back with the same quad count.
// The same run with 2 threads gives the same file (faces are assembled in face-id order).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/cli/run_geode.h"

namespace fs = std::filesystem;

namespace {

struct Case {
  const char* model;
  std::vector<std::string> extra;  // options (a coarser size keeps paving of the holed faces fast)
};

nlohmann::json run_surface(const Case& c, const fs::path& dir, const std::string& out,
                           int threads = 1) {
  std::vector<std::string> args = {"surface", std::string(GEODE_SAMPLE_DIR) + "/" + c.model,
                                   "-o", (dir / out).string(), "--json", "-",
                                   "--threads", std::to_string(threads)};
  args.insert(args.end(), c.extra.begin(), c.extra.end());
  const geode::test::RunResult r = geode::test::run_geode(args, dir);
  EXPECT_EQ(r.exit_code, 0) << c.model << ": " << r.err;
  if (r.exit_code != 0) return {};
  return nlohmann::json::parse(r.out);
}

class SurfaceCli : public ::testing::TestWithParam<Case> {};

TEST_P(SurfaceCli, PositiveWatertightOnCad) {
  const Case c = GetParam();
  const fs::path dir = geode::test::fresh_dir(std::string("surface_") + c.model);
  const nlohmann::json j = run_surface(c, dir, "out.vtu");
  ASSERT_FALSE(j.is_null());
  EXPECT_GT(j["quads"].get<long>(), 0);
  EXPECT_EQ(j["hexes"].get<long>(), 0);
  EXPECT_EQ(j["quad_quality"]["inverted"].get<long>(), 0);
  EXPECT_GT(j["quad_quality"]["scaled_jacobian"]["min"].get<double>(), 0.0);
  EXPECT_TRUE(j["watertight_all"].get<bool>());
  for (const auto& v : j["watertight"]) {
    EXPECT_TRUE(v["closed"].get<bool>()) << v.dump();
    EXPECT_TRUE(v["oriented"].get<bool>()) << v.dump();
    EXPECT_EQ(v["euler_characteristic"].get<long>() % 2, 0) << v.dump();
  }
  EXPECT_LE(j["cad_distance"]["max_rel"].get<double>(), 1e-7);
  EXPECT_EQ(j["cad_distance"]["projection_failures"].get<long>(), 0);
  EXPECT_EQ(j["cad_distance"]["off_owner"].get<long>(), 0);
  EXPECT_TRUE(j["surface"]["failed_faces"].empty());
  // Interior valence histogram sums to the interior node count.
  long sum = 0;
  for (const auto& [k, n] : j["valence"]["histogram"].items()) sum += n.get<long>();
  EXPECT_EQ(sum, j["valence"]["interior_nodes"].get<long>());
  // The written file measures the same with `geode quality`.
  const geode::test::RunResult q =
      geode::test::run_geode({"quality", (dir / "out.vtu").string(), "--json", "-"}, dir);
  ASSERT_EQ(q.exit_code, 0) << q.err;
  const nlohmann::json qj = nlohmann::json::parse(q.out);
  EXPECT_EQ(qj["quads"], j["quads"]);
  EXPECT_TRUE(qj["boundary"]["closed"].get<bool>());
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Samples, SurfaceCli,
                         ::testing::Values(Case{"cylinder.step", {}},
                                           Case{"box_hole.step", {"--size", "4"}},
                                           Case{"cone.step", {}},
                                           Case{"cube_circles.step", {}}),
                         [](const auto& info) {
                           std::string n = info.param.model;
                           return n.substr(0, n.find('.'));
                         });

TEST(SurfaceCliDeterminism, SameFileAtTwoThreads) {
  const Case c{"cube_circles.step", {}};
  const fs::path dir = geode::test::fresh_dir("surface_det");
  ASSERT_FALSE(run_surface(c, dir, "a.msh", 1).is_null());
  ASSERT_FALSE(run_surface(c, dir, "b.msh", 2).is_null());
  EXPECT_EQ(geode::test::slurp(dir / "a.msh"), geode::test::slurp(dir / "b.msh"));
  fs::remove_all(dir);
}

TEST(SurfaceCliBadInput, MissingFileExits2) {
  const fs::path dir = geode::test::fresh_dir("surface_bad");
  const auto r = geode::test::run_geode({"surface", (dir / "nope.step").string(), "-o",
                                         (dir / "x.vtu").string()}, dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_FALSE(fs::exists(dir / "x.vtu"));
  fs::remove_all(dir);
}

}  // namespace
