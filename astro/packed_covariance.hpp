#pragma once
// A symmetric 6x6 covariance as its 21-value upper triangle, row-major: how it travels on the wire
// (idl/formation.idl), is archived (abs_cov_00 … abs_cov_55) and read back. The one place that packs it.
#include <array>
#include <cstddef>

#include "astro/types.hpp"

namespace ffsim::astro {

inline constexpr std::size_t kPackedCov6 = 21;

// Index of (i, j), i ≤ j, in the packed upper triangle.
constexpr std::size_t packed_upper_index(std::size_t i, std::size_t j) {
  return i * 6 - i * (i - 1) / 2 + (j - i);
}

// Writes the upper triangle of `p` into out[0..20] (any indexable of 21 doubles).
template <class Out>
void pack_upper(const Mat6& p, Out& out) {
  std::size_t n = 0;
  for (int i = 0; i < 6; ++i)
    for (int j = i; j < 6; ++j) out[n++] = p(i, j);
}

// The symmetric matrix of 21 packed values read through get(n), n = 0..20.
template <class Get>
Mat6 unpack_upper_with(Get&& get) {
  Mat6 p;
  std::size_t n = 0;
  for (int i = 0; i < 6; ++i)
    for (int j = i; j < 6; ++j) p(i, j) = p(j, i) = get(n++);
  return p;
}

// The symmetric matrix of packed values in[0..20].
template <class In>
Mat6 unpack_upper(const In& in) {
  return unpack_upper_with([&](std::size_t n) { return static_cast<double>(in[n]); });
}

}  // namespace ffsim::astro
