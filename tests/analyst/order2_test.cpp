// make_order2 (mesher/core/order2.h) on the analytic unit cylinder: mid-edge nodes of boundary
// edges land on the CAD by the owner rule, interior edges stay straight; and the four writers put
// the mid-edge nodes in each format's order, read back by meshio and Gmsh.
#include "mesher/core/order2.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "io/mesh_io.h"
#include "mesher/core/hex_table.h"
#include "tests/analyst/tools.h"
#include "tests/core/analytic_cylinder.h"

namespace geode {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The lateral face of the unit cylinder as nu x nv quads, nodes owned as the UnitCylinder says:
// vertex 0 / 1 at (1, 0, 0) / (1, 0, 1), circles 0 and 1, the seam curve 2, the face inside.
// With `rings` > 0, also a hex tube: rings layers inward to radius 0.5 (inner nodes in the volume).
Mesh cylinder_mesh(int nu, int nv, int rings) {
  Mesh m;
  const int layers = rings + 1;
  auto id = [&](int i, int j, int r) { return static_cast<Index>((i % nu) + nu * (j + (nv + 1) * r)); };
  for (int r = 0; r < layers; ++r)
    for (int j = 0; j <= nv; ++j)
      for (int i = 0; i < nu; ++i) {
        const double u = 2 * kPi * i / nu, v = double(j) / nv;
        const double rad = 1.0 - 0.5 * r / std::max(1, rings);
        Owner o{OwnerDim::kVolume, 0, 0, 0};
        if (r == 0) {
          if (i == 0 && (j == 0 || j == nv)) o = {OwnerDim::kVertex, j == 0 ? 0 : 1, 0, 0};
          else if (j == 0 || j == nv) o = {OwnerDim::kCurve, j == 0 ? 0 : 1, u, 0};
          else if (i == 0) o = {OwnerDim::kCurve, 2, v, 0};
          else o = {OwnerDim::kSurface, 0, u, v};
        }
        m.nodes.add(Vec3(rad * std::cos(u), rad * std::sin(u), v), o);
      }
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      m.quads.push_back({id(i, j, 0), id(i + 1, j, 0), id(i + 1, j + 1, 0), id(i, j + 1, 0)});
      m.quad_face.push_back(0);
    }
  if (rings > 0) m.blocks = {{1, "tube", 0, "test"}};
  for (int r = 0; r < rings; ++r)
    for (int j = 0; j < nv; ++j)
      for (int i = 0; i < nu; ++i) {
        // around, inward, up: right-handed (positive Jacobian)
        m.hexes.push_back({id(i, j, r), id(i + 1, j, r), id(i + 1, j, r + 1), id(i, j, r + 1),
                           id(i, j + 1, r), id(i + 1, j + 1, r), id(i + 1, j + 1, r + 1),
                           id(i, j + 1, r + 1)});
        m.hex_block.push_back(0);
      }
  return m;
}

double radius(const Mesh& m, Index n) { return std::hypot(m.nodes.x[n], m.nodes.y[n]); }

