// bus::Recorder (issue 15 item 1): it never forgets an unarchived sample by itself; full() says when the bound
// is reached; only forget_unarchived() drops, and it counts. And the world's back-pressure arithmetic
// (services/bus/backpressure.hpp).
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "services/bus/backpressure.hpp"
#include "services/bus/recorder.hpp"

namespace ffsim::bus {
namespace {

TEST(Recorder, NeverDropsPastItsBoundAndSaysFull) {
  Recorder<int> r(10);
  for (std::uint64_t k = 0; k < 25; ++k) {
    EXPECT_EQ(r.full(k), k >= 10) << k;  // before keeping step k: steps 0..k−1 kept, k would be the 11th
    r.keep(static_cast<int>(k), k);
  }
  EXPECT_EQ(r.size(), 25u) << "nothing forgotten although the bound is 10 steps";
  EXPECT_EQ(r.backlog_steps(25), 25u);
  EXPECT_EQ(r.lost().count, 0u);
  std::vector<int> replayed;
  r.start_replay();
  while (r.replaying()) r.replay_some(4, [&](const int& x) { replayed.push_back(x); });
  ASSERT_EQ(replayed.size(), 25u);
  EXPECT_EQ(replayed.front(), 0);
  EXPECT_EQ(replayed.back(), 24);
}

TEST(Recorder, TheWatermarkTrimsAndClearsFull) {
  Recorder<int> r(10);
  for (std::uint64_t k = 0; k < 10; ++k) r.keep(0, k);
  EXPECT_TRUE(r.full(10));
  r.committed(4);
  EXPECT_EQ(r.size(), 5u);
  EXPECT_EQ(r.backlog_steps(10), 5u);
  EXPECT_FALSE(r.full(10));
  EXPECT_EQ(r.unarchived().first_step, 5u);
  EXPECT_EQ(r.unarchived().last_step, 9u);
  r.committed(9);
  EXPECT_EQ(r.size(), 0u);
  EXPECT_EQ(r.backlog_steps(10), 0u);
}

TEST(Recorder, ForgettingCountsTheLoss) {
  Recorder<int> r(100);
  for (std::uint64_t k = 3; k < 8; ++k) r.keep(0, k);
  const auto first = r.forget_unarchived();
  EXPECT_EQ(first.count, 5u);
  EXPECT_EQ(first.first_step, 3u);
  EXPECT_EQ(first.last_step, 7u);
  EXPECT_EQ(r.size(), 0u);
  for (std::uint64_t k = 20; k < 22; ++k) r.keep(0, k);
  r.forget_unarchived();
  EXPECT_EQ(r.lost().count, 7u);
  EXPECT_EQ(r.lost().first_step, 3u);
  EXPECT_EQ(r.lost().last_step, 21u);
  EXPECT_FALSE(r.replaying());
}

TEST(Backpressure, BacklogIsStepsWrittenPastTheWatermark) {
  EXPECT_EQ(backlog_steps(0, kNothingCommitted), 0u);
  EXPECT_EQ(backlog_steps(50, kNothingCommitted), 50u);  // steps 0..49, none committed
  EXPECT_EQ(backlog_steps(50, 49), 0u);
  EXPECT_EQ(backlog_steps(50, 9), 40u);
  EXPECT_EQ(backlog_steps(50, 80), 0u);  // a watermark ahead (a replayed ground) is no backlog
}

TEST(Backpressure, TheFirstFullSourceNamesItsBacklog) {
  WatermarkBoard b;
  const std::vector<std::uint32_t> sources{0xFFFFFFFFu, 1, 2};
  b.put(0xFFFFFFFFu, 995);
  b.put(1, 990);
  EXPECT_FALSE(b.first_full(sources, 1000, 3600)) << "sc 2 has no watermark yet: 1000 steps < 3600";
  const auto full = b.first_full(sources, 3600, 3600);
  ASSERT_TRUE(full);
  EXPECT_EQ(full->source, 2u);
  EXPECT_EQ(full->backlog_steps, 3600u);
  EXPECT_EQ(full->committed_step, kNothingCommitted);
  b.put(2, 100);
  EXPECT_FALSE(b.first_full(sources, 3600, 3600));
  EXPECT_EQ(b.first_full(sources, 3701, 3600)->source, 2u);
  b.put(2, 3000);
  EXPECT_EQ(b.first_full(sources, 4591, 3600)->source, 1u);  // 4591 − 990 − 1 = 3600
}

}  // namespace
}  // namespace ffsim::bus
