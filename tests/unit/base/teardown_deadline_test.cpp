// base/teardown_deadline.hpp: a node whose teardown overruns makes the main thread leave with the armed code
// within the deadline; one that finishes in time, or has not armed, keeps its own result.
#include "base/teardown_deadline.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <functional>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

namespace {
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

struct ChildExit {
  bool exited = false;  // exited normally (not a signal, not killed by us)
  int code = -1;
  Clock::duration elapsed{};
};

// Runs body in a forked child as its main() would and waits up to `bound` for it to exit; a child still
// running then is SIGKILLed (exited false).
template <class F>
ChildExit run_child(F body, Clock::duration bound) {
  const auto start = Clock::now();
  const pid_t pid = fork();
  if (pid == 0) std::_Exit(body());
  ChildExit out;
  int status = 0;
  while (Clock::now() - start < bound) {
    if (waitpid(pid, &status, WNOHANG) == pid) {
      out.elapsed = Clock::now() - start;
      out.exited = WIFEXITED(status);
      out.code = out.exited ? WEXITSTATUS(status) : -1;
      return out;
    }
    std::this_thread::sleep_for(5ms);
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return out;
}

// The main() of a node process, as the three node mains have it.
int node_main(const std::function<int(ffsim::TeardownDeadline&)>& node, std::chrono::milliseconds limit) {
  return ffsim::exit_code_after_teardown(ffsim::run_with_teardown_deadline(node, limit));
}

TEST(TeardownDeadline, OverrunExitsWithTheArmedCodeWithinTheDeadline) {
  // The "teardown" hangs for 30 s after arming 3; the deadline is 200 ms. The bound of 5 s only guards
  // the test against a hung child (a fork and a thread start take milliseconds).
  const auto child = run_child(
      [] {
        return node_main(
            [](ffsim::TeardownDeadline& d) {
              d.arm(3);
              std::this_thread::sleep_for(30s);
              return 0;
            },
            200ms);
      },
      5s);
  ASSERT_TRUE(child.exited);
  EXPECT_EQ(child.code, 3);
  EXPECT_GE(child.elapsed, 200ms);
  EXPECT_LT(child.elapsed, 5s);
}

TEST(TeardownDeadline, TeardownInTimeKeepsTheNodeResult) {
  const auto child = run_child(
      [] {
        return node_main(
            [](ffsim::TeardownDeadline& d) {
              d.arm(3);
              std::this_thread::sleep_for(20ms);
              return 5;  // what main returns, not the armed code
            },
            2000ms);
      },
      5s);
  ASSERT_TRUE(child.exited);
  EXPECT_EQ(child.code, 5);
}

TEST(TeardownDeadline, StepLoopLongerThanTheDeadlineIsNotCut) {
  // Not armed: the deadline does not run while the node is still stepping.
  const auto out = ffsim::run_with_teardown_deadline(
      [](ffsim::TeardownDeadline&) {
        std::this_thread::sleep_for(300ms);
        return 4;
      },
      50ms);
  EXPECT_FALSE(out.overran);
  EXPECT_EQ(out.exit_code, 4);
}

TEST(TeardownDeadline, NodeExceptionIsRethrownOnTheCallingThread) {
  EXPECT_THROW(ffsim::run_with_teardown_deadline(
                   [](ffsim::TeardownDeadline&) -> int { throw std::runtime_error("dds failed"); }, 1000ms),
               std::runtime_error);
}

}  // namespace
