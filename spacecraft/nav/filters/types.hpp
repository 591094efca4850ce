#pragma once
// Eigen types shared by the navigation filters and measurement models.
// Choice: filters are templated on the state size N (6 absolute, 7 relative = 6 LVLH + range bias), so every
// state and covariance is a fixed-size Eigen object on the stack (STYLE §1, astro/types.hpp habit: no heap
// allocation on the per-step path, and N is known at compile time everywhere it is used). The one exception
// is the joint formation filter (formation_navigator.hpp), whose size follows the formation: N =
// Eigen::Dynamic, sized by the filter's reset(). A measurement's size varies (1 range row, 2 range + rate, 3
// or 6 differenced GNSS) but never exceeds kMaxMeasDim, so measurement vectors are Eigen "dynamic with a
// fixed maximum" objects: still no heap.
#include <Eigen/Core>

namespace ffsim::fsw::nav {

inline constexpr int kMaxMeasDim = 6;

template <int N>
using StateVec = Eigen::Matrix<double, N, 1>;
template <int N>
using StateMat = Eigen::Matrix<double, N, N>;

using MeasVec = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxMeasDim, 1>;
using MeasMat =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxMeasDim, kMaxMeasDim>;
template <int N>
using MeasJac = Eigen::Matrix<double, Eigen::Dynamic, N, Eigen::RowMajor, kMaxMeasDim, N>;  // H, m × N
template <int N>
using GainMat = Eigen::Matrix<double, N, Eigen::Dynamic, Eigen::ColMajor, N, kMaxMeasDim>;  // K, N × m

}  // namespace ffsim::fsw::nav