TEST(Order2, QuadMidEdgeNodesLieOnTheCylinderAndTheirOwners) {
  test::UnitCylinder cyl;
  Mesh m = cylinder_mesh(12, 3, 0);
  const Index corners = m.nodes.size();
  MidEdgeNodes mid;
  Order2Report rep;
  ASSERT_TRUE(make_order2(m, &cyl, {}, mid, rep).ok());
  // 12 x 3 periodic grid: 12 x 4 edges around, 12 x 3 along z.
  EXPECT_EQ(rep.edges, 12 * 4 + 12 * 3);
  EXPECT_EQ(m.nodes.size(), corners + rep.edges);
  EXPECT_EQ(rep.boundary_edges, rep.edges);
  EXPECT_EQ(rep.on_curve, 12 * 2 + 3);  // the two circles and the seam
  EXPECT_EQ(rep.on_face, rep.edges - rep.on_curve);
  EXPECT_EQ(rep.projection_failures, 0);
  // The straight midpoint of a 30-degree chord is at radius cos(15 deg): the projection moved it
  // by 1 - cos(15 deg), over a chord of 2 sin(15 deg).
  EXPECT_NEAR(rep.max_move_rel, (1 - std::cos(kPi / 12)) / (2 * std::sin(kPi / 12)), 1e-9);
  ASSERT_EQ(mid.quad.size(), m.quads.size());
  for (std::size_t q = 0; q < m.quads.size(); ++q)
    for (int k = 0; k < 4; ++k) {
      const Index n = mid.quad[q][k];
      EXPECT_NEAR(radius(m, n), 1.0, 1e-9);
      const Owner o = m.nodes.owner(n);
      const Vec3 at = o.dim == OwnerDim::kCurve ? cyl.eval_curve(o.id, o.u).p
                                                : cyl.eval_face(o.id, o.u, o.v).p;
      EXPECT_LT((at - m.nodes.point(n)).norm(), 1e-9) << "node " << n << " is off its owner";
      // between its two corners in z
      const double z0 = m.nodes.z[m.quads[q][k]], z1 = m.nodes.z[m.quads[q][(k + 1) % 4]];
      EXPECT_NEAR(m.nodes.z[n], 0.5 * (z0 + z1), 1e-9);
    }
}

TEST(Order2, InteriorAndUnownedEdgesStayStraightInATube) {
  test::UnitCylinder cyl;
  Mesh m = cylinder_mesh(16, 2, 2);
  m.quads.clear();
  m.quad_face.clear();
  MidEdgeNodes mid;
  Order2Report rep;
  ASSERT_TRUE(make_order2(m, &cyl, {}, mid, rep).ok());
  ASSERT_EQ(mid.hex.size(), m.hexes.size());
  int on_outer = 0, straight = 0;
  for (std::size_t h = 0; h < m.hexes.size(); ++h)
    for (int e = 0; e < 12; ++e) {
      const Index a = m.hexes[h][kHexEdges[e][0]], b = m.hexes[h][kHexEdges[e][1]];
      const Index n = mid.hex[h][e];
      const bool outer = std::abs(radius(m, a) - 1) < 1e-12 && std::abs(radius(m, b) - 1) < 1e-12;
      if (outer) {
        ++on_outer;
        EXPECT_NEAR(radius(m, n), 1.0, 1e-9);
        EXPECT_NE(m.nodes.owner_dim[n], OwnerDim::kVolume);
      } else {
        ++straight;
        EXPECT_LT((m.nodes.point(n) - 0.5 * (m.nodes.point(a) + m.nodes.point(b))).norm(), 1e-12);
        EXPECT_EQ(m.nodes.owner_dim[n], OwnerDim::kVolume);
        EXPECT_EQ(m.nodes.owner_id[n], 0);  // the block's CAD volume
      }
    }
  EXPECT_GT(on_outer, 0);
  EXPECT_GT(straight, 0);
  // Shared edges share their node: 16 x 3 x 3 around + 16 x 2 x 3 along z + 16 x 3 x 2 radial.
  EXPECT_EQ(rep.edges, 16 * 9 + 16 * 6 + 16 * 6);
}

TEST(Order2, WithoutCadMidpointsAreStraight) {
  Mesh m = cylinder_mesh(8, 1, 0);
  MidEdgeNodes mid;
  Order2Report rep;
  ASSERT_TRUE(make_order2(m, nullptr, {}, mid, rep).ok());
  EXPECT_EQ(rep.on_curve + rep.on_face, 0);
  EXPECT_LT(radius(m, mid.quad[0][0]), 0.99);
}

