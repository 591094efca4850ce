// libFuzzer target: the ground's sample handlers (ground/node/intake.hpp) on arbitrary samples
// (tests/fuzz/sample_input.hpp: CDR bytes through fastddsgen's decoder, or fields picked directly), driving
// the archive thread of run_ground (ground_node.cpp) over a real SQLite archive (in memory) and a GroundCore
// of scenarios/demo.yaml: the readers' callbacks fill Receipts, the loop drains the Inbox into the Ledger
// (archive rows, decision snapshot), decides on a complete decision step and archives the decisions, commits
// by the recorder's period. Whatever a sample holds, the ground archives it or rejects it (counted); it
// never crashes, and the archive stays intact (PRAGMA integrity_check).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "ground/archive/archive.hpp"
#include "ground/core/ground_core.hpp"
#include "ground/node/intake.hpp"
#include "ground/node/wire.hpp"
#include "tests/fuzz/demo_run.hpp"
#include "tests/fuzz/sample_input.hpp"

namespace {
using namespace ffsim;

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz_ground_intake: %s\n", what.c_str());
  std::abort();
}

// A fresh archive file per input, in a directory of this process's (SQLite's WAL needs a file, not :memory:).
std::filesystem::path& archive_dir() {
  static std::filesystem::path dir;
  return dir;
}
std::string archive_path() {
  auto& dir = archive_dir();
  if (dir.empty()) {
    std::string tmpl = (std::filesystem::temp_directory_path() / "fuzz_ground_intake.XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) fail("mkdtemp");
    dir = tmpl;
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(archive_dir(), ec);
    });
  }
  const auto file = dir / "archive.sqlite";
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(file.string() + suffix);
  return file.string();
}

