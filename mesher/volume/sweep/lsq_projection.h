// Least-squares affine projection of a sweep's source layer onto another layer, after Roca and
// Sarrate, "An automatic and general least-squares projection procedure for sweep meshing", IMR
// 2006: the affine map x -> c_y + A (x - c_x) that best maps the source boundary loops onto the
// layer's (least squares over the boundary nodes), applied to the interior nodes. A rigid motion,
// a rotation about an axis or a uniform scaling of the section is reproduced exactly, so revolved
// and curved sweeps keep the source's shape. Two additions:
//  - planar loops leave A undetermined normal to their plane: the loops' oriented area vectors
//    are added as one more (weighted) correspondence, which keeps the layer's orientation;
//  - what the affine map leaves over on the boundary (the residual y_i - f(x_i)) is carried to
//    the interior by inverse-distance weighting in the source, so a layer whose section changes
//    shape non-affinely still meets its boundary.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "mesher/core/mesh.h"

namespace geode::volume {

struct AffineFit {
  Vec3 cx = Vec3::Zero(), cy = Vec3::Zero();
  Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
  std::vector<Vec3> residual;  // per boundary point
  double max_residual = 0.0;
  Vec3 operator()(const Vec3& x) const { return cy + A * (x - cx); }
};

// Oriented area vector of closed loops given as edges (a, b) over points p: sum (pa x pb) / 2
// about their centroid.
Vec3 loop_area_vector(const std::vector<Vec3>& p, const std::vector<std::array<Index, 2>>& edges);

// Fits the map from points x to points y (same size, >= 3), using the loops `edges` for the area
// vectors.
AffineFit fit_affine(const std::vector<Vec3>& x, const std::vector<Vec3>& y,
                     const std::vector<std::array<Index, 2>>& edges);

// f(p) plus the inverse-distance-weighted (power 2) residual of the fit's boundary points `x`.
Vec3 project_point(const AffineFit& f, const std::vector<Vec3>& x, const Vec3& p);

}  // namespace geode::volume
