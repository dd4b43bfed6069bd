// Symmetric traceless 3×3 tensors (stresslets S, strains E) as 5-vectors in the orthonormal
// basis of core/tensor.hpp (s_m = b_m : S, S : E = s·e), and the shapes the assembly uses.
#pragma once

#include "squirmers/core/tensor.hpp"

namespace squirmers::assembly {

using core::from_vec5;
using core::to_vec5;
using core::Vec5;
using Mat5 = Eigen::Matrix<double, 5, 5>;
using RowMatX5 = Eigen::Matrix<double, Eigen::Dynamic, 5, Eigen::RowMajor>;  // (N, 5)

}  // namespace squirmers::assembly
