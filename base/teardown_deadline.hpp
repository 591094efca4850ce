#pragma once
// A deadline on a node's DDS teardown (DESIGN §4): Fast DDS 2.9 was seen to deadlock destroying endpoints
// and participants after a peer vanished (StatefulWriter::matched_reader_remove against the event thread).
// main() runs its node through run_with_teardown_deadline: the node arms the deadline when its step loop is
// done (the work is saved, only the teardown is left) with the exit code the process will have; if the node
// has not returned `limit` later, the main thread gets that code back with `overran` set and leaves at once
// with std::_Exit (no destructors, no atexit: the stuck thread holds DDS locks). Nothing here exits.
#include <chrono>
#include <functional>

namespace ffsim {

// The node's side: arm() once the step loop is done. Thread-safe; a second arm() changes the code only.
class TeardownDeadline {
 public:
  void arm(int exit_code);

 private:
  friend struct TeardownState;
  TeardownDeadline() = default;
  struct TeardownState* state_ = nullptr;
};

// The teardown limit of the node processes: far above a normal teardown (well under a second).
inline constexpr std::chrono::milliseconds kTeardownLimit{10'000};

struct TeardownOutcome {
  int exit_code = 0;
  bool overran = false;  // the node is still tearing down: the caller must std::_Exit(exit_code) now
};

// Runs node(deadline) on a worker thread and waits on the calling thread for it to return (its result,
// overran false) or, once armed, for `limit` to pass (the armed code, overran true; the worker is left
// running, so everything the node refers to must outlive the caller's std::_Exit). An exception from the
// node is rethrown here.
TeardownOutcome run_with_teardown_deadline(const std::function<int(TeardownDeadline&)>& node,
                                           std::chrono::milliseconds limit);

// For main(), after run_with_teardown_deadline: the code to return; or, when the teardown overran, the process
// leaves here on the calling (main) thread with std::_Exit(code): a DDS thread is stuck, so no destructors.
int exit_code_after_teardown(const TeardownOutcome& outcome);

}  // namespace ffsim