TEST(Order2, RejectsElementsNamingMissingNodes) {
  Mesh m = cylinder_mesh(8, 1, 0);
  m.quads[0][2] = 999;
  MidEdgeNodes mid;
  Order2Report rep;
  const Index n = m.nodes.size();
  EXPECT_EQ(make_order2(m, nullptr, {}, mid, rep).code, StatusCode::kBadInput);
  EXPECT_EQ(m.nodes.size(), n);
}

// Writes a straight-sided hex20 mesh (2 blocks, one side set) in the four formats and reads it back
// with meshio and Gmsh: element types, counts, and every mid-edge node at its edge's midpoint in the
// format's own order.
TEST(Order2, WritersRoundTripThroughMeshioAndGmsh) {
  const auto dir = test::fresh_dir("order2_writers");
  const std::string py = test::python_with("meshio, gmsh, numpy", dir);
  if (py.empty()) GTEST_SKIP() << "no python3 with meshio, gmsh and numpy";
  Mesh m = test::box_grid(4, 3, 2);
  SideSet ss;
  ss.id = 1;
  ss.name = "bottom";
  for (Index h = 0; h < 12; ++h) { ss.hex.push_back(h); ss.side.push_back(4); }
  m.side_sets.push_back(ss);
  MidEdgeNodes mid;
  Order2Report rep;
  ASSERT_TRUE(make_order2(m, nullptr, {}, mid, rep).ok());
  WriteOptions wo;
  wo.order2 = &mid;
  std::vector<std::string> files;
  for (const char* ext : {".vtu", ".msh", ".inp", ".exo"}) {
    files.push_back((dir / (std::string("hex20") + ext)).string());
    ASSERT_TRUE(write_mesh(files.back(), m, wo).ok()) << files.back();
  }
  std::string cmd = test::shell_quote(py) + " " + test::shell_quote(test::data_path("read_order2.py")) +
                    " " + test::shell_quote((dir / "r.json").string());
  for (const auto& f : files) cmd += " " + test::shell_quote(f);
  const test::RunResult r = test::run_shell(cmd, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(test::slurp(dir / "r.json"));
  for (const auto& f : files) {
    SCOPED_TRACE(f);
    const nlohmann::json& x = j.at(f);
    EXPECT_EQ(x["types"].value("hexahedron20", 0), 24);
    EXPECT_EQ(x["points"], m.nodes.size());
    EXPECT_LT(x["max_mid_error"].get<double>(), 1e-9);
  }
  EXPECT_EQ(j[files[1]]["types"].value("quad8", 0), 12);  // the side set in MSH
  EXPECT_EQ(j[files[1]]["gmsh_types"].value("Hexahedron 20", 0), 24);
  EXPECT_EQ(j[files[1]]["gmsh_types"].value("Quadrilateral 8", 0), 12);
}

}  // namespace
}  // namespace geode

