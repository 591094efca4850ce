#pragma once
// ffsim-ground's DDS shell (DESIGN §1, §4, §5, §6): it archives everything to SQLite, publishes the chief
// (epoch 1) and every FormationGuidance (version 1) at step 0, and is a barrier member every
// ground.decision_period_steps. At a decision step it hands the snapshot and the operator's requests to the
// pure GroundCore (ground/core/ground_core.hpp), writes and archives its decisions (wire.hpp converts), waits
// for their acknowledgment and writes GroundStep.
//   topics written: ffsim/ground/chief, ffsim/ground/guidance, ffsim/ground/command (one writer per
//                   spacecraft, partition sc/<id>), ffsim/console/reply, ffsim/sim/ground_step,
//                   ffsim/ground/watermark, ffsim/sim/ready
//   topics read (archive readers, keep-all): ffsim/tm/housekeeping, ffsim/formation/nav (partitions sc/*,
//                   range links included), ffsim/sim/truth, ffsim/tm/maneuver, ffsim/tm/ack (partitions sc/*),
//                   ffsim/sim/step_status; the replays to a resumed ground ffsim/tm/playback/housekeeping,
//                   …/nav, …/maneuver, …/truth, …/step_status; and ffsim/console/request
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "services/scenario/scenario.hpp"

namespace ffsim::ground {

struct GroundNodeOptions {
  std::uint32_t domain_id = 0;
  std::string qos_file;
  bool multi_host = false;
  std::string archive_path;
  std::string scenario_text;  // for run_info
  std::string git_hash;
  bool resume = false;  // continue the archive as the next ground session (a restart after a crash)
  // RTPS participant id: 1; a resumed ground takes another (`ffsim run`: 2 + spacecraft count), since the
  // shared-memory port of a SIGKILLed participant can stay wedged, and a new participant on it got no data.
  int participant_id = 1;
  // Called with the exit code once the archive is committed, before the DDS teardown (main puts a deadline
  // on the teardown with it: Fast DDS 2.9 can deadlock there).
  std::function<void(int)> on_loop_end;
};

struct GroundRunSummary {
  std::uint64_t last_step = 0;
  bool final_step_seen = false;
  std::string tail_missing;  // what of the run's last step never arrived (empty: the tail is complete)
  // The run ended and the archive holds its tail: the ground exits 0.
  bool complete() const { return final_step_seen && tail_missing.empty(); }
};

GroundRunSummary run_ground(const scenario::Scenario& scenario, const GroundNodeOptions& options,
                            const std::atomic<bool>& stop);

}  // namespace ffsim::ground
