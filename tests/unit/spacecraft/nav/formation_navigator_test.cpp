// Tests of spacecraft/nav/formation_navigator.hpp (the joint, cooperative relative filter).
// Truth: a chief and three deputies on a projected circular orbit (ρ = 500 m at α = 0°, 120°, 240°, the
// demo's geometry), propagated with astro's Propagator (CVODE, two-body + J2: 2–20 cm/day, far below the
// sensor noise). Sensors as issue 5 item 2: GNSS white 0.5 m per axis per receiver + a common Gauss–Markov
// error (2 m, τ = 1800 s); every spacecraft ranges to every other with its own bias (σ 0.05 m, range-rate σ
// 0.5 mm/s, 1 % dropouts). dt = 10 s over one orbit. Claims:
//   1. the joint filter is consistent (each own component inside 3σ on ≥ 95 % of steps, as
//      relative_navigator_test argues) and recovers every instrument's bias;
//   2. it beats one filter per deputy (RelativeNavigator fed the same deputy's data) on the line of sight, by
//      the margin the design claims: the bias/scale ambiguity of a single deputy is gone (≤ 1/3 of its error
//      over the second half orbit; measured ≈ 0.1);
//   3. a chief change maps every block to the state computed directly from truth in the new chief's LVLH, to
//      1e-9 m (noise-free fixes: the blocks start exactly at truth; T is exact, not a linearisation);
//   4. a member that leaves is marginalised out: the rest of the state and covariance are unchanged.
#include "spacecraft/nav/formation_navigator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <vector>

#include "astro/elements/orbital_elements.hpp"
#include "astro/force/force_model.hpp"
#include "astro/formation/lvlh_formations.hpp"
#include "astro/frames/lvlh.hpp"
#include "astro/propagation/propagator.hpp"
#include "astro/relative/nonlinear.hpp"
#include "spacecraft/nav/absolute_filter.hpp"
#include "tests/unit/spacecraft/nav/test_noise.hpp"

