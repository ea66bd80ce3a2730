// The analyst options of `geode mesh` and `geode surface` (cli/output_options.h) end to end:
// --order 2 straight from `geode mesh` in the four formats, read back by meshio and Gmsh with the
// right element types and every boundary mid-edge node on the CAD (measured by Gmsh's own
// OpenCASCADE); --report of a Geode mesh rendered in headless Chromium; progress on a terminal,
// the tables on stderr, and --quiet.
#include <gtest/gtest.h>

#include <algorithm>

#include "tests/analyst/tools.h"

namespace geode {
namespace {

namespace fs = std::filesystem;
using test::shell_quote;

std::string sample(const std::string& name) { return (fs::path(GEODE_SAMPLE_DIR) / name).string(); }

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + what.size())) ++n;
  return n;
}

nlohmann::json run_py(const std::string& py, const std::string& script,
                      const std::vector<std::string>& args, const fs::path& dir,
                      const std::string& out) {
  std::string cmd = shell_quote(py) + " " + shell_quote(test::data_path(script));
  for (const auto& a : args) cmd += " " + shell_quote(a);
  const test::RunResult r = test::run_shell(cmd, dir, script);
  EXPECT_EQ(r.exit_code, 0) << cmd << "\n" << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(test::slurp(out), nullptr, false) : nlohmann::json{};
}

// `geode mesh cylinder.step --order 2` to .exo, .msh, .inp and .vtu (the same mesh each time: the
// output is deterministic).
TEST(MeshOrder2, Hex20OfGeodeMeshInEveryFormatIsReadBackAndOnTheCad) {
  const std::string model = sample("cylinder.step");
  if (!fs::exists(model)) GTEST_SKIP() << model << " missing";
  const fs::path dir = test::fresh_dir("mesh_order2");
  const std::string py = test::python_with("meshio, gmsh, numpy", dir);
  if (py.empty()) GTEST_SKIP() << "no python3 with meshio, gmsh and numpy";
  std::vector<std::string> outs;
  std::vector<nlohmann::json> sums;
  for (const char* ext : {".msh", ".exo", ".inp", ".vtu"}) {
    outs.push_back((dir / (std::string("o2") + ext)).string());
    const std::string js = outs.back() + ".json";
    const test::RunResult r = test::run_geode(
        {"mesh", model, "-o", outs.back(), "--scheme", "geode", "--hexes", "600", "--improve-rounds",
         "1", "--order", "2", "--json", js, "--quiet"},
        dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "") << "--quiet prints nothing on success";
    sums.push_back(nlohmann::json::parse(test::slurp(js)));
  }
  const nlohmann::json& j = sums[0];
  const long hexes = j["hexes"].get<long>();
  ASSERT_GT(hexes, 100);
  // Routing would sweep the cylinder: the issue asks for the hex20 of a Geode mesh.
  EXPECT_EQ(j["blocks"][0]["scheme"], "geode");
  EXPECT_EQ(j["quality"]["invalid"], 0);
  const nlohmann::json& o2 = j["order2"];
  EXPECT_EQ(o2["elements"], "hex20");
  EXPECT_EQ(o2["projected"], true);
  EXPECT_EQ(o2["projection_failures"], 0);
  EXPECT_EQ(o2["refused"], 0);
  EXPECT_GT(o2["on_face"].get<long>(), 0);
  EXPECT_GT(o2["on_curve"].get<long>(), 0);
  EXPECT_GT(o2["max_move_rel"].get<double>(), 1e-3);  // the cylinder's edges really are curved
  EXPECT_EQ(o2["nodes"].get<long>(), j["nodes"].get<long>() + o2["edges"].get<long>());
  for (const nlohmann::json& s : sums) {
    EXPECT_EQ(s["hexes"], j["hexes"]);
    EXPECT_EQ(s["order2"]["nodes"], o2["nodes"]);
  }
  // Element types and node order as meshio and Gmsh read them.
  std::vector<std::string> args{(dir / "types.json").string()};
  args.insert(args.end(), outs.begin(), outs.end());
  const nlohmann::json t = run_py(py, "read_order2.py", args, dir, args[0]);
  for (const std::string& o : outs) {
    SCOPED_TRACE(o);
    EXPECT_EQ(t[o]["types"].value("hexahedron20", 0L), hexes) << t[o].dump();
    EXPECT_EQ(t[o]["types"].count("hexahedron"), 0u) << t[o].dump();
    EXPECT_EQ(t[o]["points"], o2["nodes"]);
  }
  EXPECT_EQ(t[outs[0]]["gmsh_types"].value("Hexahedron 20", 0L), hexes) << t[outs[0]].dump();
  EXPECT_GT(t[outs[0]]["gmsh_types"].value("Quadrilateral 8", 0L), 0) << "side sets as quad8";
  // Every boundary node, mid-edge nodes included, on the CAD as Gmsh measures it, in each file.
  for (const std::string& o : outs) {
    const std::string dj = o + ".dist.json";
    const nlohmann::json d = run_py(py, "distance_to_cad.py", {o, model, dj}, dir, dj);
    EXPECT_LT(d.value("max_rel", 1.0), 1e-7) << o << ": " << d.dump();
    EXPECT_GT(d.value("nodes", 0L), o2["boundary_edges"].get<long>()) << o;
  }
}