namespace geode {
namespace {

namespace fs = std::filesystem;

// Distance of the boundary nodes of `mesh` (mid-edge nodes included) to `cad`, measured by Gmsh's
// OpenCASCADE (tests/analyst/data/distance_to_cad.py).
nlohmann::json gmsh_distance(const std::string& py, const std::string& mesh, const std::string& cad,
                             const fs::path& dir) {
  const std::string out = (dir / (fs::path(mesh).filename().string() + ".dist.json")).string();
  const test::RunResult r = test::run_shell(
      test::shell_quote(py) + " " + test::shell_quote(test::data_path("distance_to_cad.py")) + " " +
          test::shell_quote(mesh) + " " + test::shell_quote(cad) + " " + test::shell_quote(out),
      dir, "dist");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(test::slurp(out)) : nlohmann::json{};
}

// `geode quality MESH --cad CAD --order 2 -o OUT`: every boundary node, mid-edge nodes included, is on
// the CAD as Gmsh measures it; without --cad the mid-edge nodes are straight and measurably off.
void check_order2_on_cad(const std::string& made_by, const std::string& element, long min_elems) {
  const fs::path model = fs::path(GEODE_SAMPLE_DIR) / "cylinder.step";
  if (!fs::exists(model)) GTEST_SKIP() << model << " missing";
  const fs::path dir = test::fresh_dir("order2_cad_" + made_by);
  const std::string py = test::python_with("meshio, gmsh, numpy", dir);
  if (py.empty()) GTEST_SKIP() << "no python3 with meshio, gmsh and numpy";
  const std::string lin = (dir / "linear.vtu").string();
  // The volume mesher may still leave some invalid hexes (exit 3 with --allow-invalid): the
  // mid-edge nodes do not care, and `geode quality` then exits 3 after writing its output too.
  std::vector<std::string> make{made_by, model.string(), "-o", lin, "--hexes", "800"};
  if (made_by == "mesh") make.push_back("--allow-invalid");
  test::RunResult r = test::run_geode(make, dir);
  const int ok_code = made_by == "mesh" && r.exit_code == 3 ? 3 : 0;
  if (made_by == "mesh" && !fs::exists(lin)) GTEST_SKIP() << "geode mesh failed: " << r.err;
  ASSERT_EQ(r.exit_code, ok_code) << r.err;
  std::vector<std::string> outs;
  for (const char* ext : {".msh", ".vtu", ".inp", ".exo"}) outs.push_back((dir / (std::string("o2") + ext)).string());
  for (const std::string& o : outs) {
    const std::string js = o + ".json";
    r = test::run_geode({"quality", lin, "--cad", model.string(), "--order", "2", "-o", o, "--json", js,
                         "--quiet"}, dir);
    ASSERT_EQ(r.exit_code, ok_code) << r.err;
    const nlohmann::json j = nlohmann::json::parse(test::slurp(js));
    EXPECT_EQ(j["order2"]["projection_failures"], 0);
    EXPECT_EQ(j["order2"]["refused"], 0);
    EXPECT_GT(j["order2"]["on_face"].get<long>(), 0);
    EXPECT_GT(j["order2"]["on_curve"].get<long>(), 0);
  }
  const nlohmann::json d = gmsh_distance(py, outs[0], model.string(), dir);
  EXPECT_LT(d.value("max_rel", 1.0), 1e-7) << d.dump();
  // Straight midpoints (no --cad) are off the cylinder: the check above can fail.
  const std::string straight = (dir / "straight.msh").string();
  r = test::run_geode({"quality", lin, "--order", "2", "-o", straight, "--quiet"}, dir);
  ASSERT_EQ(r.exit_code, ok_code) << r.err;
  const nlohmann::json ds = gmsh_distance(py, straight, model.string(), dir);
  EXPECT_GT(ds.value("max_rel", 0.0), 1e-4) << ds.dump();
  // Element types as Gmsh and meshio read them, in every format.
  std::string cmd = test::shell_quote(py) + " " + test::shell_quote(test::data_path("read_order2.py")) +
                    " " + test::shell_quote((dir / "types.json").string());
  for (const auto& o : outs) cmd += " " + test::shell_quote(o);
  r = test::run_shell(cmd, dir, "types");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json t = nlohmann::json::parse(test::slurp(dir / "types.json"));
  for (const auto& o : outs) {
    SCOPED_TRACE(o);
    EXPECT_GE(t[o]["types"].value(element, 0L), min_elems) << t[o].dump();
  }
  const char* gmsh_name = element == "quad8" ? "Quadrilateral 8" : "Hexahedron 20";
  EXPECT_GE(t[outs[0]]["gmsh_types"].value(gmsh_name, 0L), min_elems) << t[outs[0]].dump();
}

TEST(Order2OnCad, Quad8OfGeodeSurfaceLieOnTheCylinder) { check_order2_on_cad("surface", "quad8", 100); }
// hex20 straight from `geode mesh --order 2`: tests/analyst/command_outputs_test.cpp.

}  // namespace
}  // namespace geode