namespace ffsim::fsw::nav {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kDt = 10.0;
constexpr std::uint32_t kChief = 1;
const std::vector<std::uint32_t> kIds{1, 2, 3, 4};
const std::map<std::uint32_t, double> kBias{{1, -0.1}, {2, 0.2}, {3, 0.15}, {4, 0.3}};

struct Epoch {
  double t = 0.0;
  std::map<std::uint32_t, astro::StateEci> truth;
  std::map<std::uint32_t, astro::Vec6> rel_truth;  // w.r.t. the chief, its LVLH with its J2 acceleration
  std::map<std::uint32_t, GnssFix> fix;
  std::map<std::uint32_t, std::vector<RangeObservation>> links;  // measured by the key
};

std::vector<Epoch> make_epochs(double gnss_white_m, double orbits, std::uint64_t seed) {
  const astro::EarthConstants& e = astro::kEgm96;
  const astro::StateEci c0 = *astro::elements::to_state(
      astro::elements::ClassicalElements{6878.137e3, 0.0, 97.4 * kDeg, 0.0, 0.0, 0.0}, e.mu_m3ps2);
  const double n = std::sqrt(e.mu_m3ps2 / std::pow(6878.137e3, 3));
  astro::force::ForceModelConfig fc;
  fc.earth = e;
  fc.zonal_max_degree = 2;
  const astro::force::ForceModel model(fc, astro::time::Epoch{});
  const astro::Vec3 a0 = astro::relative::j2_gravity_eci(c0.pos_eci_m, e);
  std::map<std::uint32_t, std::unique_ptr<astro::propagation::Propagator>> prop;
  prop[kChief] = *astro::propagation::Propagator::create(model, c0, 100.0, 0.0);
  for (std::uint32_t id = 2; id <= 4; ++id) {
    const astro::Vec6 rel0 = astro::formation::pco_lvlh(500.0, (id - 2) * 120.0 * kDeg, n);
    prop[id] =
        *astro::propagation::Propagator::create(model, astro::frames::lvlh_to_eci(c0, rel0, &a0), 100.0, 0.0);
  }
  test::Noise rng(seed);
  astro::Vec3 common = 2.0 * astro::Vec3(rng.gauss(), rng.gauss(), rng.gauss());
  const double phi = std::exp(-kDt / 1800.0);
  const int steps = static_cast<int>(std::ceil(orbits * 2.0 * std::numbers::pi / n / kDt)) + 1;
  std::vector<Epoch> out;
  for (int k = 0; k < steps; ++k) {
    Epoch ep;
    ep.t = k * kDt;
    for (std::uint32_t id : kIds) ep.truth[id] = *prop[id]->advance_to(ep.t);
    const astro::Vec3 ac = astro::relative::j2_gravity_eci(ep.truth[kChief].pos_eci_m, e);
    for (std::uint32_t id : kIds) {
      ep.rel_truth[id] = astro::frames::eci_to_lvlh(ep.truth[kChief], ep.truth[id], &ac);
      GnssFix f;
      f.valid = gnss_white_m == 0.0 || rng.uniform() >= 0.01;
      f.t_s = ep.t;
      for (int i = 0; i < 3; ++i) {
        f.pos_eci_m(i) =
            ep.truth[id].pos_eci_m(i) + (gnss_white_m > 0.0 ? common(i) : 0.0) + gnss_white_m * rng.gauss();
        f.vel_eci_mps(i) = ep.truth[id].vel_eci_mps(i) + (gnss_white_m > 0.0 ? 0.05 * rng.gauss() : 0.0);
      }
      ep.fix[id] = f;
    }
    for (std::uint32_t a : kIds)
      for (std::uint32_t b : kIds) {
        if (a == b) continue;
        const astro::Vec6 rel = ep.rel_truth[a] - ep.rel_truth[b];
        RangeObservation r;
        r.partner_id = b;
        r.range_valid = r.rate_valid = rng.uniform() >= 0.01;
        r.range_m = rel.head<3>().norm() + kBias.at(a) + 0.05 * rng.gauss();
        r.range_rate_mps = rel.head<3>().dot(rel.tail<3>()) / rel.head<3>().norm() + 0.5e-3 * rng.gauss();
        ep.links[a].push_back(r);
      }
    out.push_back(std::move(ep));
    for (int i = 0; i < 3; ++i) common(i) = phi * common(i) + 2.0 * std::sqrt(1.0 - phi * phi) * rng.gauss();
  }
  return out;
}

RelativeNavConfig config(FilterKind filter) {
  RelativeNavConfig c;
  c.filter = filter;
  c.model = PredictionModel::nonlinear_j2;
  c.q_accel_m2ps3 = 2.0 * 3e-9 * 3e-9 * 600.0;  // the scenario default (J2-only truth: smaller would do)
  c.own_gnss.sigma_pos_m = c.chief_gnss.sigma_pos_m = 0.5;
  return c;
}

// The chief's published absolute estimates (its own filter on its fixes), one per epoch.
std::vector<ChiefData> chief_reports(const std::vector<Epoch>& eps) {
  AbsoluteFilter abs;
  std::vector<ChiefData> out;
  for (const auto& ep : eps) {
    if (abs.initialized()) {
      EXPECT_TRUE(abs.propagate_to(ep.t).has_value());
    }
    abs.fuse(ep.fix.at(kChief));
    out.push_back({abs.initialized(), ep.t, abs.state(), abs.covariance(), ep.fix.at(kChief)});
  }
  return out;
}

struct Figures {
  int steps = 0, inside = 0;
  double los_rms_m = 0.0, pos_rms_m = 0.0;
  double los2 = 0.0, pos2 = 0.0;
  int window = 0;
  // One step's error: always counted in steps, and in the RMS over the second half orbit.
  void add(const astro::Vec6& err, const astro::Vec6& truth, bool second_half) {
    ++steps;
    if (!second_half) return;
    los2 += std::pow(err.head<3>().dot(truth.head<3>().normalized()), 2);
    pos2 += err.head<3>().squaredNorm();
    ++window;
  }
  Figures& finish() {
    los_rms_m = std::sqrt(los2 / window);
    pos_rms_m = std::sqrt(pos2 / window);
    return *this;
  }
};

// Deputy `self`'s own estimate through the DESIGN §4 order; second-half-orbit figures.
Figures run_joint(const std::vector<Epoch>& eps, std::uint32_t self, FilterKind filter,
                  FormationNavigator* keep = nullptr) {
  const auto chief = chief_reports(eps);
  FormationNavigator nav(config(filter), self, kChief);
  Figures f;
  for (std::size_t k = 1; k < eps.size(); ++k) {
    const Epoch& prev = eps[k - 1];
    std::vector<MemberReport> peers;
    for (std::uint32_t id : kIds)
      if (id != self) peers.push_back({id, prev.fix.at(id), prev.links.at(id), astro::Vec3::Zero()});
    nav.fuse_peer_step({prev.t, prev.fix.at(self), chief[k - 1], peers});
    if (!nav.started()) continue;
    EXPECT_TRUE(nav.propagate_to(eps[k].t).has_value());
    nav.fuse_own(eps[k].t, eps[k].links.at(self));
    if (!nav.initialized()) continue;
    const RelVec x = nav.state();
    const RelMat p = nav.covariance();
    const astro::Vec6 err = x.head<6>() - eps[k].rel_truth.at(self);
    bool in3 = true;
    for (int i = 0; i < 6; ++i) in3 = in3 && std::fabs(err(i)) <= 3.0 * std::sqrt(p(i, i));
    f.inside += in3 ? 1 : 0;
    f.add(err, eps[k].rel_truth.at(self), k >= eps.size() / 2);
  }
  if (keep) *keep = nav;
  return f.finish();
}

Figures run_separate(const std::vector<Epoch>& eps, std::uint32_t self) {
  const auto chief = chief_reports(eps);
  RelativeNavigator nav(config(FilterKind::ekf), kChief);
  Figures f;
  for (std::size_t k = 1; k < eps.size(); ++k) {
    const Epoch& prev = eps[k - 1];
    std::vector<RangeObservation> to_self;
    for (const auto& r : prev.links.at(kChief))
      if (r.partner_id == self)
        to_self.push_back({kChief, r.range_valid, r.rate_valid, r.range_m, r.range_rate_mps});
    PeerStepInputs in;
    in.t_s = prev.t;
    in.own_fix = prev.fix.at(self);
    in.chief = chief[k - 1];
    in.ranges_to_self = to_self;
    nav.fuse_peer_step(in);
    if (!nav.initialized()) continue;
    EXPECT_TRUE(nav.propagate_to(eps[k].t).has_value());
    std::vector<RangeObservation> own;
    for (const auto& r : eps[k].links.at(self))
      if (r.partner_id == kChief) own.push_back(r);
    nav.fuse_own(eps[k].t, own);
    f.add(nav.rel_state_lvlh() - eps[k].rel_truth.at(self), eps[k].rel_truth.at(self), k >= eps.size() / 2);
  }
  return f.finish();
}

const std::vector<Epoch>& noisy() {
  static const std::vector<Epoch> eps = make_epochs(0.5, 1.0, 11);
  return eps;
}

TEST(FormationNavigator, ConsistentRecoversEveryBiasAndBeatsOneFilterPerDeputy) {
  FormationNavigator last(config(FilterKind::ekf), 2, kChief);
  const Figures joint = run_joint(noisy(), 2, FilterKind::ekf, &last);
  const Figures separate = run_separate(noisy(), 2);
  const double frac = static_cast<double>(joint.inside) / joint.steps;
  std::printf(
      "joint: inside 3σ %.1f %%, LOS RMS %.4f m, 3D RMS %.4f m; one filter per deputy: LOS %.4f, 3D %.4f\n",
      100.0 * frac, joint.los_rms_m, joint.pos_rms_m, separate.los_rms_m, separate.pos_rms_m);
  EXPECT_GE(joint.steps, 560);
  EXPECT_GE(frac, 0.95);
  EXPECT_LE(joint.los_rms_m, separate.los_rms_m / 3.0);
  EXPECT_LT(joint.pos_rms_m, separate.pos_rms_m);
  EXPECT_EQ(last.dimension(), 3 * 6 + 4);
  for (const auto& [id, b] : kBias) {
    const auto est = last.bias_m(id);
    ASSERT_TRUE(est.has_value()) << id;
    EXPECT_NEAR(*est, b, 0.01) << "instrument " << id;  // measured ≤ 3 mm; 1 cm ≈ 3σ of the joint estimate
  }
}

TEST(FormationNavigator, UkfAgreesWithEkf) {
  const Figures ekf = run_joint(noisy(), 3, FilterKind::ekf);
  const Figures ukf = run_joint(noisy(), 3, FilterKind::ukf);
  std::printf("deputy 3: EKF 3D RMS %.4f m, UKF %.4f m; UKF inside 3σ %.1f %%\n", ekf.pos_rms_m,
              ukf.pos_rms_m, 100.0 * ukf.inside / ukf.steps);
  EXPECT_LE(ukf.pos_rms_m, 1.1 * ekf.pos_rms_m);
  EXPECT_GE(static_cast<double>(ukf.inside) / ukf.steps, 0.95);
}

// Noise-free fixes: each block starts exactly at eci_to_lvlh(chief, member) (the frame being the chief's
// exact state), so after rereference() every block must equal the same quantity computed from truth about the
// new chief. Tolerance 1e-9 m, 1e-12 m/s: T is exact; what is left is rounding of 7e6 m ECI differences.
TEST(FormationNavigator, ChiefChangeMatchesTruthInTheNewFrame) {
  const auto eps = make_epochs(0.0, 0.01, 3);
  const Epoch& ep = eps[0];
  FormationNavigator nav(config(FilterKind::ekf), 2, kChief);
  std::vector<MemberReport> peers;
  for (std::uint32_t id : {1u, 3u, 4u}) peers.push_back({id, ep.fix.at(id), {}, astro::Vec3::Zero()});
  const ChiefData chief{true, ep.t, ep.truth.at(kChief), astro::Mat6::Identity(), ep.fix.at(kChief)};
  nav.fuse_peer_step({ep.t, ep.fix.at(2), chief, peers});
  ASSERT_TRUE(nav.initialized());
  for (std::uint32_t id : {2u, 3u, 4u})
    ASSERT_LT((*nav.member_state(id) - ep.rel_truth.at(id)).head<3>().norm(), 1e-9);
  const std::uint32_t new_chief = 3;
  ASSERT_TRUE(nav.rereference(new_chief, ep.truth.at(kChief), ep.truth.at(new_chief), true).has_value());
  EXPECT_EQ(nav.chief_id(), new_chief);
  EXPECT_FALSE(nav.member_state(new_chief).has_value());
  const astro::Vec3 an = astro::relative::j2_gravity_eci(ep.truth.at(new_chief).pos_eci_m, astro::kEgm96);
  for (std::uint32_t id : {1u, 2u, 4u}) {
    const astro::Vec6 direct = astro::frames::eci_to_lvlh(ep.truth.at(new_chief), ep.truth.at(id), &an);
    const auto mapped = nav.member_state(id);
    ASSERT_TRUE(mapped.has_value()) << id;
    EXPECT_LT((mapped->head<3>() - direct.head<3>()).norm(), 1e-9) << id;
    EXPECT_LT((mapped->tail<3>() - direct.tail<3>()).norm(), 1e-12) << id;
  }
  // The joint covariance follows the same linear map: the old chief's block is −T x_new, so its covariance is
  // T P_new Tᵀ × inflation, positive definite.
  EXPECT_EQ(Eigen::LLT<RelMat>(nav.covariance()).info(), Eigen::Success);
}

TEST(FormationNavigator, AMemberThatLeavesIsMarginalisedOut) {
  const auto& eps = noisy();
  const auto chief = chief_reports(eps);
  FormationNavigator nav(config(FilterKind::ekf), 2, kChief);
  auto step = [&](std::size_t k, const std::vector<std::uint32_t>& live) {
    const Epoch& prev = eps[k - 1];
    std::vector<MemberReport> peers;
    for (std::uint32_t id : live)
      if (id != 2) peers.push_back({id, prev.fix.at(id), prev.links.at(id), astro::Vec3::Zero()});
    nav.fuse_peer_step({prev.t, prev.fix.at(2), chief[k - 1], peers});
  };
  for (std::size_t k = 1; k < 50; ++k) {
    step(k, kIds);
    ASSERT_TRUE(nav.propagate_to(eps[k].t).has_value());
    nav.fuse_own(eps[k].t, eps[k].links.at(2));
  }
  ASSERT_EQ(nav.dimension(), 22);
  const RelVec before = nav.state();
  const RelMat p_before = nav.covariance();
  // Deputy 4 is gone at step 50: its rows go; deputy 3's data still arrive but the links to 4 are skipped.
  FormationNavigator copy = nav;
  const Epoch& prev = eps[49];
  std::vector<MemberReport> peers{{1, prev.fix.at(1), {}, astro::Vec3::Zero()}};
  GnssFix none;
  copy.fuse_peer_step({prev.t, none, chief[49], peers});  // no measurement at all: only the membership
  EXPECT_EQ(copy.dimension(), 22 - 7 - 7);                // 4 and 3 left (3 is absent from this report)
  EXPECT_FALSE(copy.member_state(4).has_value());
  EXPECT_FALSE(copy.bias_m(4).has_value());
  EXPECT_LT((copy.state() - before).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((copy.covariance() - p_before).cwiseAbs().maxCoeff(), 1e-15);
}

}  // namespace
}  // namespace ffsim::fsw::nav
