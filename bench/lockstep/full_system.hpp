#pragma once
// The full system: a scenario of N spacecraft generated from scenarios/demo.yaml (a chief and N − 1 deputies
// on the demo's PCO, phases spread evenly, dt = 1 s, EKF), run by `ffsim run --json` as a child process with
// its archive, measured over a window of the stepping phase (start-up, Ready handshake and shut-down
// excluded), and the DDS samples it wrote counted from its archive.
#include <cstdint>
#include <string>
#include <vector>

#include "bench/lockstep/processes.hpp"

namespace ffsim::bench {

struct FullRun {
  std::string ffsim_exe;      // build/bin/ffsim
  std::string base_scenario;  // scenarios/demo.yaml
  std::string work_dir;       // scenario file and runs/ go here
  std::uint32_t spacecraft = 4;
  std::uint32_t domain = 0;
  std::uint64_t window_steps = 600;  // a multiple of the launcher's progress period
  std::uint64_t tail_steps = 30;     // run past the window so that every process is alive at its end
  double timeout_s = 600.0;          // the whole run
  std::string log_level = "warn";
};

// One topic's samples over the run: measured (archive rows) or derived (from the lockstep protocol).
struct TopicCount {
  std::string topic;
  std::string writer;
  double samples = 0.0;    // whole run
  int remote_readers = 0;  // readers in other processes each sample goes to (services/bus/topics.hpp)
  std::string how;         // how `samples` was obtained
};

struct FullResult {
  Measurement m;  // names: the N + 2 DDS processes (ground, sc-…, world)
  double dt_s = 1.0;
  std::uint64_t run_steps = 0;       // steps the run had (window + tail)
  std::uint64_t archived_steps = 0;  // step_status rows
  double launcher_cpu_s = 0.0;       // `ffsim run` itself over the window
  double whole_run_cpu_s = 0.0;      // getrusage(RUSAGE_CHILDREN): every process, start-up to exit
  double launcher_wall_s = 0.0;      // wall_s of the launcher's JSON summary
  std::vector<TopicCount> topics;
  double samples_per_step() const;
  double deliveries_per_step() const;
};

FullResult measure_full_system(const FullRun& run);

// The scenario of N spacecraft, written as YAML to `path`; returns its dt_s.
double write_scenario(const std::string& base, std::uint32_t spacecraft, const std::string& path);

}  // namespace ffsim::bench
