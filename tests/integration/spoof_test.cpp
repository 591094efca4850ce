// Spoofing and bad values on the formation topics (issue 5, Done when): while a demo run goes on, two rogue
// participants join and publish NavState (estimates and range links) for spacecraft that exist — one
// announcing itself as sc 2 (an impostor: sc 2 is taken), one as a tool — with NaN and 1 km-off values. A
// spacecraft accepts lockstep samples only from the participant that announced that sc_id first
// (services/bus/participant.cpp, spoken_by()), counts the rest as foreign-rejected, and its estimate does not
// move: the run's navigation, range, truth and manoeuvre tables are bit-identical to a run without rogues
// (same seed).

#include <sys/wait.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <thread>

#include <gtest/gtest.h>

#include "ground/archive/archive.hpp"
#include "services/bus/endpoint.hpp"
#include "services/bus/participant.hpp"
#include "services/bus/topics.hpp"
#include "tests/support/test_run.hpp"

#pragma GCC diagnostic ignored "-Wrestrict"  // GCC bug 105329 on std::string concatenation at -O2

namespace fs = std::filesystem;
using ffsim::ground::Archive;
namespace bus = ffsim::bus;

namespace {
const std::string kSource = ffsim::test::source_dir();
const std::string kBinary = ffsim::test::binary_dir();
const std::string kQos = ffsim::test::test_qos_file();
constexpr std::uint32_t kDomain = 57;

struct Tmp {
  ffsim::test::TempDir temp{"ffsim-spoof-test"};
  const fs::path& dir = temp.path();
};

int run_demo(const fs::path& tmp, const std::string& archive) {
  const std::string cmd = kBinary + "/bin/ffsim run " + kSource +
                          "/scenarios/demo.yaml --set duration_s=300 --realtime 60 --domain " +
                          std::to_string(kDomain) + " --runs-dir " + (tmp / "runs").string() + " --archive " +
                          archive + (kQos.empty() ? "" : " --qos " + kQos) + " > " +
                          (tmp / "out.txt").string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The launcher's output of the last run, for a failure message.
std::string run_output(const fs::path& tmp) {
  std::ifstream in(tmp / "out.txt");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// A rogue participant: follows the world's StepStatus and publishes, for the next steps, a NavState about
// `victim` with 1 km-off and NaN values in its estimates, its GNSS fix and its range links.
class Rogue {
 public:
  Rogue(bus::PeerIdentity who, int participant_id, std::uint32_t victim)
      : participant_({kDomain, participant_id, std::move(who), false, kQos}),
        nav_(participant_, bus::topic::nav, bus::EndpointOptions::for_spacecraft(victim)),
        status_(participant_, bus::topic::step_status,
                [this](const ffsim::StepStatus& s, const bus::SampleOrigin&) { step_ = s.step(); }),
        victim_(victim) {}

  void publish_ahead() {
    const std::uint64_t k = step_.load();
    for (std::uint64_t s = k; s < k + 3; ++s) {
      const bool nan = (s % 2) == 0;
      const double bad = nan ? std::numeric_limits<double>::quiet_NaN() : 1000.0;
      ffsim::NavState n;
      n.sc_id(victim_);
      n.step(s);
      n.t(static_cast<double>(s));
      n.abs_valid(true);
      n.abs_pos_eci_m({6.878e6 + bad, bad, bad});
      n.abs_vel_eci_mps({0.0, 7612.0, 0.0});
      n.raw_gnss().valid(true);
      n.raw_gnss().t(static_cast<double>(s));
      n.raw_gnss().pos_eci_m({6.878e6 + bad, bad, bad});
      n.rel_valid(true);
      n.chief_id(1);
      n.rel_pos_lvlh_m({bad, bad, bad});
      for (std::uint32_t to : {1u, 3u, 4u}) {
        ffsim::RangeLink l;
        l.to_id(to);
        l.valid(true);
        l.range_m(nan ? bad : 500.0 + bad);
        l.range_rate_mps(nan ? bad : 10.0);
        n.links().push_back(l);
      }
      nav_.write(n);
      ++written_;
    }
  }
  std::uint64_t written() const { return written_; }

 private:
  bus::Participant participant_;
  bus::Writer<ffsim::NavState> nav_;
  bus::Reader<ffsim::StepStatus> status_;
  std::uint32_t victim_;
  std::atomic<std::uint64_t> step_{0};
  std::uint64_t written_ = 0;
};
}  // namespace

TEST(Spoof, RoguesAreRejectedAndTheEstimatesDoNotMove) {
  Tmp tmp;
  const auto clean = (tmp.dir / "clean.db").string();
  ASSERT_EQ(run_demo(tmp.dir, clean), 0) << run_output(tmp.dir);

  const auto spoofed = (tmp.dir / "spoofed.db").string();
  std::atomic<bool> done{false};
  int code = -1;
  std::thread run([&] {
    code = run_demo(tmp.dir, spoofed);
    done = true;
  });
  std::uint64_t written = 0;
  {
    // The rogues join a formation in flight (after step 5): identities are first come, first served
    // (participant.cpp), so the real spacecraft hold theirs by then.
    std::atomic<std::uint64_t> step{0};
    bus::Participant watcher({kDomain, 112, {bus::ParticipantKind::tool, 112}, false, kQos});
    bus::Reader<ffsim::StepStatus> status(
        watcher, bus::topic::step_status,
        [&](const ffsim::StepStatus& s, const bus::SampleOrigin&) { step = s.step(); });
    while (!done && step < 5) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    Rogue impostor({bus::ParticipantKind::spacecraft, 2}, 110,
                   2);                                      // claims sc 2, which the real sc 2 already holds
    Rogue tool({bus::ParticipantKind::tool, 111}, 111, 3);  // a tool writing samples about sc 3
    while (!done) {
      impostor.publish_ahead();
      tool.publish_ahead();
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    written = impostor.written() + tool.written();
  }
  run.join();
  ASSERT_EQ(code, 0) << run_output(tmp.dir);
  EXPECT_GT(written, 300u);

  const Archive a(clean, {Archive::Mode::read_only});
  const Archive b(spoofed, {Archive::Mode::read_only});
  const auto da = a.digest_all();
  const auto db = b.digest_all();
  for (const char* table : {"nav_state", "range_measurement", "truth_state", "maneuver", "step_status"}) {
    ASSERT_TRUE(da.contains(table)) << table;
    EXPECT_EQ(da.at(table), db.at(table)) << table << ": a rogue sample moved something";
  }
  // Every spacecraft that listens to sc 2 and sc 3 counted the rogues' samples as foreign.
  for (int id : {1, 2, 3, 4}) {
    const auto r =
        b.query("SELECT foreign_rejected_count FROM housekeeping WHERE sc_id = " + std::to_string(id) +
                    " ORDER BY step DESC",
                1);
    ASSERT_FALSE(r.rows.empty());
    EXPECT_GT(std::stoll(r.rows[0][0]), 0) << "sc " << id;
    const auto c =
        a.query("SELECT MAX(foreign_rejected_count) FROM housekeeping WHERE sc_id = " + std::to_string(id));
    EXPECT_EQ(c.rows[0][0], "0") << "sc " << id << " without rogues";
  }
}
