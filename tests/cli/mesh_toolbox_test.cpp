// `geode mesh` toolbox options (issue 6): the stepped shaft sg1_revolved revolves about its axis;
// volumes meshed in parallel give the same bytes at 1 and 2 threads, with time and memory per
// volume in the JSON; `--config mesh.toml` forces a scheme
// and the sweep's faces per volume (by id or STEP name) and fixes interval counts; a bad config is
// one line naming the file and exits 2; a forced scheme the volume cannot take exits 3.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/cli/mesh_run.h"

namespace fs = std::filesystem;

namespace geode {
namespace {

using test::mesh;
using test::MeshRun;

fs::path write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p;
}

std::string sample(const char* name) { return std::string(GEODE_SAMPLE_DIR) + "/" + name; }

TEST(MeshToolbox, Boxes8InParallelIsByteIdenticalWithTimeAndMemoryPerVolume) {
  const std::string model = std::string(GEODE_MODELS_DIR) + "/boxes8.brep";
  if (!fs::exists(model)) GTEST_SKIP() << model << " not found (GEODE_MODELS_DIR)";
  const fs::path dir = test::fresh_dir("toolbox_threads");
  const MeshRun a = mesh(model, dir / "t1.vtu", {"--hexes", "4000", "--threads", "1"});
  const MeshRun b = mesh(model, dir / "t2.vtu", {"--hexes", "4000", "--threads", "2"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const std::string ta = test::slurp(dir / "t1.vtu"), tb = test::slurp(dir / "t2.vtu");
  EXPECT_GT(ta.size(), 1000u);
  EXPECT_TRUE(ta == tb) << "the .vtu differs between 1 and 2 threads";
  ASSERT_EQ(b.j["routes"].size(), 8u);
  for (const auto& r : b.j["routes"]) {
    EXPECT_GT(r["hexes"].get<long>(), 0);
    EXPECT_GE(r["time_s"].get<double>(), 0.0);
    EXPECT_GT(r["peak_rss_mb"].get<double>(), 0.0);
  }
}

// auto routes the stepped shaft to the rotational sweep (tried before the multisweep): its
// meridian section turned about the axis, the 4 annular caps re-meshed as polar grids.
TEST(MeshToolbox, SteppedShaftRevolvesValidNearTheHexCount) {
  const std::string model = std::string(GEODE_MODELS_DIR) + "/sg1_revolved.stp";
  if (!fs::exists(model)) GTEST_SKIP() << model << " not found (GEODE_MODELS_DIR)";
  const fs::path dir = test::fresh_dir("toolbox_sg1");
  const MeshRun r = mesh(model, dir / "s.vtu", {"--hexes", "8000"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(r.j["routes"].size(), 1u);
  const auto& route = r.j["routes"][0];
  ASSERT_EQ(route["scheme"], "sweep") << route.dump();
  ASSERT_TRUE(route.contains("revolve")) << route.dump();
  EXPECT_FALSE(route.contains("multisweep")) << route.dump();
  EXPECT_EQ(route["revolve"]["caps"].size(), 4u);
  EXPECT_EQ(route["revolve"]["side_faces"].size(), 12u);
  EXPECT_GT(route["revolve"]["section_quads"].get<long>(), 0);
  EXPECT_EQ(r.j["quality"]["invalid"].get<long>(), 0);
  // Measured 7,632 hexes, min 0.625 (the multisweep it replaced: 7,660, min 0.362).
  EXPECT_GE(r.j["quality"]["scaled_jacobian"]["min"].get<double>(), 0.3);
  EXPECT_TRUE(r.j["conformity"]["ok"].get<bool>());
  EXPECT_TRUE(r.j["watertight"]["ok"].get<bool>());
  EXPECT_LE(r.j["cad_distance"]["max_rel"].get<double>(), 1e-6);
  EXPECT_NEAR(r.j["hexes"].get<double>() / 8000, 1.0, 0.25);
}

// --hexes N within 25% where every volume is Geode (26 hexes per boundary quad made at 2H, 4 per
// tet: hex_count.h) and where it sweeps (~ V / H^3), on the sample cylinder. Geode's count falls
// in steps as H grows (~5,000 at any H above ~5, set by the rims' curvature sizes; then steps of
// 10 to 80%), so its target sits between steps and may take several runs.
TEST(MeshToolbox, HexCountWithin25PercentForGeodeAndSweep) {
  const std::string model = sample("cylinder.step");
  ASSERT_TRUE(fs::exists(model)) << "the sample models are built with the tests";
  const fs::path dir = test::fresh_dir("toolbox_hex_count");
  for (const auto& [scheme, n] : {std::pair<std::string, double>{"geode", 8000},
                                  std::pair<std::string, double>{"sweep", 3000}}) {
    SCOPED_TRACE(scheme);
    const MeshRun r = mesh(model, dir / (scheme + ".vtu"),
                           {"--scheme", scheme, "--hexes", std::to_string(static_cast<long>(n)),
                            "--improve-rounds", "2"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NEAR(r.j["hexes"].get<double>() / n, 1.0, 0.25);
    const auto& hc = r.j["hex_count"];
    EXPECT_TRUE(hc["within_25_percent"].get<bool>()) << hc.dump();
    EXPECT_EQ(hc["note"].get<std::string>(), "");
    const long kept = hc["kept_run"].get<long>();
    ASSERT_GE(kept, 0);
    EXPECT_EQ(hc["runs"][kept]["hexes"].get<double>(), r.j["hexes"].get<double>());
    EXPECT_EQ(hc["runs"][kept]["size"].get<double>(), r.j["size"].get<double>());
  }
  // Below the floor the search stops there and says so.
  const MeshRun low = mesh(model, dir / "low.vtu",
                           {"--scheme", "geode", "--hexes", "2000", "--improve-rounds", "2"});
  ASSERT_EQ(low.exit_code, 0) << low.err;
  EXPECT_TRUE(low.j["hex_count"]["floor"].get<bool>()) << low.j["hex_count"].dump();
  EXPECT_NE(low.err.find("warning:"), std::string::npos) << low.err;
}

TEST(MeshToolbox, ConfigForcesTheSweepFacesByName) {
  const std::string model = sample("cylinder.step");
  ASSERT_TRUE(fs::exists(model)) << "the sample models are built with the tests";
  const fs::path dir = test::fresh_dir("toolbox_config");
  const MeshRun a = mesh(model, dir / "auto.vtu", {"--hexes", "2000"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto& r0 = a.j["routes"][0];
  ASSERT_EQ(r0["scheme"], "sweep");
  const long src = r0["source_face"], tgt = r0["target_face"];
  const std::string name = a.j["blocks"][0]["name"];
  // The other way round, by name.
  const fs::path cfg = write(dir / "mesh.toml", "[[volume]]\nname = \"" + name +
                                                    "\"\nscheme = \"sweep\"\nsource = " +
                                                    std::to_string(tgt) + "\ntarget = " +
                                                    std::to_string(src) + "\n");
  const MeshRun c = mesh(model, dir / "c.vtu", {"--hexes", "2000", "--config", cfg.string()});
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_EQ(c.j["routes"][0]["scheme"], "sweep");
  EXPECT_EQ(c.j["routes"][0]["source_face"].get<long>(), tgt);
  EXPECT_EQ(c.j["routes"][0]["target_face"].get<long>(), src);
  EXPECT_NE(c.j["routes"][0]["reason"].get<std::string>().find("mesh.toml"), std::string::npos);
  EXPECT_EQ(c.j["quality"]["invalid"].get<long>(), 0);
}

TEST(MeshToolbox, ConfigFixesIntervalCounts) {
  const std::string model = sample("cylinder.step");
  ASSERT_TRUE(fs::exists(model)) << "the sample models are built with the tests";
  const fs::path dir = test::fresh_dir("toolbox_intervals");
  const MeshRun a = mesh(model, dir / "auto.vtu", {"--hexes", "2000"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const long layers = a.j["routes"][0]["layers"];
  const auto along = a.j["routes"][0]["along_curves"];
  ASSERT_FALSE(along.empty());
  // Every curve along the sweep fixed at layers + 3: the sweep has that many layers.
  std::string table = "[[volume]]\nid = 0\nintervals = { ";
  for (std::size_t i = 0; i < along.size(); ++i)
    table += (i ? ", " : "") + std::to_string(along[i].get<long>()) + " = " + std::to_string(layers + 3);
  const fs::path cfg = write(dir / "mesh.toml", table + " }\n");
  const MeshRun c = mesh(model, dir / "c.vtu", {"--hexes", "2000", "--config", cfg.string()});
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_EQ(c.j["routes"][0]["layers"].get<long>(), layers + 3);
  EXPECT_EQ(c.j["quality"]["invalid"].get<long>(), 0);
}

TEST(MeshToolbox, ConfigForcingMapOnACylinderExits3) {
  const std::string model = sample("cylinder.step");
  ASSERT_TRUE(fs::exists(model)) << "the sample models are built with the tests";
  const fs::path dir = test::fresh_dir("toolbox_config_map");
  const fs::path cfg = write(dir / "mesh.toml", "[[volume]]\nid = 0\nscheme = \"map\"\n");
  const MeshRun m = mesh(model, dir / "m.vtu", {"--config", cfg.string()});
  EXPECT_EQ(m.exit_code, 3);
  EXPECT_NE(m.err.find("cannot be meshed by map"), std::string::npos) << m.err;
  EXPECT_NE(m.err.find("mesh.toml:1"), std::string::npos) << m.err;
  EXPECT_FALSE(fs::exists(dir / "m.vtu"));
}

TEST(MeshToolbox, BadConfigIsOneLineNamingTheFileAndExits2) {
  const std::string model = sample("cylinder.step");
  ASSERT_TRUE(fs::exists(model)) << "the sample models are built with the tests";
  const fs::path dir = test::fresh_dir("toolbox_bad_config");
  struct Case { const char* text; const char* says; };
  const Case cases[] = {
      {"[[volume]]\nid = 0\nschem = \"map\"\n", "unknown key \"schem\""},
      {"[[volume]]\nid = 7\n", "volume id"},
      {"[[volume]]\nname = \"nope\"\n", "no volume is named"},
      {"[[volume]]\nid = 0\nscheme = \"pave\"\n", "scheme must be"},
      {"[[volume]]\nid = 0\nsource = 0\n", "both source and target"},
      {"[[volume]]\nid = 0\nintervals = { 999 = 3 }\n", "not a curve id"},
      {"[[volume]\nid = 0\n", "mesh.toml:1"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const fs::path cfg = write(dir / "mesh.toml", c.text);
    const MeshRun m = mesh(model, dir / "x.vtu", {"--config", cfg.string()});
    EXPECT_EQ(m.exit_code, 2);
    EXPECT_NE(m.err.find(cfg.string() + ":"), std::string::npos) << m.err;
    EXPECT_NE(m.err.find(c.says), std::string::npos) << m.err;
    EXPECT_EQ(std::count(m.err.begin(), m.err.end(), '\n'), 1) << m.err;
    EXPECT_FALSE(fs::exists(dir / "x.vtu"));
  }
}

}  // namespace
}  // namespace geode