// deliver() of ground_node.cpp without the writers: what the ground archives of its decisions.
void archive_decisions(const ground::Decisions& d, ground::Archive& archive) {
  for (const auto& c : d.chief) archive.insert(ground::to_wire(c));
  for (const auto& g : d.guidance) archive.insert(ground::to_wire(g));
  for (const auto& c : d.commands) archive.insert_command(ground::to_wire(c), c.issued_step);
  for (const auto& e : d.events) archive.insert(ground::to_archive(e));
  for (const auto& a : d.answers) (void)ground::to_wire(a);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& demo = fuzz::demo_run();
  const auto& s = demo.s;
  const std::uint32_t max_id = demo.ids.back();
  const std::uint64_t steps = s.steps();
  const std::string path = archive_path();
  ground::Archive archive(path);
  auto created = ground::GroundCore::create(s);
  if (!created) fail(created.error().message);
  ground::GroundCore& core = *created;
  ground::Receipts rx;
  rx.limits = ground::IntakeLimits::of(s);
  for (const auto& sc : s.spacecraft) rx.live.push_back(sc.sc_id);
  archive_decisions(core.initial(), archive);
  archive.commit();
  ground::GroundRunSummary summary;
  ground::Ledger ledger(s, archive, summary, rx.live_ids());
  const std::uint64_t period = s.ground.decision_period_steps;
  std::uint64_t next_decision = 0;
  if (period > 0) rx.decision_due = next_decision;
  std::uint64_t last_commit_step = 0;

  const auto on_hk = ground::on_telemetry<ffsim::Housekeeping>(rx, &ground::Receipts::hk_seen);
  const auto on_nav = ground::on_telemetry<ffsim::NavState>(rx, &ground::Receipts::nav_seen);
  const auto on_maneuver = ground::from_spacecraft<ffsim::ManeuverReport>(rx);
  const auto on_truth = ground::from_world<ffsim::TruthFrame>(rx);
  const auto on_status = ground::on_status(rx);
  const auto on_ack = ground::from_spacecraft<ffsim::CommandAck>(rx);
  const auto on_playback_hk = ground::from_spacecraft<ffsim::Housekeeping>(rx);
  const auto on_playback_nav = ground::from_spacecraft<ffsim::NavState>(rx);
  const auto on_playback_maneuver = ground::from_spacecraft<ffsim::ManeuverReport>(rx);
  const auto on_playback_truth = ground::from_world<ffsim::TruthFrame>(rx);
  const auto on_playback_status = ground::from_world<ffsim::StepStatus>(rx);
  const auto on_request = ground::on_request(rx);
  const bus::PeerIdentity world{bus::ParticipantKind::world, 0};
  const auto sc = [](std::uint32_t id) { return bus::PeerIdentity{bus::ParticipantKind::spacecraft, id}; };

  std::uint64_t k = 0;  // the step the formation is at, as the samples' templates say
  fuzz::Records records(data, size);
  while (const auto r = records.next()) {
    const std::uint64_t kt = k % fuzz::DemoRun::kSteps;
    const std::uint32_t id = demo.ids[r->origin % demo.ids.size()];
    const bool playback = (r->selector & 0x40) != 0;
    switch ((r->selector & 0x3f) % 9) {
      case 0: {
        ffsim::Housekeeping t = demo.hks[kt].at(id);
        t.step(k);
        if (const auto x = fuzz::sample_of(*r, t, max_id, steps))
          playback ? on_playback_hk(*x, fuzz::origin_of(*r, sc(x->sc_id())))
                   : on_hk(*x, fuzz::origin_of(*r, sc(x->sc_id())));
        break;
      }
      case 1: {
        ffsim::NavState t = demo.navs[kt].at(id);
        t.step(k);
        if (const auto x = fuzz::sample_of(*r, t, max_id, steps))
          playback ? on_playback_nav(*x, fuzz::origin_of(*r, sc(x->sc_id())))
                   : on_nav(*x, fuzz::origin_of(*r, sc(x->sc_id())));
        break;
      }
      case 2: {
        ffsim::ManeuverReport t = demo.maneuver;
        t.step(k);
        if (const auto x = fuzz::sample_of(*r, t, max_id, steps))
          playback ? on_playback_maneuver(*x, fuzz::origin_of(*r, sc(x->sc_id())))
                   : on_maneuver(*x, fuzz::origin_of(*r, sc(x->sc_id())));
        break;
      }
      case 3: {
        ffsim::TruthFrame t = demo.truths[kt];
        t.step(k);
        if (const auto x = fuzz::sample_of(*r, t, max_id, steps))
          playback ? on_playback_truth(*x, fuzz::origin_of(*r, world))
                   : on_truth(*x, fuzz::origin_of(*r, world));
        break;
      }
      case 4: {
        ffsim::StepStatus t = demo.statuses[kt];
        t.step(k);
        if (r->origin & 1) {  // a member dropped
          ffsim::DroppedMember dm;
          dm.kind(bus::to_wire(bus::ParticipantKind::spacecraft));
          dm.id(id);
          dm.step(k);
          dm.reason(static_cast<std::uint8_t>(r->origin % 6));
          t.dropped().push_back(dm);
        }
        t.final_step((r->origin & 0x0e) == 0x0e);
        if (const auto x = fuzz::sample_of(*r, t, max_id, steps))
          playback ? on_playback_status(*x, fuzz::origin_of(*r, world))
                   : on_status(*x, fuzz::origin_of(*r, world));
        break;
      }
      case 5: {
        ffsim::CommandAck t = demo.ack;
        t.sc_id(id);
        t.step(k);
        if (const auto x = fuzz::sample_of(*r, t, max_id, steps))
          on_ack(*x, fuzz::origin_of(*r, sc(x->sc_id())));
        break;
      }
      case 6: {
        ffsim::OperatorRequest t;
        t.console_id(1);
        t.request_id(r->origin);
        static const char* const kLines[] = {"status", "mode 2 safe", "chief 3", "mode 4 keep", "rho 600"};
        t.text(kLines[r->origin % 5]);
        if (const auto x = fuzz::sample_of(*r, t, max_id, steps))
          on_request(*x, fuzz::origin_of(*r, {bus::ParticipantKind::console, x->console_id()}));
        break;
      }
      case 7:  // the formation moves on a step (the templates' stamps)
        ++k;
        break;
      default: {  // one pass of run_ground's loop
        for (const auto& sample : rx.inbox.take(std::chrono::milliseconds(0))) ledger.take(sample);
        if (period > 0 && rx.step_complete(next_decision)) {
          const auto requests = rx.take_requests();
          const ground::Decisions d = core.decide(ledger.snapshot(next_decision, rx), requests);
          archive_decisions(d, archive);
          next_decision += period;
          rx.decision_due = next_decision;
          rx.forget_before(next_decision - period);
        }
        if (summary.last_step >= last_commit_step + s.recorder.commit_period_steps) {
          (void)archive.commit();
          last_commit_step = summary.last_step;
        }
        break;
      }
    }
  }
  for (const auto& sample : rx.inbox.take(std::chrono::milliseconds(0))) ledger.take(sample);
  (void)archive.commit();
  if (const auto check = archive.integrity_check(); check != "ok") fail("archive integrity_check: " + check);
  return 0;
}
