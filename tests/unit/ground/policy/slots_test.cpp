// ground/policy/slots: slots re-expressed about another spacecraft and re-phased. Exact geometry: the
// tolerances are a few ulps of the trigonometry (1e-9 m on 866 m, 1e-12 rad).
#include "ground/policy/slots.hpp"

#include <cmath>
#include <complex>
#include <numbers>

#include <gtest/gtest.h>

namespace ffsim::ground {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

// Two 500 m PCO slots at 120° and 0°: about each other the slot is 2ρ sin(60°) = 866.03 m at the phase of
// e^{i120°} − 1 = −1.5 + 0.866i, 150°. A rotating pair (same α̇) keeps that slot at every later time.
TEST(Slots, PcoSlotAboutAnotherIsThePhasorDifference) {
  const double rate = -3.3 * kDeg / 86400.0;
  const Slot a{500.0, 0.0, 120.0 * kDeg, rate, 0.0}, c{500.0, 0.0, 0.0, rate, 0.0};
  const double t = 3000.0;
  const Slot s = slot_about(a, c, t);
  EXPECT_NEAR(s.rho_m, 2.0 * 500.0 * std::sin(60.0 * kDeg), 1e-9);
  EXPECT_NEAR(std::remainder(s.alpha_at(t) - (150.0 * kDeg + rate * t), 2 * std::numbers::pi), 0.0, 1e-12);
  EXPECT_EQ(s.alpha_dot_radps, rate);
  // At any later time the phasor difference still holds.
  const double t2 = 9000.0;
  const auto z = std::polar(a.rho_m, a.alpha_at(t2)) - std::polar(c.rho_m, c.alpha_at(t2));
  EXPECT_NEAR(s.rho_m, std::abs(z), 1e-9);
  EXPECT_NEAR(std::remainder(s.alpha_at(t2) - std::arg(z), 2 * std::numbers::pi), 0.0, 1e-12);
  // The centre about itself sits at the reference; the reference (ρ 0) about the centre is the opposite slot.
  EXPECT_TRUE(slot_about(c, c, t).at_reference());
  const Slot back = slot_about(Slot{0.0, 0.0, 0.0, rate, 0.0}, c, t);
  EXPECT_NEAR(back.rho_m, 500.0, 1e-9);
  EXPECT_NEAR(std::remainder(back.alpha_at(t) - (c.alpha_at(t) + std::numbers::pi), 2 * std::numbers::pi),
              0.0, 1e-12);
}

TEST(Slots, AlongTrackOffsetsSubtract) {
  const Slot s = slot_about(Slot{0.0, -600.0, 0.0, 0.0, 0.0}, Slot{0.0, -200.0, 0.0, 0.0, 0.0}, 100.0);
  EXPECT_EQ(s.rho_m, 0.0);
  EXPECT_EQ(s.along_track_m, -400.0);
  EXPECT_EQ(slot_about(Slot{0.0, 0.0, 0.0, 0.0, 0.0}, Slot{0.0, -200.0, 0.0, 0.0, 0.0}, 100.0).along_track_m,
            200.0);
}

TEST(Slots, RephasingKeepsThePhaseContinuousUnlessSet) {
  const Slot s{500.0, 0.0, 30.0 * kDeg, 1e-6, 100.0};
  const Slot stopped = with_phase(s, 5000.0, 0.0);
  EXPECT_NEAR(stopped.alpha_at(5000.0), s.alpha_at(5000.0), 1e-15);
  EXPECT_NEAR(stopped.alpha_at(9000.0), s.alpha_at(5000.0), 1e-15);
  const Slot set = with_phase(s, 5000.0, 2e-6, 45.0 * kDeg);
  EXPECT_NEAR(set.alpha_at(5000.0), 45.0 * kDeg, 1e-15);
  EXPECT_NEAR(set.alpha_at(6000.0), 45.0 * kDeg + 2e-3, 1e-15);
  const Slot moved = re_epoched(s, 700.0);
  EXPECT_EQ(moved.ref_t_s, 700.0);
  EXPECT_NEAR(moved.alpha_at(4321.0), s.alpha_at(4321.0), 1e-15);
}

}  // namespace
}  // namespace ffsim::ground
