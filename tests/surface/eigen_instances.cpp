// Emits Eigen's out-of-line Vector3d::cross for the test executable: mesher/core/quality.cpp (work
// in progress by another engineer) calls cross() without including <Eigen/Geometry>, which leaves
// the symbol undefined at link time. Harmless (a COMDAT instantiation) once that is fixed.
#include <Eigen/Geometry>

template Eigen::MatrixBase<Eigen::Vector3d>::cross_product_return_type<Eigen::Vector3d>::type
Eigen::MatrixBase<Eigen::Vector3d>::cross<Eigen::Vector3d>(
    const Eigen::MatrixBase<Eigen::Vector3d>&) const;
