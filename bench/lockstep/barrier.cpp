#include "bench/lockstep/barrier.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

#include <fmt/core.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include "base/exit_codes.hpp"
#include "base/logging.hpp"
#include "base/stop_signals.hpp"
#include "services/bus/endpoint.hpp"
#include "services/bus/error.hpp"
#include "services/bus/ready.hpp"
#include "services/bus/step_buffer.hpp"

namespace ffsim::bench {
namespace {

std::chrono::milliseconds to_ms(double s) { return std::chrono::milliseconds(static_cast<long>(s * 1000)); }

}  // namespace

int run_barrier_world(const BarrierProcessOptions& o) {
  const std::atomic<bool>& stop = ffsim::install_stop_signals();
  const auto timeout = to_ms(o.timeout_s);
  bus::ParticipantOptions po;
  po.domain_id = o.domain;
  po.participant_id = 0;
  po.identity = {bus::ParticipantKind::world, 0};
  bus::Participant participant(po);

  bus::Writer<ffsim::StepStatus> start(participant, bus::topic::step_status);
  std::atomic<std::uint64_t> foreign{0};
  bus::StepBuffer<ffsim::GroundStep> done;
  bus::Reader<ffsim::GroundStep> done_reader(
      participant, bus::topic::ground_step, [&](const ffsim::GroundStep& g, const bus::SampleOrigin& origin) {
        if (bus::spoken_by(origin, bus::ParticipantKind::ground, 0)) {
          done.put(0, g.step(), g);
        } else if (origin.identity && origin.identity->kind == bus::ParticipantKind::spacecraft &&
                   g.ground_session() == origin.identity->id) {
          done.put(origin.identity->id, g.step(), g);
        } else {
          ++foreign;  // only the participant that announced a member speaks for it
        }
      });
  bus::ReadyTracker ready(participant);

  std::vector<bus::MemberKey> expected{{bus::ParticipantKind::ground, 0}};
  std::vector<std::uint32_t> members{0};
  for (std::uint32_t id = 1; id <= o.spacecraft; ++id) {
    expected.push_back({bus::ParticipantKind::spacecraft, id});
    members.push_back(id);
  }
  const int m = static_cast<int>(members.size());
  if (const auto missing = ready.wait_for(expected, timeout); !missing.empty()) {
    std::vector<std::string> names;
    for (const auto& k : missing) names.push_back(bus::describe_member(k));
    throw bus::Timeout(fmt::format("no Ready after {} s from: {}", o.timeout_s, fmt::join(names, ", ")));
  }
  if (start.wait_for_matched(m, timeout) < m) throw bus::Timeout("step_status readers unmatched");
  if (done_reader.wait_for_matched(m, timeout) < m) throw bus::Timeout("ground_step writers unmatched");
  spdlog::info("barrier start members={} steps={}", m, o.steps);

  for (std::uint64_t k = 0; k < o.steps && !stop; ++k) {
    ffsim::StepStatus st;
    st.step(k);
    st.t(static_cast<double>(k));
    st.ground_present(true);
    st.deterministic(true);
    st.final_step(k + 1 == o.steps);
    start.write(st);
    const auto got = done.wait_for_all(members, k, std::chrono::steady_clock::now() + timeout);
    if (!got.missing.empty()) {
      throw bus::Timeout(fmt::format("no GroundStep k={} after {} s from members {}", k, o.timeout_s,
                                     fmt::join(got.missing, ",")));
    }
    done.drop_before(k + 1);
    if (k == 0 || k == o.window_steps) {
      std::printf("{\"barrier_step\":%llu}\n", static_cast<unsigned long long>(k));
      std::fflush(stdout);
    }
  }
  if (!start.wait_for_acknowledgments(timeout))
    spdlog::warn("final step status not acknowledged by every member");
  if (foreign > 0) spdlog::warn("foreign step-done samples rejected count={}", foreign.load());
  return stop ? 1 : 0;
}

int run_barrier_member(const BarrierProcessOptions& o) {
  const std::atomic<bool>& stop = ffsim::install_stop_signals();
  const auto timeout = to_ms(o.timeout_s);
  const bool ground = o.kind == "ground";
  bus::ParticipantOptions po;
  po.domain_id = o.domain;
  po.participant_id = o.participant_id;
  po.identity = {ground ? bus::ParticipantKind::ground : bus::ParticipantKind::spacecraft,
                 ground ? 0u : o.id};
  bus::Participant participant(po);

  bus::StepBuffer<ffsim::StepStatus> starts;
  bus::Reader<ffsim::StepStatus> start_reader(
      participant, bus::topic::step_status,
      [&](const ffsim::StepStatus& st, const bus::SampleOrigin& origin) {
        if (bus::spoken_by(origin, bus::ParticipantKind::world, 0)) starts.put(0, st.step(), st);
      });
  bus::Writer<ffsim::GroundStep> done(participant, bus::topic::ground_step);
  bus::Writer<ffsim::Ready> ready_writer(participant, bus::topic::ready);
  ffsim::Ready r;
  r.kind(ground ? bus::to_wire(bus::ParticipantKind::ground)
                : bus::to_wire(bus::ParticipantKind::spacecraft));
  r.id(ground ? 0u : o.id);
  r.pid(static_cast<std::uint32_t>(::getpid()));
  const auto requirements = bus::all_matched(start_reader, done);
  bus::announce_ready(ready_writer, r, requirements, timeout);

  for (std::uint64_t k = 0; !stop; ++k) {
    const auto st = starts.wait_for(0, k, std::chrono::steady_clock::now() + timeout);
    if (!st) throw bus::Timeout(fmt::format("no StepStatus k={} after {} s", k, o.timeout_s));
    ffsim::GroundStep g;
    g.step(k);
    g.ground_session(ground ? 0u : o.id);
    done.write(g);
    starts.drop_before(k + 1);
    if (st->final_step()) break;
  }
  if (!done.wait_for_acknowledgments(timeout)) spdlog::warn("last step-done not acknowledged by the world");
  return stop ? 1 : 0;
}

Measurement measure_barrier(const std::string& self_exe, const BarrierRun& run) {
  std::vector<Child> children;
  struct Guard {
    std::vector<Child>& c;
    ~Guard() { stop_children(c, std::chrono::seconds(5)); }
  } guard{children};

  const std::string domain = std::to_string(run.domain);
  const std::string timeout = "10";
  auto member = [&](const std::string& name, const std::string& kind, std::uint32_t id, int pid) {
    children.push_back(spawn_child(name,
                                   {self_exe, "--barrier-member", "--kind", kind, "--id", std::to_string(id),
                                    "--participant-id", std::to_string(pid), "--domain", domain,
                                    "--member-timeout-s", timeout, "--log-level", run.log_level},
                                   false, false));
  };
  Measurement m;
  const auto t0 = Clock::now();
  member("ground", "ground", 0, 1);
  m.names.push_back("ground");
  for (std::uint32_t id = 1; id <= run.spacecraft; ++id) {
    member(fmt::format("sc-{}", id), "sc", id, static_cast<int>(1 + id));
    m.names.push_back(fmt::format("sc-{}", id));
  }
  children.push_back(spawn_child(
      "world",
      {self_exe, "--barrier-world", "--barrier-spacecraft", std::to_string(run.spacecraft), "--run-steps",
       std::to_string(run.window_steps + run.tail_steps), "--window-steps", std::to_string(run.window_steps),
       "--domain", domain, "--member-timeout-s", timeout, "--log-level", run.log_level},
      true, false));
  m.names.push_back("world");
  std::vector<pid_t> pids;
  for (const auto& c : children) pids.push_back(c.pid);
  const std::size_t world = children.size() - 1;

  const std::atomic<bool>& interrupted = ffsim::install_stop_signals();
  std::vector<Snapshot> marks;
  const auto deadline = t0 + std::chrono::milliseconds(static_cast<long>(run.timeout_s * 1000));
  while (!reap_exited(children)) {
    for (const auto& line : read_lines(children, std::chrono::milliseconds(20))) {
      if (line.child != world || !line.is_stdout) continue;
      const auto j = nlohmann::json::parse(line.text, nullptr, false);
      if (j.is_object() && j.contains("barrier_step"))
        marks.push_back(take_snapshot(j["barrier_step"].get<std::uint64_t>(), line.at, pids));
    }
    if (interrupted) throw RuntimeError("interrupted");
    if (Clock::now() > deadline) throw RuntimeError(fmt::format("barrier run exceeded {} s", run.timeout_s));
    // The members leave on the world's final step; a world that is gone leaves nothing to wait for.
    if (children[world].reaped && exit_code(children[world]) != 0) break;
  }
  m.total_wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  for (const auto& c : children) {
    if (!c.reaped || exit_code(c) != 0) {
      throw RuntimeError(
          fmt::format("barrier process {} (pid {}) {}", c.name, c.pid,
                      c.reaped ? fmt::format("exited with {}", exit_code(c)) : "did not exit"));
    }
  }
  if (marks.size() < 2) throw RuntimeError("barrier world printed no window marks");
  fill_window(m, marks.front(), marks.back());
  return m;
}

}  // namespace ffsim::bench
