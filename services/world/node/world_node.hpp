#pragma once
// ffsim-world's DDS shell (DESIGN §4): the lockstep clock around WorldCore.
//   topics written: ffsim/sim/sensors (one writer per spacecraft partition sc/<id>), ffsim/sim/truth,
//                   ffsim/sim/step_status; ffsim/tm/playback/truth, ffsim/tm/playback/step_status (replay to
//                   a new ground session, DESIGN §6)
//   topics read:    ffsim/sim/ready, ffsim/sim/actuation, ffsim/sim/ground_step, ffsim/ground/chief,
//                   ffsim/ground/guidance, ffsim/ground/watermark (what to keep for a replay)
// Step k: SensorFrame(k) to each live spacecraft (truth at t_k, live set, chief and guidance in force) and
// TruthFrame(k); wait for Actuation(k) from every live spacecraft (bounded: member_timeout_s, or at once when
// its participant disappears: dropped, then sent a SensorFrame flagged `dropped` each step); integrate to
// t_(k+1); StepStatus(k) (to the ground and consoles); on a decision step wait for
// GroundStep(k) (bounded; without it the ground is absent).
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <set>
#include <string>

#include "services/bus/participant.hpp"
#include "services/scenario/scenario.hpp"

namespace ffsim::world {

struct WorldNodeOptions {
  std::uint32_t domain_id = 0;
  std::string qos_file;
  bool multi_host = false;
  bool expect_ground = true;
  double realtime_factor = 0.0;  // > 0: step k starts no earlier than wall k·dt/R (the barrier is kept)
  bool progress = false;         // progress lines (JSON) on stdout for the launcher
  // Called with the exit code when the step loop is done (or failed), before the DDS endpoints and
  // participant are torn down (main bounds the teardown with it: Fast DDS 2.9 can deadlock there).
  std::function<void(int)> on_loop_end;
};

struct WorldRunSummary {
  std::uint64_t steps_done = 0;
  bool deterministic = true;
  std::set<std::uint32_t> dropped;
  // Every final sample acknowledged and covered by the ground's last watermark (else the world exits 1).
  bool delivered = true;
};

// Runs the whole scenario. Throws bus::Timeout (Ready missing), bus::DdsError, RuntimeError (truth failure).
WorldRunSummary run_world(const scenario::Scenario& scenario, const WorldNodeOptions& options,
                          const std::atomic<bool>& stop);

}  // namespace ffsim::world
