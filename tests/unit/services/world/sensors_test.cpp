// services/world/sensors and actuators: exact without noise; the noise has the statistics it claims.
#include <cmath>

#include <gtest/gtest.h>

#include "astro/frames/lvlh.hpp"
#include "services/world/core/actuators.hpp"
#include "services/world/core/sensors.hpp"

using namespace ffsim;
using namespace ffsim::world;
using astro::Vec3;

namespace {
astro::StateEci leo(double along_offset_m = 0.0) {
  astro::StateEci s;
  s.pos_eci_m = Vec3(7000e3, along_offset_m, 0.0);
  s.vel_eci_mps = Vec3(0.0, 7546.05, 0.0);
  return s;
}
}  // namespace

TEST(Gnss, NoiseFreeFixIsTruthPlusCommonError) {
  GnssNoise quiet{true, 0.0, 0.0, 0.0, 1800.0};
  const CounterNoise noise(1);
  const Vec3 common(1.0, -2.0, 3.0);
  const auto fix = gnss_fix(leo(), common, quiet, noise, 2, 10);
  EXPECT_TRUE(fix.valid);
  EXPECT_EQ(fix.pos_eci_m, leo().pos_eci_m + common);
  EXPECT_EQ(fix.vel_eci_mps, leo().vel_eci_mps);
}

// Gauss–Markov with σ = 2 m, τ = 1800 s, dt = 10 s over N = 200 000 steps (≈ 1100 correlation times): the
// sample variance has a relative sd of about sqrt(2·τ/(N·dt)) ≈ 4 %, so ±15 % is a 3.5σ bound; the lag-τ
// autocorrelation is e^-1 = 0.368 ± 0.05 for the same reason.
TEST(Gnss, CommonErrorIsGaussMarkovWithItsSigmaAndTau) {
  GnssNoise m;
  const double dt = 10.0;
  CommonGnssError common(m, dt);
  const CounterNoise noise(3);
  constexpr int N = 200000;
  const int lag = static_cast<int>(m.common_tau_s / dt);
  std::vector<double> x(N);
  for (int k = 0; k < N; ++k) x[k] = common.at(static_cast<std::uint64_t>(k), noise)[0];
  double s2 = 0, cross = 0;
  for (int k = 0; k < N; ++k) s2 += x[k] * x[k];
  for (int k = 0; k + lag < N; ++k) cross += x[k] * x[k + lag];
  const double var = s2 / N;
  EXPECT_NEAR(std::sqrt(var), m.common_sigma_m, 0.15 * m.common_sigma_m);
  EXPECT_NEAR(cross / (N - lag) / var, std::exp(-1.0), 0.05);
}

// Differencing two receivers' fixes of the same epoch cancels the common error: what remains has σ =
// sqrt(2)·0.5 m.
TEST(Gnss, DifferencedFixesCancelTheCommonError) {
  GnssNoise m;
  CommonGnssError common(m, 1.0);
  const CounterNoise noise(4);
  constexpr int N = 20000;
  double s2 = 0;
  for (int k = 0; k < N; ++k) {
    const auto& c = common.at(static_cast<std::uint64_t>(k), noise);
    const auto a = gnss_fix(leo(), c, m, noise, 1, static_cast<std::uint64_t>(k));
    const auto b = gnss_fix(leo(100.0), c, m, noise, 2, static_cast<std::uint64_t>(k));
    const double d = (b.pos_eci_m - a.pos_eci_m)[0];
    s2 += d * d;
  }
  EXPECT_NEAR(std::sqrt(s2 / N), std::sqrt(2.0) * m.white_sigma_m,
              0.05 * m.white_sigma_m);  // 5 % ≫ 1/sqrt(2N)
}

