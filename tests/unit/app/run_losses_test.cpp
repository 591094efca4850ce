// The end-of-run loss check of `ffsim run` (app/run_summary.hpp, issue 15): every step a source should have
// written and the archive lacks is counted per table, with the steps it spans; a dropped spacecraft is expected
// only up to its drop step.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "app/run_summary.hpp"
#include "ground/archive/archive.hpp"

namespace ffsim::cli {
namespace {
namespace fs = std::filesystem;

TEST(StepGaps, CountsEveryMissingStepAndItsSpan) {
  EXPECT_EQ(step_gaps({0, 1, 2, 3}, 4).count, 0);
  const auto g = step_gaps({0, 1, 5, 2, 7, 7}, 10);  // missing 3, 4, 6, 8, 9
  EXPECT_EQ(g.count, 5);
  EXPECT_EQ(g.first, 3);
  EXPECT_EQ(g.last, 9);
  const auto none = step_gaps({}, 3);
  EXPECT_EQ(none.count, 3);
  EXPECT_EQ(none.first, 0);
  EXPECT_EQ(none.last, 2);
  EXPECT_EQ(step_gaps({0, 1, 2, 3, 4}, 3).count, 0) << "steps past the expected count are not a loss";
}

ffsim::Housekeeping hk(std::uint32_t sc, std::uint64_t k) {
  ffsim::Housekeeping h;
  h.sc_id(sc);
  h.step(k);
  return h;
}
ffsim::NavState nav(std::uint32_t sc, std::uint64_t k) {
  ffsim::NavState n;
  n.sc_id(sc);
  n.step(k);
  return n;
}

TEST(FindLosses, NamesTheSourceTheTablesAndTheSteps) {
  const auto dir = fs::temp_directory_path() / ("ffsim_losses_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto path = (dir / "a.db").string();
  {
    ground::Archive a(path);
    for (std::uint64_t k = 0; k < 10; ++k) {
      ffsim::TruthFrame tf;
      tf.step(k);
      for (std::uint32_t sc : {1u, 2u}) {
        ffsim::TruthState t;
        t.sc_id(sc);
        t.step(k);
        tf.spacecraft().push_back(t);
        if (!(sc == 2 && (k == 4 || k == 5))) a.insert(hk(sc, k));  // sc 2 loses housekeeping 4..5
        if (!(sc == 2 && k == 9)) a.insert(nav(sc, k));             // and nav 9
      }
      a.insert(tf);
      ffsim::StepStatus st;
      st.step(k);
      if (k != 7) a.insert(st);  // the world loses step 7
    }
    a.close();
  }
  scenario::Scenario s;
  s.spacecraft.resize(2);
  s.spacecraft[0].sc_id = 1;
  s.spacecraft[1].sc_id = 2;
  const auto losses = find_losses(s, path, 10);
  ASSERT_EQ(losses.size(), 2u);
  EXPECT_EQ(losses[0].source, "sc 2");
  EXPECT_EQ(losses[0].first_step, 4);
  EXPECT_EQ(losses[0].last_step, 9);
  EXPECT_EQ(format_losses(losses),
            "LOST: 2 housekeeping, 1 nav samples of sc 2 (steps 4..9)\n"
            "LOST: 1 step_status samples of world (steps 7..7)\n");
  EXPECT_EQ(last_world_step(path), 9);
  EXPECT_TRUE(find_losses(s, path, 4).empty()) << "steps 0..3 are whole";
  {
    ground::Archive a(path);
    a.insert(ground::ArchiveEvent{4, 4.0, "world", "member_dropped", "sc=2 reason=timeout"});
    a.close();
  }
  const auto after_drop = find_losses(s, path, 7);
  EXPECT_TRUE(after_drop.empty()) << format_losses(after_drop);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ffsim::cli
