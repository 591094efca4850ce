// ground/policy/watermark: the per-source committed step of DESIGN §6 (issue 6 item 4).
#include "ground/archive/watermark.hpp"

#include <gtest/gtest.h>

#include "ground.h"

namespace ffsim::ground {
namespace {

TEST(WatermarkTracker, SpacecraftStepNeedsEveryPart) {
  WatermarkTracker w;
  w.mark_spacecraft(2, 0, part::housekeeping);
  EXPECT_TRUE(w.advance().empty());
  EXPECT_FALSE(w.committed_step(2));
  w.mark_spacecraft(2, 0, part::nav);
  EXPECT_EQ(w.advance(), (std::vector<Watermark>{{2, 0}}));
  EXPECT_EQ(w.committed_step(2), 0u);
}

TEST(WatermarkTracker, GapHoldsTheWatermarkUntilFilled) {
  WatermarkTracker w;
  for (std::uint64_t k : {0, 1, 2, 4, 5}) w.mark_spacecraft(3, k, part::all_spacecraft);
  w.advance();
  EXPECT_EQ(w.committed_step(3), 2u);  // step 3 missing
  w.mark_spacecraft(3, 3, part::all_spacecraft);
  EXPECT_EQ(w.advance(), (std::vector<Watermark>{{3, 5}}));
  EXPECT_TRUE(w.advance().empty());  // nothing moved
}

TEST(WatermarkTracker, WorldStepNeedsStatusAndTruthOfEveryLiveSpacecraft) {
  WatermarkTracker w;
  w.mark_world_truth(0, 2);
  w.mark_world_status(0, {2, 3});
  w.advance();
  EXPECT_FALSE(w.committed_step(WORLD_SOURCE_ID));
  w.mark_world_truth(0, 3);
  w.mark_world_status(1, {2});  // 3 dropped at step 1
  w.mark_world_truth(1, 2);
  w.advance();
  EXPECT_EQ(w.committed_step(WORLD_SOURCE_ID), 1u);
}

TEST(WatermarkTracker, RestoredWatermarkResumesAndIgnoresOldSteps) {
  WatermarkTracker w;
  w.restore(2, 9);
  w.mark_spacecraft(2, 4, part::all_spacecraft);  // a replayed old step
  w.mark_spacecraft(2, 10, part::all_spacecraft);
  w.advance();
  EXPECT_EQ(w.committed_step(2), 10u);
  EXPECT_EQ(w.all(), (std::vector<Watermark>{{2, 10}}));
}

}  // namespace
}  // namespace ffsim::ground
