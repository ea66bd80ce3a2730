// freecad/GeodeMesh.FCMacro run headless with freecadcmd (Debian freecad-python3): it opens a
// model, exports it to STEP, runs geode with options from environment variables, and imports the
// result as a FEM mesh whose node and element counts must equal geode's JSON summary.
#include <gtest/gtest.h>

#include "tests/analyst/tools.h"

namespace geode {
namespace {

namespace fs = std::filesystem;
using test::shell_quote;

struct MacroRun {
  test::RunResult run;
  nlohmann::json result;
};

// Runs the macro with HOME in a fresh folder (FreeCAD writes its config there on first start).
MacroRun run_macro(const fs::path& dir, const std::string& input, const std::string& command,
                   const std::string& args) {
  fs::create_directories(dir / "home");
  const fs::path result = dir / "result.json";
  const std::string cmd = "env HOME=" + shell_quote((dir / "home").string()) +
                          " GEODE_EXE=" + shell_quote(GEODE_EXE) +
                          " GEODE_INPUT=" + shell_quote(input) +
                          " GEODE_COMMAND=" + shell_quote(command) +
                          " GEODE_ARGS=" + shell_quote(args) +
                          " GEODE_RESULT=" + shell_quote(result.string()) +
                          " timeout 300 freecadcmd " + shell_quote(GEODE_FREECAD_MACRO);
  MacroRun m;
  m.run = test::run_shell(cmd, dir, "freecad");
  if (fs::exists(result)) m.result = nlohmann::json::parse(test::slurp(result), nullptr, false);
  return m;
}

std::string model(const std::string& name) {
  return (fs::path(GEODE_SAMPLE_DIR) / name).string();
}

TEST(FreeCadMacro, SurfaceMeshCountsAndGroupsMatchGeodeSummary) {
  if (test::find_program("freecadcmd").empty()) GTEST_SKIP() << "freecadcmd not installed";
  if (!fs::exists(model("assembly3.step"))) GTEST_SKIP() << "sample models missing";
  const fs::path dir = test::fresh_dir("freecad_surface");
  const MacroRun m = run_macro(dir, model("assembly3.step"), "surface", "--hexes 3000");
  ASSERT_TRUE(m.result.is_object()) << m.run.out << m.run.err;
  ASSERT_TRUE(m.result.value("ok", false)) << m.result.dump(1);
  EXPECT_EQ(m.run.exit_code, 0);
  const nlohmann::json& s = m.result["summary"];
  ASSERT_GT(s["quads"].get<long>(), 100);
  EXPECT_EQ(m.result["nodes"], s["nodes"]);
  EXPECT_EQ(m.result["faces"], s["quads"]);
  EXPECT_EQ(m.result["volumes"], s["hexes"]);
  // One group per ELSET: the quads of each CAD face; together they hold every quad.
  long in_groups = 0;
  for (const auto& [name, n] : m.result["groups"].items()) in_groups += n.get<long>();
  EXPECT_EQ(in_groups, s["quads"].get<long>());
  EXPECT_GT(m.result["groups"].size(), 3u);
  EXPECT_EQ(m.result["objects"].size(), 1u);  // the imported assembly is one Part::Feature
}

TEST(FreeCadMacro, SecondOrderSurfaceMeshKeepsTheNodeCount) {
  if (test::find_program("freecadcmd").empty()) GTEST_SKIP() << "freecadcmd not installed";
  if (!fs::exists(model("cylinder.step"))) GTEST_SKIP() << "sample models missing";
  const fs::path dir = test::fresh_dir("freecad_order2");
  // Needs `geode surface --order 2` (cli/cmd_surface.cpp calling apply_order, cli/order2_output.h).
  const test::RunResult help = test::run_geode({"surface", "--help"}, dir);
  if (help.out.find("--order") == std::string::npos)
    GTEST_SKIP() << "geode surface has no --order yet";
  const MacroRun m = run_macro(dir, model("cylinder.step"), "surface", "--hexes 2000 --order 2");
  ASSERT_TRUE(m.result.value("ok", false)) << m.result.dump(1);
  EXPECT_EQ(m.result["nodes"], m.result["summary"]["order2"]["nodes"]);
  EXPECT_EQ(m.result["faces"], m.result["summary"]["quads"]);
}

// geode's own error message reaches the user, and freecadcmd exits non-zero.
TEST(FreeCadMacro, ReportsGeodeErrorMessage) {
  if (test::find_program("freecadcmd").empty()) GTEST_SKIP() << "freecadcmd not installed";
  if (!fs::exists(model("cylinder.step"))) GTEST_SKIP() << "sample models missing";
  const fs::path dir = test::fresh_dir("freecad_error");
  const MacroRun m = run_macro(dir, model("cylinder.step"), "surface", "--size -3");
  ASSERT_TRUE(m.result.is_object()) << m.run.out << m.run.err;
  EXPECT_FALSE(m.result.value("ok", true));
  EXPECT_EQ(m.run.exit_code, 1);
  const std::string e = m.result.value("error", std::string());
  EXPECT_NE(e.find("geode failed (exit 1)"), std::string::npos) << e;
  EXPECT_NE(e.find("--size"), std::string::npos) << e;  // CLI11's message names the option
}

// The default command, `geode mesh`: while the volume mesher is missing it fails and the macro
// shows geode's message; once it works the FEM mesh must match its summary.
TEST(FreeCadMacro, DefaultMeshCommandMatchesSummaryOrShowsTheError) {
  if (test::find_program("freecadcmd").empty()) GTEST_SKIP() << "freecadcmd not installed";
  if (!fs::exists(model("cylinder.step"))) GTEST_SKIP() << "sample models missing";
  const fs::path dir = test::fresh_dir("freecad_mesh");
  const MacroRun m =
      run_macro(dir, model("cylinder.step"), "mesh", "--hexes 500 --improve-rounds 1");
  ASSERT_TRUE(m.result.is_object()) << m.run.out << m.run.err;
  if (m.result.value("ok", false)) {
    EXPECT_EQ(m.result["nodes"], m.result["summary"]["nodes"]);
    EXPECT_EQ(m.result["volumes"], m.result["summary"]["hexes"]);
    EXPECT_GT(m.result["volumes"].get<long>(), 0);
  } else {
    EXPECT_EQ(m.run.exit_code, 1);
    // geode's exit code and its "geode: ..." message lines, passed through. (The mesh of
    // FreeCAD's STEP export may differ in detail from that of the original file, so the message
    // itself is not compared.)
    const test::RunResult direct =
        test::run_geode({"mesh", model("cylinder.step"), "-o", (dir / "x.inp").string(),
                         "--hexes", "500", "--improve-rounds", "1"}, dir);
    ASSERT_NE(direct.exit_code, 0);
    const std::string e = m.result.value("error", std::string());
    EXPECT_NE(e.find("geode failed (exit " + std::to_string(direct.exit_code) + "): geode: "),
              std::string::npos) << e << "\n" << direct.err;
  }
}

}  // namespace
}  // namespace geode
