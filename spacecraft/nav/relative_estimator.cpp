#include "spacecraft/nav/relative_estimator.hpp"

#include <cmath>
#include <utility>

#include "astro/frames/lvlh.hpp"
#include "spacecraft/nav/formation_navigator.hpp"

namespace ffsim::fsw::nav {
namespace {

const PeerReport* find_peer(std::span<const PeerReport> peers, std::uint32_t id) {
  for (const auto& p : peers)
    if (p.sc_id == id) return &p;
  return nullptr;
}

// The old chief's state when it is gone (the virtual chief): the state c with eci_to_lvlh(c, new) =
// x_new/old, by fixed-point iteration from c = new (each pass shrinks the error by ~|ρ|/r ≈ 1e-4).
astro::StateEci virtual_old_chief(const astro::StateEci& new_chief, const astro::Vec6& new_rel_old) {
  astro::StateEci c = new_chief;
  for (int i = 0; i < 4; ++i) {
    const astro::StateEci d = astro::frames::lvlh_to_eci(c, new_rel_old);
    c.pos_eci_m += new_chief.pos_eci_m - d.pos_eci_m;
    c.vel_eci_mps += new_chief.vel_eci_mps - d.vel_eci_mps;
  }
  return c;
}

bool chief_changed(const RelativeStepInputs& in) {
  return in.previous_chief_id != 0 && in.previous_chief_id != in.chief_id;
}

// What both estimators do alike over their filter F: after the peers' step, propagate to t_k and fuse the own
// links (once the filter runs), and the read-outs.
template <class F>
class FilterEstimator : public RelativeEstimator {
 public:
  void apply_own_impulse(const astro::Vec3& dv_lvlh_mps) override { f_.apply_own_impulse(dv_lvlh_mps); }
  bool initialized() const override { return f_.initialized(); }
  RelVec state() const override { return f_.state(); }
  RelMat covariance() const override { return f_.covariance(); }
  RelativeNavDiagnostics diagnostics() const override { return f_.diagnostics(); }

 protected:
  template <class... Args>
  explicit FilterEstimator(Args&&... args) : f_(std::forward<Args>(args)...) {}
  Result<RelativeStepResult> finish_step(const RelativeStepInputs& in, bool running, RelativeStepResult out) {
    if (running) {
      if (auto r = f_.propagate_to(in.t_s); !r) return tl::unexpected(r.error());
      f_.fuse_own(in.t_s, in.own_ranges);
    }
    return out;
  }
  F f_;
};

// One filter per deputy (RelativeNavigator); the chief runs none.
class DeputyEstimator final : public FilterEstimator<RelativeNavigator> {
 public:
  DeputyEstimator(const RelativeNavConfig& cfg, std::uint32_t self_id, std::uint32_t chief_id,
                  bool partner_links)
      : FilterEstimator(cfg, chief_id), self_id_(self_id), partner_links_(partner_links) {}

  Result<RelativeStepResult> step(const RelativeStepInputs& in) override {
    RelativeStepResult out;
    if (in.chief_id == self_id_) return out;  // the reference needs no relative estimate
    if (chief_changed(in)) change_chief(in);
    const PeerReport* chief = find_peer(in.peers, in.chief_id);
    if (chief != nullptr && in.own_fix) {
      std::vector<PartnerEstimate> partners;
      std::vector<RangeObservation> to_self;
      for (const auto& p : in.peers) {
        if (p.sc_id != in.chief_id && !partner_links_) continue;  // the chief's data only
        if (p.sc_id != in.chief_id && p.rel_valid && p.chief_id == in.chief_id)
          partners.push_back({p.sc_id, p.t_s, p.rel_lvlh, p.rel_cov});
        for (const auto& link : p.links) {
          if (link.partner_id != self_id_) continue;
          RangeObservation o = link;
          o.partner_id = p.sc_id;
          to_self.push_back(o);
        }
      }
      PeerStepInputs step_in;
      step_in.t_s = chief->t_s;
      step_in.own_fix = *in.own_fix;
      step_in.chief = {chief->abs_valid, chief->t_s, chief->abs, chief->abs_cov, chief->raw_fix};
      step_in.partners = partners;
      step_in.ranges_to_self = to_self;
      out.max_nis = f_.fuse_peer_step(step_in).max_nis;
      if (f_.initialized() && chief->abs_valid) out.rel_at_chief_t = f_.rel_state_lvlh();
    }
    return finish_step(in, f_.initialized(), out);
  }