TEST(Ranging, NoiseFreeObservationIsExactPlusBias) {
  RangingNoise quiet{true, 0.0, 0.0, 0.0, 0.0, 100e3};
  const CounterNoise noise(5);
  auto a = leo();
  auto b = leo();
  b.pos_eci_m += Vec3(30.0, 40.0, 0.0);
  b.vel_eci_mps += Vec3(0.3, 0.0, 0.1);
  const auto obs = range_observation(a, b, 0.0, quiet, noise, 1, 2, 0);
  ASSERT_TRUE(obs.valid);
  EXPECT_DOUBLE_EQ(obs.range_m, 50.0);
  EXPECT_DOUBLE_EQ(obs.range_rate_mps, (30.0 * 0.3) / 50.0);
  EXPECT_DOUBLE_EQ(range_observation(a, b, 0.2, quiet, noise, 1, 2, 0).range_m, 50.2);
  b.pos_eci_m += Vec3(200e3, 0, 0);
  EXPECT_FALSE(range_observation(a, b, 0.0, quiet, noise, 1, 2, 0).valid) << "beyond max range";
}

// 1 % dropouts over N = 100 000 observations: the count is 1000 ± 31.5 (binomial sd), ±5 sd allowed.
TEST(Ranging, DropoutsAndNoiseHaveTheirRates) {
  RangingNoise m;
  const CounterNoise noise(6);
  auto a = leo();
  auto b = leo(500.0);
  constexpr int N = 100000;
  int dropped = 0;
  double s = 0, s2 = 0;
  int n = 0;
  for (int k = 0; k < N; ++k) {
    const auto obs = range_observation(a, b, m.range_bias_m, m, noise, 1, 2, static_cast<std::uint64_t>(k));
    if (!obs.valid) {
      ++dropped;
      continue;
    }
    const double e = obs.range_m - 500.0 - m.range_bias_m;
    s += e;
    s2 += e * e;
    ++n;
  }
  EXPECT_NEAR(dropped, 1000, 5 * 31.5);
  EXPECT_NEAR(s / n, 0.0, 5 * m.range_sigma_m / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(s2 / n), m.range_sigma_m, 0.03 * m.range_sigma_m);
}

TEST(Thruster, ExecutesTheCommandWithoutErrorsAndHonoursFaults) {
  const CounterNoise noise(7);
  const auto self = leo();
  const Vec3 dv(0.0, 0.01, 0.002);
  const Vec3 ideal = astro::frames::lvlh_vector_to_eci(self, dv);
  EXPECT_LT((executed_dv_eci(self, dv, {}, {}, noise, 1, 0) - ideal).norm(), 1e-15);
  EXPECT_EQ(executed_dv_eci(self, dv, {}, {true, 1.0}, noise, 1, 0), Vec3::Zero());
  EXPECT_LT((executed_dv_eci(self, dv, {}, {false, 0.5}, noise, 1, 0) - 0.5 * ideal).norm(), 1e-15);
}

// Pointing σ = 1 mrad per axis: the angle between command and delivery is Rayleigh with mean σ·sqrt(π/2);
// N = 20000 gives a relative sd of the mean ≈ 0.5 %, ±5 % allowed. Pointing alone keeps the magnitude.
TEST(Thruster, PointingAndMagnitudeErrorsHaveTheirSigma) {
  const CounterNoise noise(8);
  const auto self = leo();
  const Vec3 dv(0.01, 0.0, 0.0);
  const Vec3 ideal = astro::frames::lvlh_vector_to_eci(self, dv);
  constexpr int N = 20000;
  double angle_sum = 0, mag2 = 0;
  for (int k = 0; k < N; ++k) {
    const Vec3 p = executed_dv_eci(self, dv, {0.0, 1e-3}, {}, noise, 1, static_cast<std::uint64_t>(k));
    EXPECT_NEAR(p.norm(), dv.norm(), 1e-15);
    angle_sum += std::acos(std::min(1.0, p.dot(ideal) / (p.norm() * ideal.norm())));
    const Vec3 m = executed_dv_eci(self, dv, {0.02, 0.0}, {}, noise, 1, static_cast<std::uint64_t>(k));
    mag2 += std::pow(m.norm() / dv.norm() - 1.0, 2);
  }
  EXPECT_NEAR(angle_sum / N, 1e-3 * std::sqrt(M_PI / 2.0), 0.05 * 1e-3 * std::sqrt(M_PI / 2.0));
  EXPECT_NEAR(std::sqrt(mag2 / N), 0.02, 0.02 * 0.03);
}
