#include "mesher/sheet/associate.h"

#include <gtest/gtest.h>

#include "mesher/core/validate.h"
#include "tests/sheet/sheet_meshes.h"

namespace geode {
namespace {

TEST(Associate, GridOnItsBox) {
  Mesh m = test::grid_mesh(2, 2, 3, 0.1);
  const test::AnalyticCad cad = test::make_box(2, 2, 3);
  // Boundary nodes a little off the CAD (within the tolerance): association snaps them back.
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
  EXPECT_LT(c.max_distance, 1e-12);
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

}  // namespace
}  // namespace geode