 private:
  // A higher-epoch ChiefAssignment in force from this step E (issue 5 item 3): re-reference without a cold
  // start, with both estimates at t_(E−1) from the peers' step-(E−1) reports. A deputy maps its estimate into
  // the new chief's frame (RelativeNavigator::rereference); the old chief, now a deputy, starts from its
  // absolute estimate minus the new chief's. When the old chief is gone, its state at t_(E−1) is the virtual
  // chief rebuilt from the new chief's absolute and relative estimates. Anything missing → a cold start.
  void change_chief(const RelativeStepInputs& in) {
    const std::uint32_t old_chief = in.previous_chief_id;
    const PeerReport* nc = find_peer(in.peers, in.chief_id);
    if (nc == nullptr || !nc->abs_valid) return f_.reset(in.chief_id);
    if (old_chief == self_id_) {
      if (in.own_abs && std::fabs(in.own_abs->t_s - nc->t_s) < 1e-6) {
        f_.initialize_from_absolute(in.chief_id, nc->t_s, in.own_abs->state, in.own_abs->cov, nc->abs,
                                    nc->abs_cov);
      } else {
        f_.reset(in.chief_id);
      }
      return;
    }
    if (!f_.initialized() || f_.chief_id() != old_chief || !nc->rel_valid || nc->chief_id != old_chief ||
        std::fabs(f_.time_s() - nc->t_s) > 1e-6)
      return f_.reset(in.chief_id);
    const PeerReport* oc = find_peer(in.peers, old_chief);
    const astro::StateEci old_abs =
        oc != nullptr && oc->abs_valid ? oc->abs : virtual_old_chief(nc->abs, nc->rel_lvlh);
    if (!f_.rereference(in.chief_id, {in.chief_id, nc->t_s, nc->rel_lvlh, nc->rel_cov}, old_abs, nc->abs))
      f_.reset(in.chief_id);
  }

  std::uint32_t self_id_;
  bool partner_links_;
};

// The joint filter of the whole formation (FormationNavigator). The chief runs it too (its own data as the
// chief's), so that a chief change is a linear map of one state for everyone.
class JointEstimator final : public FilterEstimator<FormationNavigator> {
 public:
  JointEstimator(const RelativeNavConfig& cfg, std::uint32_t self_id, std::uint32_t chief_id)
      : FilterEstimator(cfg, self_id, chief_id), self_id_(self_id) {}

  Result<RelativeStepResult> step(const RelativeStepInputs& in) override {
    RelativeStepResult out;
    if (chief_changed(in)) change_chief(in);
    const PeerReport* chief = find_peer(in.peers, in.chief_id);
    std::optional<ChiefData> cd;
    if (in.chief_id == self_id_) {
      if (in.own_abs && in.own_fix)
        cd = ChiefData{true, in.own_abs->t_s, in.own_abs->state, in.own_abs->cov, *in.own_fix};
    } else if (chief != nullptr) {
      cd = ChiefData{chief->abs_valid, chief->t_s, chief->abs, chief->abs_cov, chief->raw_fix};
    }
    if (cd && in.own_fix) {
      std::vector<MemberReport> peers;
      peers.reserve(in.peers.size());
      for (const auto& p : in.peers) peers.push_back({p.sc_id, p.raw_fix, p.links, p.burn_dv_lvlh_mps});
      const FormationStepInputs step_in{cd->t_s, *in.own_fix, *cd, peers};
      out.max_nis = f_.fuse_peer_step(step_in).max_nis;
      if (f_.initialized() && chief != nullptr && chief->abs_valid) out.rel_at_chief_t = f_.rel_state_lvlh();
    }
    return finish_step(in, f_.started(), out);
  }

 private:
  // The chief change (FormationNavigator::rereference) at t_(E−1): the new chief's absolute estimate (its
  // NavState, or our own when we are the new chief), the old chief's (its NavState, our own, or — gone — the
  // virtual chief rebuilt from the new chief's state and our joint estimate of it). Else a cold start.
  void change_chief(const RelativeStepInputs& in) {
    const std::uint32_t old_chief = in.previous_chief_id;
    const PeerReport* nc = find_peer(in.peers, in.chief_id);
    const PeerReport* oc = find_peer(in.peers, old_chief);
    std::optional<astro::StateEci> new_abs, old_abs;
    if (in.chief_id == self_id_ && in.own_abs)
      new_abs = in.own_abs->state;
    else if (nc != nullptr && nc->abs_valid)
      new_abs = nc->abs;
    const bool old_live = old_chief == self_id_ || oc != nullptr;
    if (old_chief == self_id_ && in.own_abs)
      old_abs = in.own_abs->state;
    else if (oc != nullptr && oc->abs_valid)
      old_abs = oc->abs;
    else if (new_abs)
      if (const auto x_new = f_.member_state(in.chief_id)) old_abs = virtual_old_chief(*new_abs, *x_new);
    if (!new_abs || !old_abs || !f_.rereference(in.chief_id, *old_abs, *new_abs, old_live))
      f_.reset(in.chief_id);
  }

  std::uint32_t self_id_;
};

}  // namespace

std::unique_ptr<RelativeEstimator> make_relative_estimator(const RelativeNavConfig& cfg, bool joint,
                                                           std::uint32_t self_id, std::uint32_t chief_id,
                                                           bool partner_links) {
  if (joint) return std::make_unique<JointEstimator>(cfg, self_id, chief_id);
  return std::make_unique<DeputyEstimator>(cfg, self_id, chief_id, partner_links);
}

}  // namespace ffsim::fsw::nav
