#include "ground/core/ground_core.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <variant>

#include <fmt/core.h>

#include "astro/formation/reference_orbit.hpp"
#include "ground/policy/chief_policy.hpp"
#include "ground/policy/fuel_policy.hpp"
#include "ground/policy/health.hpp"
#include "ground/policy/keep_out.hpp"

namespace ffsim::ground {

struct GroundCore::Step {
  FormationSnapshot snap;
  HealthReport health;
  Decisions out;
  std::uint64_t k = 0;
};

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

FormationGeometry policy_geometry(scenario::Geometry g) {
  switch (g) {
    case scenario::Geometry::pco:
      return FormationGeometry::pco;
    case scenario::Geometry::gco:
      return FormationGeometry::gco;
    case scenario::Geometry::along_track:
      return FormationGeometry::along_track;
    case scenario::Geometry::in_track:
      return FormationGeometry::in_track;
    case scenario::Geometry::explicit_elements:
      break;
  }
  return FormationGeometry::explicit_elements;
}

FuelBalancing policy_balancing(scenario::FuelBalancing b) {
  switch (b) {
    case scenario::FuelBalancing::none:
      return FuelBalancing::none;
    case scenario::FuelBalancing::formation_rotation:
      return FuelBalancing::formation_rotation;
    case scenario::FuelBalancing::chief_rotation:
      return FuelBalancing::chief_rotation;
    case scenario::FuelBalancing::automatic:
      break;
  }
  return FuelBalancing::automatic;
}

// The fuel-balancing method of the scenario (fuel_policy.hpp): auto → formation rotation for PCO and GCO.
FuelMethod fuel_method(const scenario::Scenario& s) {
  return fuel_balancing_method(policy_balancing(s.ground.fuel_balancing),
                               policy_geometry(s.formation.geometry));
}

// The common phase rate of a rotating formation: the scenario's, or the book's α̇ (10.52).
Result<double> rotation_rate_radps(const scenario::Scenario& s) {
  if (s.ground.alpha_dot_radps) return *s.ground.alpha_dot_radps;
  return formation_phase_rates({s.chief.mean.a_m, s.chief.mean.e, s.chief.mean.i_rad}, s.earth())
      .map([](const PhaseRates& r) { return r.alpha_dot_radps; });
}

GuidanceGeometry guidance_geometry(scenario::Geometry g) {
  switch (g) {
    case scenario::Geometry::gco:
      return GuidanceGeometry::gco;
    case scenario::Geometry::along_track:
      return GuidanceGeometry::along_track;
    case scenario::Geometry::in_track:
      return GuidanceGeometry::in_track;
    case scenario::Geometry::pco:
    case scenario::Geometry::explicit_elements:
      break;
  }
  return GuidanceGeometry::pco;
}

void set_slot(Guidance& g, const Slot& slot) {
  g.slot = slot;
  g.rho_cross_m = cross_track_amplitude_m(g.geometry, slot.rho_m);
}

Guidance initial_guidance(const scenario::Scenario& s, const scenario::SpacecraftConfig& sc,
                          double alpha_dot_radps) {
  Guidance g;
  g.sc_id = sc.sc_id;
  g.geometry = guidance_geometry(s.formation.geometry);
  const bool slotted = !sc.slot.at_reference;
  set_slot(g, {slotted ? sc.slot.rho_m : 0.0, sc.slot.along_track_m, sc.slot.alpha0_rad,
               slotted ? alpha_dot_radps : 0.0, 0.0});
  g.ref_mean = s.chief.mean;
  return g;
}

CommandKind command_kind(SpacecraftMode mode) {
  switch (mode) {
    case SpacecraftMode::safe:
      return CommandKind::mode_safe;
    case SpacecraftMode::standby:
      return CommandKind::mode_standby;
    default:
      return CommandKind::mode_keep;
  }
}

std::string truncated(const std::string& text, std::size_t n) { return text.substr(0, n); }

}  // namespace

double cross_track_amplitude_m(GuidanceGeometry geometry, double rho_m) {
  return geometry == GuidanceGeometry::gco ? std::sqrt(3.0) / 2.0 * rho_m : rho_m;
}

