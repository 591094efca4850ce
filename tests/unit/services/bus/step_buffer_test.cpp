// services/bus/step_buffer: samples keyed by (id, step), bounded waits (DESIGN §4: correctness from step
// stamps, never from arrival order).
#include "services/bus/step_buffer.hpp"

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

using namespace std::chrono_literals;
using Buffer = ffsim::bus::StepBuffer<int>;

TEST(StepBuffer, ArrivalOrderDoesNotMatter) {
  Buffer b;
  b.put(2, 5, 25);
  b.put(1, 6, 16);
  b.put(1, 5, 15);
  const std::uint32_t ids[] = {1, 2};
  const auto got = b.wait_for_all(ids, 5, Buffer::Clock::now());
  ASSERT_TRUE(got.missing.empty());
  ASSERT_EQ(got.samples.size(), 2u);
  EXPECT_EQ(got.samples[0], (std::pair<std::uint32_t, int>{1, 15}));
  EXPECT_EQ(got.samples[1], (std::pair<std::uint32_t, int>{2, 25}));
}

TEST(StepBuffer, BoundedWaitReportsMissingIds) {
  Buffer b;
  b.put(1, 3, 13);
  const std::uint32_t ids[] = {1, 2, 3};
  const auto t0 = Buffer::Clock::now();
  const auto got = b.wait_for_all(ids, 3, t0 + 50ms);
  EXPECT_GE(Buffer::Clock::now() - t0, 50ms);
  EXPECT_EQ(got.missing, (std::vector<std::uint32_t>{2, 3}));
  EXPECT_FALSE(b.wait_for(2, 3, Buffer::Clock::now() + 10ms).has_value());
}

TEST(StepBuffer, WaiterWakesWhenSampleArrives) {
  Buffer b;
  std::thread producer([&] {
    std::this_thread::sleep_for(20ms);
    b.put(7, 1, 71);
  });
  const auto got = b.wait_for(7, 1, Buffer::Clock::now() + 5s);
  producer.join();
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(*got, 71);
}

TEST(StepBuffer, GiveUpStopsWaitingForADroppedId) {
  Buffer b;
  std::atomic<bool> dropped{false};
  std::thread dropper([&] {
    std::this_thread::sleep_for(20ms);
    dropped = true;
    b.wake();
  });
  const std::uint32_t ids[] = {4};
  const auto t0 = Buffer::Clock::now();
  const auto got = b.wait_for_all(ids, 0, t0 + 10s, [&](std::uint32_t) { return dropped.load(); });
  dropper.join();
  EXPECT_LT(Buffer::Clock::now() - t0, 5s);
  EXPECT_EQ(got.missing, (std::vector<std::uint32_t>{4}));
}

TEST(StepBuffer, DropBeforeForgetsAndRefusesLateSamples) {
  Buffer b;
  b.put(1, 1, 11);
  b.put(1, 2, 12);
  b.drop_before(2);
  EXPECT_FALSE(b.try_get(1, 1).has_value());
  EXPECT_EQ(b.try_get(1, 2).value_or(0), 12);
  b.put(1, 1, 99);  // late sample of a finished step
  EXPECT_FALSE(b.try_get(1, 1).has_value());
  b.put(1, 2, 22);  // a repeat replaces
  EXPECT_EQ(b.try_get(1, 2).value_or(0), 22);
  EXPECT_EQ(b.size(), 1u);
}
