#pragma once
// The bare lockstep barrier (DESIGN §4 without any work in it): a "world" process and N + 1 members (a
// "ground" and N "spacecraft"), each its own process and DDS participant with ffsim's participant ids (world
// 0, ground 1, spacecraft 2..N+1), the default loopback transport profile and the topic table's QoS rows.
// Per step k the world writes one StepStatus(k) (ffsim/sim/step_status, lockstep row, empty live and dropped
// sets: its smallest sample) and waits for one GroundStep(k) (ffsim/sim/ground_step, lockstep row, 12 bytes)
// from every member before it starts k+1; a member waits for StepStatus(k) and answers with GroundStep(k).
// Both sides hand samples from the listener thread to the step loop through bus::StepBuffer, as the real
// nodes do. Start: the Ready handshake of bus/ready.hpp, then the world waits until its writer and reader are
// matched with every member.
#include <cstdint>
#include <string>

#include "bench/lockstep/processes.hpp"

namespace ffsim::bench {

struct BarrierProcessOptions {
  std::uint32_t domain = 0;
  double timeout_s = 10.0;  // Ready handshake and every per-step wait
  std::string log_level = "warn";
  // world
  std::uint32_t spacecraft = 0;    // N: members are the ground and spacecraft 1..N
  std::uint64_t steps = 0;         // steps run, window_steps + tail
  std::uint64_t window_steps = 0;  // a progress line after step 0 and after step window_steps
  // member
  std::string kind;                  // "ground" or "sc"
  std::uint32_t id = 0;              // 0 for the ground, sc id 1..N
  std::int32_t participant_id = -1;  // 1 for the ground, 1 + sc id for a spacecraft
};

// The hidden child modes (`--barrier-world`, `--barrier-member`): exit code 0 done, 1 failed.
int run_barrier_world(const BarrierProcessOptions& o);
int run_barrier_member(const BarrierProcessOptions& o);

struct BarrierRun {
  std::uint32_t spacecraft = 0;
  std::uint32_t domain = 0;
  std::uint64_t window_steps = 3000;
  std::uint64_t tail_steps = 30;
  double timeout_s = 120.0;  // the whole run
  std::string log_level = "warn";
};

// Starts the N + 2 barrier processes (this executable in its hidden modes), measures the stepping window and
// the CPU time of every process over it, stops them. Throws RuntimeError on any failure (after stopping every
// child it started).
Measurement measure_barrier(const std::string& self_exe, const BarrierRun& run);

}  // namespace ffsim::bench
