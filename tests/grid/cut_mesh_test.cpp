#include "mesher/grid/cut_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <sstream>

#include "mesher/core/quality.h"
#include "mesher/core/validate.h"
#include "mesher/grid/adapt.h"
#include "tests/core/test_meshes.h"
#include "tests/curve/analytic_cad.h"

namespace geode {
namespace {

void expect_valid_conformal(const Mesh& m) {
  const HexQuality q = hex_quality(m);
  EXPECT_EQ(q.invalid, 0u);
  const ConformityReport c = check_conformity(m);
  EXPECT_TRUE(c.ok()) << "nonmanifold " << c.nonmanifold_faces << " orient "
                      << c.orientation_mismatch << " dup nodes " << c.duplicate_nodes
                      << " unused " << c.unused_nodes;
  EXPECT_TRUE(check_watertight(m).ok());
}

const SideSet& cut_side_set(const Mesh& m) {
  for (const SideSet& s : m.side_sets)
    if (s.name == "cut") return s;
  static SideSet none;
  ADD_FAILURE() << "no side set cut";
  return none;
}

// The nodes of the "cut" side set's faces.
std::vector<Index> cut_face_nodes(const Mesh& m) {
  std::vector<Index> n;
  const SideSet& s = cut_side_set(m);
  for (std::size_t i = 0; i < s.hex.size(); ++i)
    for (int c = 0; c < 4; ++c) n.push_back(m.hexes[s.hex[i]][kHexFaces[s.side[i]][c]]);
  std::sort(n.begin(), n.end());
  n.erase(std::unique(n.begin(), n.end()), n.end());
  return n;
}

TEST(Cut, ObliquePlaneThroughAGrid) {
  // An oblique plane 0.4 cells or more from every corner of the box (a plane through a box
  // corner's immediate neighbourhood is not handled: see the report of issue 8).
  const Mesh m = test::grid_mesh(6, 6, 6);
  const Vec3 o(3.0, 3.0, 3.0), n(1.0, 1.7, 2.3);
  auto cad = plane_cad_query(nullptr, o, n);
  const PlaneSurface plane(o, n, 0);
  Mesh out;
  CutReport r;
  const Status s = cut_mesh(m, plane, cad.get(), {}, out, &r);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_GT(r.shrink_hexes, 0);
  EXPECT_LT(r.shrink_hexes, 216);
  EXPECT_EQ(out.num_hexes(), 216 + 2 * r.cut_quads);
  EXPECT_EQ(static_cast<Index>(cut_side_set(out).hex.size()), r.cut_quads);
  EXPECT_GT(r.boundary_cut_nodes, 0);
  expect_valid_conformal(out);
  EXPECT_NEAR(hex_quality(out).volume, 216.0, 1e-9);
  const std::vector<Index> on = cut_face_nodes(out);
  EXPECT_EQ(static_cast<Index>(on.size()), r.cut_nodes);
  for (Index v : on) EXPECT_LT(std::abs(plane.signed_distance(out.nodes.point(v))), 1e-9) << v;
  // Boundary nodes stay on the box.
  for (Index v = 0; v < out.nodes.size(); ++v) {
    const Vec3 p = out.nodes.point(v);
    EXPECT_TRUE(p.minCoeff() > -1e-12 && p.maxCoeff() < 6 + 1e-12) << v;
  }
}

// 30 planes through a 6^3 box from a fixed linear congruential sequence (portable, unlike the
// standard distributions): a point in [1, 5]^3 and a direction uniform on the sphere. Planes that
// pass close to a box corner or edge leave slivers of a cell on one side; every cut must still be
// valid and capture the plane.
TEST(Cut, ThirtyRandomPlanesThroughABox) {
  const Mesh m = test::grid_mesh(6, 6, 6);
  std::uint64_t state = 12345;
  auto uniform = [&state] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  int passed = 0;
  for (int t = 0; t < 30; ++t) {
    const Vec3 o(1 + 4 * uniform(), 1 + 4 * uniform(), 1 + 4 * uniform());
    const double z = 2 * uniform() - 1, phi = 2 * M_PI * uniform();
    const Vec3 n(std::sqrt(1 - z * z) * std::cos(phi), std::sqrt(1 - z * z) * std::sin(phi), z);
    auto cad = plane_cad_query(nullptr, o, n);
    const PlaneSurface plane(o, n, 0);
    Mesh out;
    CutReport r;
    const Status s = cut_mesh(m, plane, cad.get(), {}, out, &r);
    EXPECT_TRUE(s.ok() || s.code == StatusCode::kWarning) << "plane " << t << ": " << s.message;
    const HexQuality q = hex_quality(out);
    EXPECT_EQ(q.invalid, 0u) << "plane " << t << " o " << o.transpose() << " n " << n.transpose();
    for (Index h = 0; h < out.num_hexes() && q.invalid > 0; ++h) {
      std::array<Vec3, 8> p;
      for (int c = 0; c < 8; ++c) p[c] = out.nodes.point(out.hexes[h][c]);
      if (hex_valid_exact(p)) continue;
      std::ostringstream msg;
      msg << "invalid hex " << h << " sj " << q.scaled_jacobian[h] << ":";
      for (int c = 0; c < 8; ++c)
        msg << " [" << out.hexes[h][c] << " (" << p[c].transpose() << ") d" << static_cast<int>(out.nodes.owner_dim[out.hexes[h][c]])
            << " sd " << plane.signed_distance(p[c]) << "]";
      ADD_FAILURE() << msg.str();
    }
    EXPECT_NEAR(q.volume, 216.0, 1e-9) << "plane " << t;
    EXPECT_TRUE(check_conformity(out).ok()) << "plane " << t;
    double far = 0.0;
    for (Index v : cut_face_nodes(out)) far = std::max(far, std::abs(plane.signed_distance(out.nodes.point(v))));
    EXPECT_LT(far, 1e-9) << "plane " << t;
    passed += q.invalid == 0 && far < 1e-9;
  }
  EXPECT_EQ(passed, 30);
}

TEST(Cut, EmptyShrinkSetIsBadInput) {
  const Mesh m = test::grid_mesh(2, 2, 2);
  const PlaneSurface plane(Vec3(0, 0, -5), Vec3::UnitZ());
  Mesh out;
  EXPECT_EQ(cut_mesh(m, plane, nullptr, {}, out).code, StatusCode::kBadInput);
}

TEST(Cut, CadCylinderFace) {
  // A 6 x 6 x 4 grid about the axis of a cylinder of radius 1.7 taller than the grid: the lateral
  // face is captured, its nodes on the cylinder, those on the grid's top and bottom on both.
  Mesh m = test::grid_mesh(6, 6, 4);
  for (Index v = 0; v < m.nodes.size(); ++v) m.nodes.set_point(v, m.nodes.point(v) + Vec3(-3, -3, 1));
  const test::AnalyticCad cad = test::make_cylinder(1.7, 6.0);
  const CadFacesSurface lateral(cad, {2});
  EXPECT_LT(lateral.signed_distance(Vec3(0.2, 0.1, 3)), 0);
  EXPECT_GT(lateral.signed_distance(Vec3(2.5, 0.1, 3)), 0);
  Mesh out;
  CutReport r;
  const Status s = cut_mesh(m, lateral, &cad, {}, out, &r);
  ASSERT_TRUE(s.ok()) << s.message;
  expect_valid_conformal(out);
  EXPECT_LT(r.max_surface_distance, 1e-9);
  for (Index v : cut_face_nodes(out)) {
    const Vec3 p = out.nodes.point(v);
    EXPECT_NEAR(std::hypot(p.x(), p.y()), 1.7, 1e-9) << v;
  }
  EXPECT_NEAR(hex_quality(out).volume, 144.0, 1e-9);
}

// An icosahedron subdivided twice and pushed onto the sphere of radius r about c.
TriangleSurface sphere_triangles(const Vec3& c, double r) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Vec3> p = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<Index, 3>> f = {
      {0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
      {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (int level = 0; level < 2; ++level) {
    std::map<std::pair<Index, Index>, Index> mid;
    auto midpoint = [&](Index a, Index b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      p.push_back((p[a] + p[b]) / 2);
      return mid[key] = static_cast<Index>(p.size()) - 1;
    };
    std::vector<std::array<Index, 3>> g;
    for (const auto& tri : f) {
      const Index a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]), d = midpoint(tri[2], tri[0]);
      g.push_back({tri[0], a, d}); g.push_back({tri[1], b, a});
      g.push_back({tri[2], d, b}); g.push_back({a, b, d});
    }
    f.swap(g);
  }
  for (Vec3& q : p) q = c + r * q.normalized();
  return TriangleSurface(p, f);
}

TEST(Cut, ClosedTriangleSurface) {
  const Mesh m = test::grid_mesh(8, 8, 8);
  const TriangleSurface sphere = sphere_triangles(Vec3(4.05, 3.95, 4.02), 2.6);
  EXPECT_NEAR(sphere.winding_number(Vec3(4, 4, 4)), 1.0, 1e-9);
  EXPECT_NEAR(sphere.winding_number(Vec3(8, 0, 0)), 0.0, 1e-9);
  Mesh out;
  CutReport r;
  const Status s = cut_mesh(m, sphere, nullptr, {}, out, &r);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(r.boundary_cut_nodes, 0);
  expect_valid_conformal(out);
  EXPECT_LT(r.max_surface_distance, 1e-9);
  for (Index v : cut_face_nodes(out))
    EXPECT_LT(std::abs(sphere.signed_distance(out.nodes.point(v))), 1e-9) << v;
}

TEST(Adapt, ThreeSheetsEachSideOfAnObliquePlane) {
  const Mesh m = test::grid_mesh(5, 5, 5);
  const Vec3 o(2.4, 2.6, 2.5), n(0.3, -1.0, 0.7);
  auto cad = plane_cad_query(nullptr, o, n);
  const PlaneSurface plane(o, n, 0);
  AdaptOptions opt;
  opt.sheets = 3;
  Mesh out;
  AdaptReport r;
  const Status s = refine_around(m, plane, cad.get(), opt, out, &r);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(r.sheets_diced, 2);
  // Each cut quad had one hex on each side; each becomes 4.
  EXPECT_EQ(out.num_hexes(), 125 + 2 * r.cut.cut_quads + 2 * 3 * r.cut.cut_quads);
  expect_valid_conformal(out);
  EXPECT_NEAR(hex_quality(out).volume, 125.0, 1e-9);
  const std::vector<Index> on = cut_face_nodes(out);
  EXPECT_EQ(static_cast<Index>(on.size()), r.cut.cut_nodes);
  for (Index v : on) EXPECT_LT(std::abs(plane.signed_distance(out.nodes.point(v))), 1e-9) << v;
}

}  // namespace
}  // namespace geode
