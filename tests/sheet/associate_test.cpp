#include "mesher/sheet/associate.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "geometry/cad_model.h"
#include "io/mesh_io.h"
#include "mesher/core/quality.h"
#include "mesher/core/validate.h"
#include "tests/sheet/geode_case.h"
#include "tests/sheet/sheet_meshes.h"

namespace geode {
namespace {

TEST(Associate, GridOnItsBox) {
  Mesh m = test::grid_mesh(2, 2, 3, 0.1);
  const test::AnalyticCad cad = test::make_box(2, 2, 3);
  // Boundary nodes a little off the CAD (within the tolerance): association snaps back those
  // farther than keep_tol and leaves the others where they are.
  for (Index i = 0; i < m.nodes.size(); ++i) m.nodes.x[i] += 1e-6 * std::sin(double(i));
  AssociateReport r;
  ASSERT_TRUE(associate_cad(m, cad, {}, &r).ok());
  EXPECT_EQ(r.on_vertex, 8);
  EXPECT_EQ(r.on_curve, 4 * 1 + 4 * 1 + 4 * 2);
  EXPECT_EQ(r.boundary_nodes, 3 * 3 * 4 - 1 * 1 * 2);  // all 48 nodes but the 2 inner ones
  EXPECT_EQ(r.on_face, r.boundary_nodes - 8 - 16);
  EXPECT_EQ(r.without_face, 0);
  EXPECT_EQ(r.quads_by_nearest, 0);
  EXPECT_GT(r.max_snap, 0);
  const CadCheckReport c = check_cad(m, cad);
  EXPECT_TRUE(c.ok()) << c.off_owner;
  EXPECT_LE(c.max_distance, AssociateOptions().keep_tol);
  EXPECT_GT(r.kept, 0);
  EXPECT_LT(r.kept, r.boundary_nodes);
  // Quads on the face of their normal's axis (make_box: face 2 axis + side).
  ASSERT_EQ(m.num_quads(), 2 * (4 + 6 + 6));
  for (Index q = 0; q < m.num_quads(); ++q) {
    const auto p = m.quad_points(q);
    const Vec3 n = (p[2] - p[0]).cross(p[3] - p[1]);
    int axis = 0;
    n.cwiseAbs().maxCoeff(&axis);
    EXPECT_EQ(m.quad_face[q], 2 * axis + (n[axis] > 0 ? 1 : 0)) << q;
  }
}


Index count_invalid(const Mesh& m) {
  Index n = 0;
  for (Index h = 0; h < m.num_hexes(); ++h) n += !hex_valid_exact(m.hex_points(h));
  return n;
}

double max_move(const Mesh& a, const Mesh& b) {
  double d = 0;
  for (Index i = 0; i < a.nodes.size(); ++i) d = std::max(d, (a.nodes.point(i) - b.nodes.point(i)).norm());
  return d;
}

// A valid mesh of a 4 x 4 x 4 box whose first cell layer on the three low sides is 2e-4 thick,
// under the association tolerance (1e-4 x the 6.93 diagonal): the nodes at 2e-4 from the corner
// (0,0,0) along its three edges are within tolerance of that vertex. Snapping them all onto it
// (the behaviour before issue 7's second wave) collapsed the corner hex. Association must leave
// every node within the tolerance, keep the mesh valid and give the vertex to one node.
TEST(Associate, ThinCornerLayerStaysValid) {
  const double t = 2e-4;
  Mesh m = test::grid_mesh(4, 4, 4);
  for (Index i = 0; i < m.nodes.size(); ++i) {
    Vec3 p = m.nodes.point(i);
    for (int a = 0; a < 3; ++a)
      if (p[a] == 1.0) p[a] = t;
    m.nodes.set_point(i, p);
  }
  ASSERT_EQ(count_invalid(m), 0);
  const Mesh before = m;
  const test::AnalyticCad cad = test::make_box(4, 4, 4);
  AssociateReport r;
  ASSERT_TRUE(associate_cad(m, cad, {}, &r).ok());
  const double diagonal = std::sqrt(48.0), tol = AssociateOptions().tol * diagonal;
  EXPECT_LE(max_move(before, m), tol);
  EXPECT_EQ(count_invalid(m), 0);
  EXPECT_EQ(r.on_vertex, 8);
  // Every one of the 12 edges has a node at t from its low end, within tolerance of that end's
  // vertex: each is given its edge instead.
  EXPECT_EQ(r.vertex_taken, 12);
  EXPECT_EQ(r.left_unowned, 0);
  EXPECT_EQ(r.without_face, 0);
  Index at_origin = 0;
  for (Index i = 0; i < m.nodes.size(); ++i)
    if (m.nodes.owner_dim[i] == OwnerDim::kVertex && m.nodes.point(i).norm() < tol) ++at_origin;
  EXPECT_EQ(at_origin, 1);
  const CadCheckReport c = check_cad(m, cad);
  EXPECT_TRUE(c.ok()) << c.off_owner;
}

// A valid Geode mesh read with its CAD (what `--cad` does): no node moves more than the
// tolerance (here its nodes already lie on the CAD, so none moves by more than keep_tol) and the
// invalid count does not rise.
TEST(Associate, GeodeMeshOnItsCadKeepsItsNodes) {
  const std::string brep = std::string(GEODE_MODELS_DIR) + "/cylinder.brep";
  if (!std::filesystem::exists(brep)) GTEST_SKIP() << "no cylinder.brep in " << GEODE_MODELS_DIR;
  const std::string file = std::string(GEODE_TEST_DATA) + "/cylinder_geode.exo";
  Mesh before, m;
  ASSERT_TRUE(read_mesh(file, before).ok());
  const Index invalid_before = count_invalid(before);
  CadModel cad;
  AssociateReport r;
  ASSERT_TRUE(test::load_geode_case(file, brep, m, cad, r));  // read, imprint, associate_cad
  AssociateOptions ao;
  ao.reference_length = cad.bbox().diagonal();  // as load_geode_case
  EXPECT_LE(max_move(before, m), ao.keep_tol * ao.reference_length);
  EXPECT_LE(count_invalid(m), invalid_before);
  EXPECT_EQ(r.kept, r.on_face + r.on_curve + r.on_vertex);
  EXPECT_EQ(r.left_unowned, 0);
  EXPECT_GT(r.on_curve, 0);
  EXPECT_GT(r.on_face, 0);
  CadCheckOptions co;
  co.bbox_diagonal = ao.reference_length;
  EXPECT_TRUE(check_cad(m, cad, co).ok());
}

}  // namespace
}  // namespace geode
