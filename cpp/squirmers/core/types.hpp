// Common linear-algebra types. Arrays of N vectors are (N, 3) row-major float64, so that
// numpy arrays cross the Python boundary without copies.
#pragma once

#include <Eigen/Dense>

namespace squirmers::core {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using RowMatX3 = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;  // (N, 3)
using MapX3 = Eigen::Map<RowMatX3>;
using ConstMapX3 = Eigen::Map<const RowMatX3>;

}  // namespace squirmers::core
