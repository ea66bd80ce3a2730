// `geode quality MESH --report r.html` (cli/report.h): the page is self-contained, carries the
// histograms per block and the worst elements, and renders in headless Chromium (WebGL view drawn,
// no console errors, a screenshot that is not blank).
#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <sstream>

#include "io/mesh_io.h"
#include "mesher/core/quality.h"
#include "tests/analyst/tools.h"

namespace geode {
namespace {

namespace fs = std::filesystem;
using test::shell_quote;

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + what.size())) ++n;
  return n;
}

// A 6 x 6 x 6 box in two blocks with the node at (3, 3, 3) pushed off: 8 distorted hexes.
struct Fixture {
  fs::path dir;
  std::string mesh, html, json;
  Index worst = kNone;
  double worst_sj = 0.0;
};

Fixture make_report(const std::string& name) {
  Fixture f;
  f.dir = test::fresh_dir(name);
  Mesh m = test::box_grid(6, 6, 6);
  m.nodes.set_point(3 + 7 * (3 + 7 * 3), Vec3(3.35, 3.3, 3.25));
  const HexQuality hq = hex_quality(m);
  f.worst = hq.worst;
  f.worst_sj = hq.sj.min;
  f.mesh = (f.dir / "box.vtu").string();
  f.html = (f.dir / "report.html").string();
  f.json = (f.dir / "summary.json").string();
  EXPECT_TRUE(write_mesh(f.mesh, m).ok());
  const test::RunResult r =
      test::run_geode({"quality", f.mesh, "--report", f.html, "--json", f.json, "--quiet"}, f.dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "") << "--quiet prints nothing on success";
  return f;
}

TEST(Report, IsSelfContainedWithHistogramsPerBlockAndTheWorstHexFirst) {
  const Fixture f = make_report("report_static");
  const std::string h = test::slurp(f.html);
  ASSERT_FALSE(h.empty());
  // Nothing is fetched at view time: no external script, stylesheet, image or frame.
  EXPECT_EQ(count(h, "<link"), 0u);
  EXPECT_EQ(count(h, "<img"), 0u);
  EXPECT_EQ(count(h, "<iframe"), 0u);
  EXPECT_EQ(count(h, "<script src"), 0u);
  EXPECT_EQ(count(h, "<script"), count(h, "<script>") + count(h, "<script type=\"application/json\""));
  // three.js and OrbitControls inlined (libjs-three is a build dependency in scripts/deps.sh).
  EXPECT_NE(h.find("REVISION=\"111\""), std::string::npos);
  EXPECT_NE(h.find("OrbitControls"), std::string::npos);
  // One histogram per block, 20 bars each.
  EXPECT_EQ(count(h, "<figure class=\"hist\">"), 2u);
  EXPECT_EQ(count(h, "<rect class=\"bar\""), 40u);
  EXPECT_NE(h.find("block 1 left"), std::string::npos);
  EXPECT_NE(h.find("block 2 right"), std::string::npos);
  // The worst-element table starts with the worst hex and its scaled Jacobian.
  const std::size_t body = h.find("<section id=\"worst\">");
  ASSERT_NE(body, std::string::npos);
  const std::size_t row = h.find("<tr data-x=", body);
  ASSERT_NE(row, std::string::npos);
  EXPECT_EQ(h.substr(h.find("<td>", row) + 4, std::to_string(f.worst).size() + 5),
            std::to_string(f.worst) + "</td>");
  char sj[32];
  std::snprintf(sj, sizeof sj, "%.4f", f.worst_sj);
  EXPECT_NE(h.find(sj, row), std::string::npos) << sj;
  EXPECT_LT(f.worst_sj, 0.9);
  // The view data: all 6 x 36 boundary faces.
  EXPECT_NE(h.find("\"faces_total\":216"), std::string::npos);
  // The summary is the JSON geode wrote.
  const nlohmann::json j = nlohmann::json::parse(test::slurp(f.json));
  EXPECT_EQ(j["hexes"], 216);
  EXPECT_NE(h.find("<th>hexes</th><td>216</td>"), std::string::npos);
}

TEST(Report, RendersInHeadlessChromiumWithoutConsoleErrors) {
  const std::string chromium = test::find_chromium();
  if (chromium.empty()) GTEST_SKIP() << "chromium is not installed (scripts/deps.sh installs it)";
  const Fixture f = make_report("report_chromium");
  const test::Rendered r = test::render_in_chromium(chromium, f.html, f.dir);
  ASSERT_EQ(r.run.exit_code, 0) << r.run.err;
  EXPECT_NE(r.drew.find("drew 216 faces"), std::string::npos) << "the 3D view did not draw:\n"
                                                              << r.run.err;
  EXPECT_TRUE(r.others.empty()) << "console messages: " << r.others.front();
  // Not blank, and the WebGL view (the top of the page) is coloured by quality.
  const nlohmann::json& s = r.pixels;
  ASSERT_TRUE(s.is_object()) << "no screenshot statistics";
  EXPECT_EQ(s["width"], 1200);
  EXPECT_GT(s["non_white"].get<double>(), 0.1) << s.dump();
  EXPECT_GT(s["saturated"].get<double>(), 0.05) << s.dump();
  EXPECT_GT(s["colours"].get<int>(), 50) << s.dump();
}

// A quad mesh made by `geode surface` and measured with --cad: the worst quads name their CAD face.
TEST(Report, QuadMeshReportNamesTheCadFaces) {
  const fs::path model = fs::path(GEODE_SAMPLE_DIR) / "cylinder.step";
  if (!fs::exists(model)) GTEST_SKIP() << model << " missing";
  const fs::path dir = test::fresh_dir("report_quads");
  const std::string vtu = (dir / "s.vtu").string(), html = (dir / "r.html").string();
  test::RunResult r = test::run_geode({"surface", model.string(), "-o", vtu, "--hexes", "2000"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = test::run_geode({"quality", vtu, "--cad", model.string(), "--report", html, "--quiet"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string h = test::slurp(html);
  EXPECT_EQ(count(h, "<figure class=\"hist\">"), 1u);
  EXPECT_NE(h.find("Worst 25 quads"), std::string::npos);
  EXPECT_GT(count(h, "<td>face "), 10u);  // CAD owner column
  EXPECT_NE(h.find("Distance to the CAD"), std::string::npos);
}

}  // namespace
}  // namespace geode
