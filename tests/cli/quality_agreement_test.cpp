// `geode quality` against the independent checker ../shared/tools/hexq.py on a Gmsh all-hex mesh
// (tets subdivided into hexes): min and mean scaled Jacobian within 1e-6, inverted count exact.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/cli/run_geode.h"

namespace fs = std::filesystem;

namespace {

bool have(const std::string& path) { return fs::exists(path); }

// Meshes a cylinder with a twisted box cut out by tets, then Gmsh's all-hex subdivision.
fs::path gmsh_hex_mesh(const fs::path& dir, const std::string& format) {
  const fs::path geo = dir / "part.geo";
  std::ofstream(geo) << "SetFactory(\"OpenCASCADE\");\n"
                        "Cylinder(1) = {0,0,0, 0,0,3, 1};\n"
                        "Box(2) = {-0.3,-0.3,1, 0.6,0.6,2.5};\n"
                        "Rotate {{0,0,1},{0,0,0},0.4} { Volume{2}; }\n"
                        "BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };\n"
                        "Mesh.MeshSizeMax = 0.35;\nMesh.SubdivisionAlgorithm = 2;\n";
  const fs::path msh = dir / "part.msh";
  std::string cmd = "gmsh -3 '" + geo.string() + "' -o '" + msh.string() + "' -format " + format +
                    " -v 0 >/dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) return {};
  return msh;
}

nlohmann::json run_json(const std::string& cmd) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return {};
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  if (pclose(p) != 0) return {};
  return nlohmann::json::parse(out, nullptr, false);
}

}  // namespace

TEST(QualityAgreement, GmshHexMeshMatchesHexq) {
  if (!have("/usr/bin/gmsh")) GTEST_SKIP() << "gmsh not installed";
  if (!have(GEODE_HEXQ)) GTEST_SKIP() << "hexq.py not found at " << GEODE_HEXQ;
  const fs::path dir = geode::test::fresh_dir("agreement");
  const fs::path msh = gmsh_hex_mesh(dir, "msh41");
  ASSERT_FALSE(msh.empty()) << "gmsh failed";
  nlohmann::json ours = run_json(geode::test::shell_quote(GEODE_EXE) + " quality '" +
                                 msh.string() + "' --json - 2>/dev/null");
  nlohmann::json ref = run_json(geode::test::shell_quote(GEODE_HEXQ) + " '" + msh.string() +
                                "' 2>/dev/null");
  ASSERT_TRUE(ours.is_object()) << "geode quality failed";
  ASSERT_TRUE(ref.is_object()) << "hexq.py failed";
  EXPECT_EQ(ours["hexes"].get<long>(), ref["hexes"].get<long>());
  EXPECT_GT(ours["hexes"].get<long>(), 1000);
  const auto& s = ours["quality"]["scaled_jacobian"];
  const auto& r = ref["scaled_jacobian"];
  EXPECT_NEAR(s["min"].get<double>(), r["min"].get<double>(), 1e-6);
  EXPECT_NEAR(s["mean"].get<double>(), r["mean"].get<double>(), 1e-6);
  EXPECT_NEAR(s["p1"].get<double>(), r["p1"].get<double>(), 1e-6);
  EXPECT_NEAR(s["median"].get<double>(), r["median"].get<double>(), 1e-6);
  EXPECT_EQ(ours["quality"]["inverted"].get<long>(),
            ref["scaled_jacobian_8corner"]["n_le_0"].get<long>());
  // Tet subdivision of a valid tet mesh gives valid hexes; the exact test must agree.
  EXPECT_EQ(ours["quality"]["invalid"].get<long>(), 0);
  fs::remove_all(dir);
}
