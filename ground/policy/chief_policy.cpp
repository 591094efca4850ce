#include "ground/policy/chief_policy.hpp"

#include <algorithm>
#include <limits>
#include <vector>

#include <fmt/core.h>

namespace ffsim::ground {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Distance to the formation centre: the relative estimate about the chief in force (alive or virtual).
double distance_to_centre_m(const FormationSnapshot& snap, const SpacecraftTelemetry& sc) {
  if (sc.sc_id == snap.chief_id) return 0.0;
  if (!sc.nav || !sc.nav->rel_valid || sc.nav->chief_id != snap.chief_id) return kInf;
  return sc.nav->rel_pos_lvlh_m.norm();
}

struct Ranked {
  std::uint32_t sc_id;
  double fuel_kg;
  double distance_m;
};

ChiefDecision base_decision(const FormationSnapshot& snap) {
  ChiefDecision d;
  d.chief_id = snap.chief_id;
  d.epoch = snap.chief_epoch;
  d.decided_step = snap.step;
  d.effective_step = snap.step + 1;
  return d;
}

ChiefDecision refuse(ChiefDecision d, std::string reason, std::string detail) {
  d.outcome = ChiefOutcome::refuse;
  d.reason = std::move(reason);
  d.detail = std::move(detail);
  return d;
}

ChiefDecision change_to(const FormationSnapshot& snap, ChiefDecision d, std::uint32_t sc_id,
                        const char* reason, std::string detail) {
  const std::uint32_t known = max_known_epoch(snap);
  const auto next = next_chief_epoch(std::span<const std::uint32_t>(&known, 1));
  if (!next) return refuse(std::move(d), "epoch exhausted", next.error().message);
  d.outcome = ChiefOutcome::change;
  d.chief_id = sc_id;
  d.epoch = *next;
  d.reason = reason;
  d.detail = std::move(detail);
  return d;
}

// The ranked choice among the candidates; `exclude`: the chief in force, unless it is replaced for loss.
ChiefDecision ranked_choice(const FormationSnapshot& snap, const HealthReport& health, ChiefDecision d,
                            const char* reason, std::optional<std::uint32_t> exclude,
                            const ChiefPolicyConfig& cfg) {
  std::vector<Ranked> c;
  for (const auto& sc : snap.spacecraft) {
    if (exclude && sc.sc_id == *exclude) continue;
    if (chief_ineligibility(snap, health, sc.sc_id)) continue;
    c.push_back({sc.sc_id, sc.hk->fuel_kg, distance_to_centre_m(snap, sc)});
  }
  if (c.empty()) {
    return refuse(std::move(d), kReasonNoCandidate, "no alive spacecraft with healthy navigation");
  }
  const std::size_t n_candidates = c.size();
  // 1. most fuel left.
  const auto by_fuel = [](const Ranked& a, const Ranked& b) { return a.fuel_kg < b.fuel_kg; };
  const double best_fuel = std::max_element(c.begin(), c.end(), by_fuel)->fuel_kg;
  std::erase_if(c, [&](const Ranked& r) { return r.fuel_kg < best_fuel - cfg.fuel_tie_kg; });
  std::string rule = fmt::format("most fuel {:.4f} kg", best_fuel);
  if (c.size() > 1) {
    // 2. closest to the formation centre.
    const std::size_t tied_on_fuel = c.size();
    const auto by_distance = [](const Ranked& a, const Ranked& b) { return a.distance_m < b.distance_m; };
    const double best_d = std::min_element(c.begin(), c.end(), by_distance)->distance_m;
    if (best_d < kInf) {
      std::erase_if(c, [&](const Ranked& r) { return r.distance_m > best_d + cfg.distance_tie_m; });
    }
    rule = fmt::format("{} tied on fuel {:.4f} kg, closest to the centre {:.1f} m", tied_on_fuel, best_fuel,
                       best_d);
    // 3. lowest sc_id.
    if (c.size() > 1) rule += fmt::format(", {} tied on distance, lowest sc_id", c.size());
  }
  const auto by_id = [](const Ranked& a, const Ranked& b) { return a.sc_id < b.sc_id; };
  const std::uint32_t chosen = std::min_element(c.begin(), c.end(), by_id)->sc_id;
  return change_to(snap, std::move(d), chosen, reason,
                   fmt::format("sc {} chosen among {} candidates: {}", chosen, n_candidates, rule));
}

}  // namespace

