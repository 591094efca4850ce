#pragma once
// The process plumbing of ffsim-lockstep-bench: start a child with its stdout/stderr on pipes, read their
// lines with the arrival time, sample the CPU time of any process from /proc, and stop exactly the children
// this program started (by pid, SIGTERM then SIGKILL) — on success, on error and on Ctrl-C alike.
#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ffsim::bench {

using Clock = std::chrono::steady_clock;

// A started child: its pid and the read ends of its stdout and stderr pipes (-1 if not captured).
struct Child {
  std::string name;
  pid_t pid = -1;
  int out_fd = -1;
  int err_fd = -1;
  bool reaped = false;
  int status = 0;        // waitpid status once reaped
  std::string out_rest;  // bytes after the last newline read from each pipe
  std::string err_rest;
};

// fork + execv; stdout/stderr go to pipes when asked, else they are inherited. Throws ffsim::RuntimeError.
Child spawn_child(const std::string& name, const std::vector<std::string>& argv, bool capture_stdout,
                  bool capture_stderr);

// utime + stime of every thread of a process, in seconds (/proc/<pid>/stat fields 14 and 15, clock ticks);
// nothing once the process is gone (or a zombie already reaped).
std::optional<double> process_cpu_s(pid_t pid);

// CPU time of every waited-for descendant of this process (getrusage RUSAGE_CHILDREN), user + system, s.
double children_cpu_s();

// Exit code of a reaped child: the code, or 128 + signal.
int exit_code(const Child& child);

// A line of a child's stdout or stderr and when it arrived.
struct Line {
  std::size_t child;  // index into the children polled
  bool is_stdout;
  std::string text;
  Clock::time_point at;
};

// Reads whatever lines are available on the children's pipes, waiting at most `wait` for the first one;
// closes a pipe at EOF.
std::vector<Line> read_lines(std::vector<Child>& children, std::chrono::milliseconds wait);

// Reaps every child that has exited (WNOHANG). Returns true when all are reaped.
bool reap_exited(std::vector<Child>& children);

// Stops the children still running: SIGTERM, up to `grace` for them to exit, then SIGKILL; reaps them all and
// closes their pipes. Only these pids are signalled.
void stop_children(std::vector<Child>& children, std::chrono::milliseconds grace);

// CPU time of a set of processes at one moment of a run: the moment a progress line for `step` arrived.
struct Snapshot {
  std::uint64_t step = 0;
  Clock::time_point at;
  std::vector<std::optional<double>> cpu_s;  // parallel to the pids sampled
};
Snapshot take_snapshot(std::uint64_t step, Clock::time_point at, const std::vector<pid_t>& pids);

// What one run measured between two snapshots (the stepping phase, start-up and shut-down excluded).
struct Measurement {
  std::uint64_t window_steps = 0;
  double window_wall_s = 0.0;
  std::vector<std::string> names;  // the DDS processes
  std::vector<double> cpu_s;       // their CPU time over the window, parallel to names
  bool cpu_complete = false;       // every process was sampled at both ends
  double total_wall_s = 0.0;       // the whole run, first spawn to last exit

  double steps_per_s() const { return window_wall_s > 0 ? window_steps / window_wall_s : 0.0; }
  // Σ CPU / (window steps × processes), µs.
  double cpu_us_per_step_per_process() const;
};

// Fills window_steps, window_wall_s, cpu_s from two snapshots of the same pids (the first `names.size()` of
// them are the DDS processes).
void fill_window(Measurement& m, const Snapshot& a, const Snapshot& b);

// A temporary directory (mkdtemp under $TMPDIR or /tmp) removed with everything in it at scope exit unless
// keep() was called.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  void keep() { keep_ = true; }

 private:
  std::string path_;
  bool keep_ = false;
};

}  // namespace ffsim::bench
