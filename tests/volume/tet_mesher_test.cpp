#include "mesher/volume/geode/tet_mesher.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <map>

namespace geode {
namespace {

// The surface of the unit cube, each face an n x n grid of quads split into two triangles,
// oriented outward.
TetMeshInput cube_surface(int n) {
  TetMeshInput in;
  std::map<std::array<int, 3>, Index> id;
  auto node = [&](int i, int j, int k) {
    auto [it, fresh] = id.try_emplace({i, j, k}, static_cast<Index>(in.points.size() / 3));
    if (fresh)
      for (int c : {i, j, k}) in.points.push_back(static_cast<double>(c) / n);
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      for (int a = 0; a < n; ++a) {
        for (int b = 0; b < n; ++b) {
          auto at = [&](int da, int db) {
            std::array<int, 3> c{};
            c[axis] = side * n;
            c[(axis + 1) % 3] = a + da;
            c[(axis + 2) % 3] = b + db;
            return node(c[0], c[1], c[2]);
          };
          Index q[4] = {at(0, 0), at(1, 0), at(1, 1), at(0, 1)};  // normal along +axis
          if (side == 0) std::swap(q[1], q[3]);
          for (Index v : {q[0], q[1], q[2], q[0], q[2], q[3]}) in.triangles.push_back(v);
        }
      }
    }
  }
  return in;
}

double tet_volume(const TetMeshOutput& out, std::size_t t) {
  Eigen::Vector3d p[4];
  for (int k = 0; k < 4; ++k)
    p[k] = Eigen::Vector3d(&out.points[3 * static_cast<std::size_t>(out.tets[4 * t + k])]);
  return (p[1] - p[0]).dot((p[2] - p[0]).cross(p[3] - p[0])) / 6.0;
}

TEST(TetMesher, CubeVoidKeepsItsBoundaryAndFillsTheVolume) {
  TetMeshInput in = cube_surface(4);
  TetMeshOptions opt;
  opt.max_volume = 0.002;
  TetMeshOutput out;
  Status s = tetrahedralize_void(in, opt, out);
  ASSERT_TRUE(s.ok()) << s.message;
  ASSERT_GT(out.tets.size() / 4, 100u);
  double vol = 0.0;
  double min_vol = 1.0;
  for (std::size_t t = 0; t < out.tets.size() / 4; ++t) {
    double v = tet_volume(out, t);
    vol += v;
    min_vol = std::min(min_vol, std::abs(v));
  }
  EXPECT_NEAR(std::abs(vol), 1.0, 1e-9);
  EXPECT_GT(min_vol, 0.0);
  // The first points are the input points, bit for bit (the boundary has no Steiner points), and
  // no new point lies on the cube's surface.
  for (std::size_t i = 0; i < in.points.size(); ++i) EXPECT_EQ(out.points[i], in.points[i]);
  for (std::size_t i = in.points.size() / 3; i < out.points.size() / 3; ++i) {
    for (int c = 0; c < 3; ++c) {
      double x = out.points[3 * i + c];
      EXPECT_GT(x, 1e-9);
      EXPECT_LT(x, 1.0 - 1e-9);
    }
  }
}

TEST(TetMesher, SelfIntersectingSurfaceFailsWithoutTakingTheProcessDown) {
  TetMeshInput in = cube_surface(2);
  // Push a face node through the opposite face: the surface now intersects itself.
  in.points[3 * static_cast<std::size_t>(in.triangles[0]) + 0] = 3.0;
  in.points[3 * static_cast<std::size_t>(in.triangles[1]) + 0] = 3.0;
  TetMeshOutput out;
  Status s = tetrahedralize_void(in, {}, out);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.code, StatusCode::kFailed);
  EXPECT_NE(s.message.find("TetGen"), std::string::npos) << s.message;
}

TEST(TetMesher, RejectsOutOfRangeTriangles) {
  TetMeshInput in = cube_surface(1);
  in.triangles[5] = 1000;
  TetMeshOutput out;
  EXPECT_EQ(tetrahedralize_void(in, {}, out).code, StatusCode::kFailed);
}

}  // namespace
}  // namespace geode