std::optional<std::string> chief_ineligibility(const FormationSnapshot& snap, const HealthReport& health,
                                               std::uint32_t sc_id) {
  const SpacecraftTelemetry* sc = snap.find(sc_id);
  const SpacecraftHealth* h = health.find(sc_id);
  if (sc == nullptr || h == nullptr) return fmt::format("sc {} is unknown", sc_id);
  if (h->lost) return fmt::format("sc {} is lost", sc_id);
  if (h->stale) return fmt::format("sc {} is stale", sc_id);
  if (!h->nav_healthy) return fmt::format("sc {} navigation not healthy", sc_id);
  if (sc->hk->mode == SpacecraftMode::safe) return fmt::format("sc {} is in safe mode", sc_id);
  return std::nullopt;
}

ChiefDecision decide_chief(const FormationSnapshot& snap, const HealthReport& health, const ChiefRequest& req,
                           const ChiefPolicyConfig& cfg) {
  ChiefDecision d = base_decision(snap);
  const SpacecraftHealth* chief = health.find(snap.chief_id);
  const bool chief_lost = chief == nullptr || chief->lost;

  switch (req.trigger) {
    case ChiefTrigger::automatic:
      if (!chief_lost) {
        d.reason = "chief alive";
        d.detail = fmt::format("sc {} stays chief (epoch {})", snap.chief_id, snap.chief_epoch);
        return d;
      }
      return ranked_choice(snap, health, std::move(d), kReasonChiefLost, std::nullopt, cfg);

    case ChiefTrigger::operator_request:
    case ChiefTrigger::fuel_balance: {
      const char* reason =
          req.trigger == ChiefTrigger::operator_request ? kReasonOperator : kReasonFuelBalance;
      if (!req.candidate_id) {
        if (req.trigger == ChiefTrigger::fuel_balance) {
          return refuse(std::move(d), "no candidate proposed", "fuel balance request without a candidate");
        }
        return ranked_choice(snap, health, std::move(d), reason, snap.chief_id, cfg);
      }
      const std::uint32_t id = *req.candidate_id;
      if (id == snap.chief_id && !chief_lost) {
        return refuse(std::move(d), fmt::format("sc {} is already chief", id),
                      fmt::format("{} for the chief in force (epoch {})", reason, snap.chief_epoch));
      }
      if (auto why = chief_ineligibility(snap, health, id)) {
        const SpacecraftHealth* h = health.find(id);
        return refuse(std::move(d), *why, h ? h->detail : *why);
      }
      return change_to(snap, std::move(d), id, reason, fmt::format("sc {} named by the {}", id, reason));
    }
  }
  return d;
}

Result<std::uint32_t> next_chief_epoch(std::span<const std::uint32_t> known) {
  std::uint32_t max = 0;
  for (std::uint32_t e : known) max = std::max(max, e);
  if (max == std::numeric_limits<std::uint32_t>::max()) {
    return make_error(
        ErrorCode::invalid_argument,
        fmt::format("chief_policy.cpp: chief epoch {} is the largest uint32; no next epoch", max));
  }
  return max + 1;
}

std::uint32_t max_known_epoch(const FormationSnapshot& snap) {
  std::uint32_t max = std::max(snap.chief_epoch, snap.archive_max_epoch);
  for (const auto& sc : snap.spacecraft) {
    if (sc.hk) max = std::max(max, sc.hk->chief_epoch);
    if (sc.nav) max = std::max(max, sc.nav->chief_epoch);
  }
  return max;
}

}  // namespace ffsim::ground
