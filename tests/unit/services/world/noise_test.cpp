// services/world/noise: counter-based, reproducible noise (DESIGN §4).
#include "services/world/core/noise.hpp"

#include <cmath>

#include <gtest/gtest.h>

using ffsim::world::CounterNoise;
using ffsim::world::NoiseChannel;

TEST(CounterNoise, IsAPureFunctionOfItsKey) {
  const CounterNoise a(7), b(7), c(8);
  EXPECT_EQ(a.gaussian(3, 100, NoiseChannel::range), b.gaussian(3, 100, NoiseChannel::range));
  EXPECT_NE(a.gaussian(3, 100, NoiseChannel::range), c.gaussian(3, 100, NoiseChannel::range)) << "seed";
  EXPECT_NE(a.gaussian(3, 100, NoiseChannel::range), a.gaussian(4, 100, NoiseChannel::range)) << "sc_id";
  EXPECT_NE(a.gaussian(3, 100, NoiseChannel::range), a.gaussian(3, 101, NoiseChannel::range)) << "step";
  EXPECT_NE(a.gaussian(3, 100, NoiseChannel::range), a.gaussian(3, 100, NoiseChannel::range_rate))
      << "channel";
  EXPECT_NE(a.gaussian(3, 100, NoiseChannel::range, 0), a.gaussian(3, 100, NoiseChannel::range, 1))
      << "index";
}

// N = 200000 draws: the standard error of the mean is 1/sqrt(N) = 2.2e-3, of the variance sqrt(2/N) = 3.2e-3;
// bounds at 5 standard errors fail by chance with probability < 1e-6 (and the stream is fixed anyway).
TEST(CounterNoise, GaussianHasUnitMomentsAndUniformIsFlat) {
  const CounterNoise n(12345);
  constexpr int N = 200000;
  double s = 0, s2 = 0, s4 = 0, us = 0;
  int below_half = 0;
  for (int i = 0; i < N; ++i) {
    const double g = n.gaussian(1, static_cast<std::uint64_t>(i), NoiseChannel::gnss_pos);
    s += g;
    s2 += g * g;
    s4 += g * g * g * g;
    const double u = n.uniform(2, static_cast<std::uint64_t>(i), NoiseChannel::dropout);
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
    us += u;
    below_half += u < 0.5;
  }
  EXPECT_NEAR(s / N, 0.0, 5 * 2.2e-3);
  EXPECT_NEAR(s2 / N, 1.0, 5 * 3.2e-3);
  EXPECT_NEAR(s4 / N, 3.0, 0.05)
      << "kurtosis of a normal";  // sd of the 4th moment estimate ≈ sqrt(96/N) = 0.022
  EXPECT_NEAR(us / N, 0.5, 5 * 0.29 / std::sqrt(N));
  EXPECT_NEAR(static_cast<double>(below_half) / N, 0.5, 5 * 0.5 / std::sqrt(N));
}

TEST(CounterNoise, StreamsOfDifferentSpacecraftAreUncorrelated) {
  const CounterNoise n(99);
  constexpr int N = 100000;
  double sxy = 0;
  for (int i = 0; i < N; ++i) {
    sxy += n.gaussian(1, static_cast<std::uint64_t>(i), NoiseChannel::range) *
           n.gaussian(2, static_cast<std::uint64_t>(i), NoiseChannel::range);
  }
  EXPECT_NEAR(sxy / N, 0.0, 5.0 / std::sqrt(N));  // correlation estimate has sd 1/sqrt(N)
}
