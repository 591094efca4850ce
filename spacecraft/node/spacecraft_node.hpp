#pragma once
// ffsim-spacecraft's DDS shell (DESIGN §4): read → convert (spacecraft/wire) → FlightCore::step → convert →
// write, once per step.
//   topics read:    ffsim/sim/sensors (partition sc/<id>, from the world only), ffsim/formation/nav (the
//                   peers' partitions sc/<peer>, or sc/chief with one filter per deputy; only from the
//                   participant that announced that sc_id), ffsim/ground/chief, ffsim/ground/guidance (own),
//                   ffsim/ground/command (sc/<id>), ffsim/ground/watermark (for the playback)
//   topics written: ffsim/formation/nav (sc/<id>, with the step's range links; sc/chief while the chief with
//                   one filter per deputy), ffsim/tm/housekeeping, ffsim/tm/maneuver, ffsim/tm/ack (sc/<id>),
//                   ffsim/tm/playback/{housekeeping,nav,maneuver}, ffsim/sim/actuation (last: it ends our
//                   step), ffsim/sim/ready
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "services/scenario/scenario.hpp"

namespace ffsim::fsw {

struct SpacecraftNodeOptions {
  std::uint32_t domain_id = 0;
  int participant_id = 2;
  std::string qos_file;
  bool multi_host = false;
  bool expect_ground = true;
  // Called with the exit code when the step loop is done, before the DDS endpoints and participant are torn
  // down (main arms a deadline on the teardown with it: Fast DDS 2.9 can deadlock there).
  std::function<void(int)> on_loop_end;
};

// Exit codes: 0 the run ended; 1 the world went away or a step failed; 3 we were dropped (safe mode).
int run_spacecraft(const scenario::FlightSoftwareConfig& cfg, const SpacecraftNodeOptions& options,
                   const std::atomic<bool>& stop);

}  // namespace ffsim::fsw