// `geode mesh --report`: one histogram per block, and the page draws every boundary face in
// headless Chromium without a console message. (The three-part assembly takes over a minute here:
// its reports are in the README gallery, scripts/gallery.sh.)
TEST(MeshReport, GeodeMeshReportRendersInChromium) {
  const std::string model = sample("cylinder.step");
  if (!fs::exists(model)) GTEST_SKIP() << model << " missing";
  const fs::path dir = test::fresh_dir("mesh_report");
  const std::string out = (dir / "a.exo").string(), html = (dir / "a.html").string(),
                    js = (dir / "a.json").string();
  const test::RunResult r = test::run_geode(
      {"mesh", model, "-o", out, "--hexes", "600", "--improve-rounds", "1", "--report", html, "--json",
       js}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Not a terminal: no live progress line, but the end-of-run tables.
  EXPECT_EQ(r.err.find('\r'), std::string::npos);
  EXPECT_NE(r.err.find("stage                      time (s)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("scaled Jacobian (hexes)"), std::string::npos) << r.err;
  const nlohmann::json j = nlohmann::json::parse(test::slurp(js));
  const std::string h = test::slurp(html);
  ASSERT_GE(j["blocks"].size(), 1u);
  EXPECT_EQ(count(h, "<figure class=\"hist\">"), j["blocks"].size());
  for (const auto& b : j["blocks"])
    EXPECT_NE(h.find("block " + std::to_string(b["id"].get<int>()) + " " +
                     b["name"].get<std::string>()), std::string::npos) << b.dump();
  EXPECT_NE(h.find("<th>hexes</th><td>" + std::to_string(j["hexes"].get<long>()) + "</td>"),
            std::string::npos);
  EXPECT_TRUE(j["time_s"].contains("report"));
  const long faces = j["watertight"]["boundary_faces"].get<long>();
  EXPECT_NE(h.find("\"faces_total\":" + std::to_string(faces)), std::string::npos) << faces;
  const std::string chromium = test::find_chromium();
  if (chromium.empty()) GTEST_SKIP() << "chromium is not installed (scripts/deps.sh installs it)";
  const test::Rendered v = test::render_in_chromium(chromium, html, dir);
  ASSERT_EQ(v.run.exit_code, 0) << v.run.err;
  EXPECT_NE(v.drew.find("drew " + std::to_string(faces) + " faces"), std::string::npos)
      << v.drew << "\n" << v.run.err;
  EXPECT_TRUE(v.others.empty()) << "console messages: " << v.others.front();
  ASSERT_TRUE(v.pixels.is_object());
  EXPECT_GT(v.pixels["saturated"].get<double>(), 0.05) << v.pixels.dump();
}

// `geode surface --order 2 --report`: quad8 on the CAD, and the report of the quad mesh.
TEST(SurfaceOutputs, Quad8AndReportOfGeodeSurface) {
  const std::string model = sample("cylinder.step");
  if (!fs::exists(model)) GTEST_SKIP() << model << " missing";
  const fs::path dir = test::fresh_dir("surface_outputs");
  const std::string py = test::python_with("meshio, gmsh, numpy", dir);
  if (py.empty()) GTEST_SKIP() << "no python3 with meshio, gmsh and numpy";
  const std::string out = (dir / "s.msh").string(), html = (dir / "s.html").string(),
                    js = (dir / "s.json").string();
  const test::RunResult r = test::run_geode({"surface", model, "-o", out, "--hexes", "2000",
                                             "--order", "2", "--report", html, "--json", js,
                                             "--quiet"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const nlohmann::json j = nlohmann::json::parse(test::slurp(js));
  EXPECT_EQ(j["order2"]["elements"], "quad8");
  EXPECT_EQ(j["order2"]["projection_failures"], 0);
  EXPECT_EQ(j["order2"]["refused"], 0);
  const nlohmann::json t = run_py(py, "read_order2.py", {(dir / "t.json").string(), out}, dir,
                                  (dir / "t.json").string());
  EXPECT_EQ(t[out]["types"].value("quad8", 0L), j["quads"].get<long>()) << t.dump();
  EXPECT_EQ(t[out]["gmsh_types"].value("Quadrilateral 8", 0L), j["quads"].get<long>());
  const nlohmann::json d = run_py(py, "distance_to_cad.py", {out, model, out + ".d.json"}, dir,
                                  out + ".d.json");
  EXPECT_LT(d.value("max_rel", 1.0), 1e-7) << d.dump();
  const std::string h = test::slurp(html);
  EXPECT_NE(h.find("Worst 25 quads"), std::string::npos);
  EXPECT_EQ(count(h, "<figure class=\"hist\">"), 1u);
}

// On a terminal (a pseudo-terminal from util-linux `script`) `geode surface` draws its stages on
// live lines; --quiet silences everything; on a pipe only the tables appear.
TEST(CommandProgress, LiveLinesOnlyOnATerminalAndQuietSilencesAll) {
  const std::string model = sample("cylinder.step");
  if (!fs::exists(model)) GTEST_SKIP() << model << " missing";
  const std::string script = test::find_program("script");
  if (script.empty()) GTEST_SKIP() << "util-linux script is not installed";
  const fs::path dir = test::fresh_dir("command_progress");
  auto on_tty = [&](const std::string& extra, const std::string& tag) {
    const std::string cmd = shell_quote(GEODE_EXE) + " surface " + shell_quote(model) + " -o " +
                            shell_quote((dir / (tag + ".vtu")).string()) + " --hexes 800" + extra;
    // The child's stderr is the pty: `script` copies it to its stdout.
    return test::run_shell(shell_quote(script) + " -qefc " + shell_quote(cmd) + " /dev/null", dir,
                           tag);
  };
  const test::RunResult tty = on_tty("", "tty");
  ASSERT_EQ(tty.exit_code, 0) << tty.out << tty.err;
  for (const char* stage : {"\r  read_cad", "\r  imprint", "\r  surface", "\r  quality", "\r  write"})
    EXPECT_NE(tty.out.find(stage), std::string::npos) << stage << " in\n" << tty.out;
  EXPECT_NE(tty.out.find("stage                      time (s)"), std::string::npos) << tty.out;
  EXPECT_NE(tty.out.find("scaled Jacobian (quads)"), std::string::npos) << tty.out;
  const test::RunResult quiet = on_tty(" --quiet", "quiet");
  ASSERT_EQ(quiet.exit_code, 0) << quiet.out << quiet.err;
  EXPECT_EQ(quiet.out, "") << "--quiet on a terminal";
  const test::RunResult pipe = test::run_geode(
      {"surface", model, "-o", (dir / "pipe.vtu").string(), "--hexes", "800", "--json", "-"}, dir);
  ASSERT_EQ(pipe.exit_code, 0) << pipe.err;
  EXPECT_EQ(pipe.err.find('\r'), std::string::npos);
  EXPECT_NE(pipe.err.find("scaled Jacobian (quads)"), std::string::npos) << pipe.err;
  EXPECT_TRUE(nlohmann::json::parse(pipe.out, nullptr, false).is_object()) << "stdout is the JSON";
}

}  // namespace
}  // namespace geode