Result<std::uint32_t> parse_ground_session(const std::string& value) {
  std::uint64_t v = 0;
  const bool digits = !value.empty() && value.size() <= 10 &&
                      std::all_of(value.begin(), value.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (digits) v = std::stoull(value);
  if (!digits || v < 1 || v >= std::numeric_limits<std::uint32_t>::max())
    return make_error(ErrorCode::parse_error,
                      fmt::format("run_info ground_session = '{}': expected a session number in [1, {}]",
                                  value, std::numeric_limits<std::uint32_t>::max() - 1));
  return static_cast<std::uint32_t>(v);
}

GroundCore::GroundCore(const scenario::Scenario& scenario, double alpha_dot_radps)
    : scenario_(scenario), alpha_dot_radps_(alpha_dot_radps) {
  reference_n_radps_ = std::sqrt(scenario_.earth().mu_m3ps2 / std::pow(scenario_.chief.mean.a_m, 3));
  for (std::size_t i = 0; i < scenario_.events.size(); ++i)
    if (scenario_.events[i].kind == scenario::EventKind::ground_command) scripted_.push_back(i);
  std::stable_sort(scripted_.begin(), scripted_.end(), [&](std::size_t a, std::size_t b) {
    return scenario_.events[a].step < scenario_.events[b].step;
  });
}

Result<GroundCore> GroundCore::create(const scenario::Scenario& s, const GroundStart& start) {
  // Fuel balancing by formation rotation (issue 6 item 3, book 8.8 and 10.5): every slot's phase advances at
  // the common rate from step 0, so every deputy spends equal time in the costly and the cheap phases.
  double alpha_dot_radps = 0.0;
  if (fuel_method(s) == FuelMethod::formation_rotation) {
    const auto rate = rotation_rate_radps(s);
    if (!rate) return make_error(rate.error().code, "formation rotation: " + rate.error().message);
    alpha_dot_radps = *rate;
  }
  GroundCore core(s, alpha_dot_radps);
  core.chief_.chief_id = s.initial_chief_id;
  if (start.chief) core.chief_ = *start.chief;
  for (const auto& sc : s.spacecraft) {
    const auto it = start.guidance.find(sc.sc_id);
    core.guidance_[sc.sc_id] =
        it != start.guidance.end() ? it->second : initial_guidance(s, sc, alpha_dot_radps);
  }
  core.last_cmd_id_ = start.last_cmd_id;
  return core;
}

Decisions GroundCore::initial() const {
  Decisions out;
  out.chief.push_back(chief_);
  for (const auto& sc : scenario_.spacecraft) out.guidance.push_back(guidance_.at(sc.sc_id));
  if (alpha_dot_radps_ != 0.0)
    out.log.push_back(
        {false, fmt::format("formation rotation: α̇ = {:.6g}°/day", alpha_dot_radps_ * 86400.0 * kDegPerRad)});
  return out;
}

std::vector<OperatorAnswer> GroundCore::answer_undecided(std::span<const PendingRequest> requests,
                                                         Undecided why) {
  std::vector<OperatorAnswer> out;
  for (const auto& r : requests) {
    if (why == Undecided::no_decision_steps)
      out.push_back({r.console_id, r.request_id, ReplyStatus::rejected, 0,
                     "this ground makes no decisions (ground.decision_period_steps is 0)"});
    else
      out.push_back(
          {r.console_id, r.request_id, ReplyStatus::error, 0, "the run ended before the next decision step"});
  }
  return out;
}

void GroundCore::assign_chief(Step& st, std::uint32_t chief_id, std::uint32_t epoch,
                              const std::string& reason, const std::string& detail) {
  ChiefInForce a;
  a.formation_id = st.snap.formation_id;
  a.epoch = epoch;
  a.chief_id = chief_id;
  a.reason = reason;
  a.decided_step = st.k;
  a.effective_step = st.k + 1;
  st.out.chief.push_back(a);
  st.out.events.push_back({st.k, st.snap.t_s, "ground", "chief_assigned",
                           fmt::format("epoch={} to={} from={} reason={} ({})", epoch, chief_id,
                                       st.snap.chief_id, reason, detail)});
  st.out.log.push_back(
      {false, fmt::format("k={} chief epoch {} → sc {} ({}: {})", st.k, epoch, chief_id, reason, detail)});
  chief_ = a;
  st.snap.chief_id = chief_id;
  st.snap.chief_epoch = epoch;
}

// A new chief: every slot is re-expressed about it (slots.hpp: slot_i − slot_new), so the formation keeps its
// shape. The new chief sits at the reference (no chief maneuvers), the old one, if alive, takes −slot_new.
// After a chief loss this is the virtual chief (DESIGN §5): the formation reference stays where the lost
// chief was, at −slot_new from the new chief, and the new chief keeps its own slot about it. (Keeping slots
// about an inertial virtual chief, a propagated orbit, was tried: its absolute navigation — GNSS with a 2 m
// common error — held the formation to 100–120 m only, at 3 × the Δv.) The guidance then carries
// virtual_chief and, as its reference mean elements, the lost chief's from its last absolute estimate.
int GroundCore::reexpress_slots(Step& st, std::uint32_t new_chief, std::optional<std::uint32_t> lost_chief) {
  const auto at = guidance_.find(new_chief);
  if (at == guidance_.end()) return 0;
  const std::uint64_t k = st.k;
  const double t_e = static_cast<double>(k + 1) * scenario_.dt_s;
  const Slot centre = at->second.slot;  // the new chief's slot about the reference
  std::optional<astro::formation::ReferenceOrbit> ref;
  if (lost_chief) {
    const auto* tm = st.snap.find(*lost_chief);
    if (tm && tm->nav && tm->nav->abs_valid) {
      if (auto r = astro::formation::reference_from_state(tm->nav->abs_eci, tm->nav->t_s, scenario_.earth()))
        ref = *r;
    }
  }
  int slots = 0;
  for (auto& [id, g] : guidance_) {
    if (lost_chief && id == *lost_chief) continue;
    Slot slot = slot_about(g.slot, centre, t_e);
    if (ref) slot = re_epoched(slot, ref->t_epoch_s);
    set_slot(g, slot);
    ++g.version;
    g.effective_step = k + 1;
    if (lost_chief) g.virtual_chief = true;
    if (ref) g.ref_mean = ref->mean;
    st.out.guidance.push_back(g);
    ++slots;
  }
  if (lost_chief) {
    const std::string detail = fmt::format(
        "virtual chief at −slot of sc {} (ρ {:.1f} m, α {:.1f}°, along-track {:.1f} m): {} slots "
        "re-expressed "
        "about sc {} from step {}",
        new_chief, centre.rho_m, centre.alpha_at(t_e) * kDegPerRad, centre.along_track_m, slots, new_chief,
        k + 1);
    st.out.log.push_back({false, fmt::format("k={} {}", k, detail)});
    st.out.events.push_back({k, st.snap.t_s, "ground", "virtual_chief", detail});
  }
  return slots;
}

std::uint32_t GroundCore::issue_command(Step& st, std::uint32_t sc_id, SpacecraftMode mode,
                                        const std::string& text) {
  GroundCommand c;
  c.sc_id = sc_id;
  c.cmd_id = ++last_cmd_id_;
  c.issued_step = st.k;
  c.effective_step = st.k + 1;
  c.kind = command_kind(mode);
  c.text = truncated(text, 128);
  st.out.commands.push_back(c);
  st.out.log.push_back({false, fmt::format("k={} command {} to sc {}: {} (effective {})", st.k, c.cmd_id,
                                           sc_id, text, st.k + 1)});
  return c.cmd_id;
}

// New slots for every deputy from k + 1 (formation set): the phase stays continuous unless set.
std::pair<ReplyStatus, std::string> GroundCore::set_formation(Step& st, const FormationSetCommand& f) {
  const auto& s = scenario_;
  if (s.formation.geometry != scenario::Geometry::pco && s.formation.geometry != scenario::Geometry::gco)
    return {ReplyStatus::rejected, "formation set: only PCO and GCO slots have ρ, phase and rotation"};
  std::optional<double> alpha_dot;
  if (f.rotation && !*f.rotation) alpha_dot = 0.0;
  if (f.rotation && *f.rotation) {
    const auto rate = rotation_rate_radps(s);
    if (!rate) return {ReplyStatus::rejected, "formation set --rotation: " + rate.error().message};
    alpha_dot = *rate;
  }
  for (const auto& p : f.phases) {
    const auto it = guidance_.find(p.sc_id);
    if (it == guidance_.end() || it->second.slot.rho_m == 0.0)
      return {ReplyStatus::rejected,
              fmt::format("formation set --phase: sc {} has no slot to phase", p.sc_id)};
  }
  const std::uint64_t k = st.k;
  const double t_e = static_cast<double>(k + 1) * s.dt_s;
  int changed = 0;
  for (auto& [id, g] : guidance_) {
    if (g.slot.rho_m == 0.0) continue;  // at the reference (the chief): no slot
    std::optional<double> phase;
    for (const auto& p : f.phases)
      if (p.sc_id == id) phase = p.alpha_deg * std::numbers::pi / 180.0;
    Slot slot = with_phase(g.slot, t_e, alpha_dot.value_or(g.slot.alpha_dot_radps), phase);
    if (f.rho_m) slot.rho_m = *f.rho_m;
    set_slot(g, slot);
    ++g.version;
    g.effective_step = k + 1;
    st.out.guidance.push_back(g);
    ++changed;
  }
  return {ReplyStatus::ok,
          fmt::format("{} slot{} from step {}{}", changed, changed == 1 ? "" : "s", k + 1,
                      alpha_dot ? fmt::format(", α̇ = {:.6g}°/day", *alpha_dot * 86400.0 * kDegPerRad) : "")};
}

std::pair<ReplyStatus, std::string> GroundCore::execute(Step& st, const std::string& text) {
  const auto parsed = parse_operator_command(text);
  if (!parsed) return {ReplyStatus::error, parsed.error().message};
  const std::uint64_t k = st.k;
  if (const auto* c = std::get_if<ChiefAssignCommand>(&*parsed)) {
    const ChiefDecision d = decide_chief(st.snap, st.health, {ChiefTrigger::operator_request, c->sc_id});
    if (d.outcome != ChiefOutcome::change) return {ReplyStatus::rejected, d.reason};
    assign_chief(st, d.chief_id, d.epoch, d.reason, d.detail);
    return {ReplyStatus::ok, fmt::format("sc {} chief from step {} (epoch {})", d.chief_id, k + 1, d.epoch)};
  }
  if (const auto* c = std::get_if<ModeCommand>(&*parsed)) {
    const auto* h = st.health.find(c->sc_id);
    if (h == nullptr) return {ReplyStatus::rejected, fmt::format("sc {} is not in this formation", c->sc_id)};
    if (h->lost) return {ReplyStatus::rejected, fmt::format("sc {} is lost", c->sc_id)};
    const auto id = issue_command(st, c->sc_id, c->mode, to_text(*c));
    return {ReplyStatus::ok,
            fmt::format("command {}: sc {} mode {} from step {}", id, c->sc_id, mode_name(c->mode), k + 1)};
  }
  return set_formation(st, std::get<FormationSetCommand>(*parsed));
}

// Fuel balancing by chief rotation (fuel_policy.hpp): a leader–follower formation swaps the chief in place
// (the slots re-expressed about the new one, no Δv); a PCO/GCO's chief sits at the centre and would have to
// move there, so such a swap is declined with its reason (an event when the outcome changes).
void GroundCore::rotate_chief(Step& st) {
  const auto& s = scenario_;
  if (fuel_method(s) != FuelMethod::chief_rotation) return;
  const bool in_place = s.formation.geometry == scenario::Geometry::along_track ||
                        s.formation.geometry == scenario::Geometry::in_track;
  ChiefRotationConfig rc;
  rc.spread_threshold_kg = s.ground.chief_rotation_spread_kg;
  const auto r = decide_chief_rotation(st.snap, st.health,
                                       in_place ? SwapRelocation::re_reference : SwapRelocation::centre_chief,
                                       reference_n_radps_, rc);
  std::string outcome;
  if (r.outcome == ChiefRotationOutcome::swap) {
    const std::uint32_t old_chief = st.snap.chief_id;
    const ChiefDecision swap = decide_chief(st.snap, st.health, {ChiefTrigger::fuel_balance, r.candidate_id});
    if (swap.outcome == ChiefOutcome::change) {
      assign_chief(st, swap.chief_id, swap.epoch, swap.reason, swap.detail);
      reexpress_slots(st, swap.chief_id, std::nullopt);
      st.out.events.push_back({st.k, st.snap.t_s, "ground", "chief_rotation",
                               fmt::format("sc {} → sc {}: {}", old_chief, swap.chief_id, r.detail)});
    } else {
      outcome = "refused: " + swap.reason;
    }
  } else if (r.outcome == ChiefRotationOutcome::decline) {
    outcome = r.reason;
  }
  if (!outcome.empty() && outcome != last_rotation_decline_) {
    st.out.log.push_back(
        {true, fmt::format("k={} chief rotation declined: {} ({})", st.k, outcome, r.detail)});
    st.out.events.push_back(
        {st.k, st.snap.t_s, "ground", "chief_rotation_declined", outcome + ": " + r.detail});
  }
  last_rotation_decline_ = outcome;
}

// Keep-out: an event when a pair enters alert; its closing spacecraft is commanded to safe mode once.
void GroundCore::keep_out(Step& st) {
  KeepOutConfig cfg;
  cfg.keep_out_m = scenario_.ground.keep_out_m;
  cfg.horizon_orbits = scenario_.ground.keep_out_horizon_orbits;
  const KeepOutReport ko = monitor_keep_out(st.snap, st.health, reference_n_radps_, cfg);
  std::set<std::pair<std::uint32_t, std::uint32_t>> in_alert;
  for (const auto& a : ko.alerts) {
    in_alert.insert({a.sc_a, a.sc_b});
    if (!keep_out_pairs_.contains({a.sc_a, a.sc_b})) {
      st.out.log.push_back({true, fmt::format("k={} keep-out: {}", st.k, a.detail)});
      st.out.events.push_back({st.k, st.snap.t_s, "ground", "keep_out", a.detail});
    }
    const auto* tm = st.snap.find(a.closing_id);
    const bool safe_now = tm && tm->hk && tm->hk->mode == SpacecraftMode::safe;
    if (!safe_now && keep_out_safed_.insert(a.closing_id).second)
      issue_command(st, a.closing_id, SpacecraftMode::safe,
                    fmt::format("mode {} safe (keep-out {}-{})", a.closing_id, a.sc_a, a.sc_b));
  }
  keep_out_pairs_ = std::move(in_alert);
}

Decisions GroundCore::decide(FormationSnapshot snapshot, std::span<const PendingRequest> requests) {
  Step st;
  st.k = snapshot.step;
  st.snap = std::move(snapshot);
  st.snap.formation_id = chief_.formation_id;
  st.snap.chief_id = chief_.chief_id;
  st.snap.chief_epoch = chief_.epoch;
  const auto& s = scenario_;
  const std::uint64_t k = st.k;
  st.health =
      assess_health(st.snap, HealthConfig{s.ground.housekeeping_stale_steps, s.ground.nav_healthy_sigma_m});

  const std::uint32_t chief_before = st.snap.chief_id;
  const ChiefDecision d = decide_chief(st.snap, st.health, {ChiefTrigger::automatic, std::nullopt});
  if (d.outcome == ChiefOutcome::refuse) {
    st.out.log.push_back({true, fmt::format("k={} chief decision refused: {} ({})", k, d.reason, d.detail)});
    st.out.events.push_back({k, st.snap.t_s, "ground", "chief_refused", d.reason + ": " + d.detail});
  }
  if (d.outcome == ChiefOutcome::change) {
    assign_chief(st, d.chief_id, d.epoch, d.reason, d.detail);
    if (d.reason == kReasonChiefLost) reexpress_slots(st, d.chief_id, chief_before);
  }

  // The scenario's ground_command events first (no reply), then the operator's requests in arrival order.
  std::vector<PendingRequest> todo;
  for (; scripted_done_ < scripted_.size() && s.events[scripted_[scripted_done_]].step <= k; ++scripted_done_)
    todo.push_back({0, 0, s.events[scripted_[scripted_done_]].text});
  todo.insert(todo.end(), requests.begin(), requests.end());
  for (const auto& pc : todo) {
    const auto [status, text] = execute(st, pc.text);
    static constexpr const char* kStatus[] = {"ok", "rejected", "error"};
    const char* word = kStatus[static_cast<int>(status)];
    const std::string source = pc.console_id == 0 ? "ground" : fmt::format("console-{}", pc.console_id);
    const std::string from = pc.console_id == 0 ? "scenario" : fmt::format("request={}", pc.request_id);
    st.out.events.push_back({k, st.snap.t_s, source, "operator_command",
                             fmt::format("{} '{}' → {}: {}", from, pc.text, word, text)});
    st.out.log.push_back(
        {status != ReplyStatus::ok, fmt::format("k={} {} '{}' → {}: {}", k, source, pc.text, word, text)});
    if (pc.console_id != 0)
      st.out.answers.push_back({pc.console_id, pc.request_id, status, status == ReplyStatus::ok ? k + 1 : 0,
                                truncated(text, 1024)});
  }

  rotate_chief(st);
  keep_out(st);
  return std::move(st.out);
}

}  // namespace ffsim::ground
