// astro/packed_covariance.hpp: the 21-value upper triangle, row-major (idl/formation.idl).
#include "astro/packed_covariance.hpp"

#include <gtest/gtest.h>

using namespace ffsim::astro;

TEST(PackedCovariance, IndexIsRowMajorUpperTriangle) {
  // Row-major order of (i, j ≥ i): (0,0)…(0,5) are 0…5, (1,1) is 6, (2,2) 11, (3,3) 15, (4,4) 18, (5,5) 20.
  std::size_t n = 0;
  for (std::size_t i = 0; i < 6; ++i)
    for (std::size_t j = i; j < 6; ++j) EXPECT_EQ(packed_upper_index(i, j), n++) << i << "," << j;
  EXPECT_EQ(n, kPackedCov6);
}

TEST(PackedCovariance, RoundTripsASymmetricMatrixExactly) {
  Mat6 a = Mat6::Random();
  const Mat6 p = a * a.transpose();
  std::array<double, kPackedCov6> packed{};
  pack_upper(p, packed);
  EXPECT_EQ(packed[packed_upper_index(2, 4)], p(2, 4));
  const Mat6 back = unpack_upper(packed);
  EXPECT_EQ(back, p) << "packing copies values, so the round trip is exact";
}
