#include "schedule.hpp"

#include <gtest/gtest.h>

namespace helmsman::replay {
namespace {

constexpr std::uint64_t kS = 1'000'000'000ull;

TEST(ReplaySchedule, KeepsTheRecordedSpacingScaledByTheRate) {
  ReplayOptions o;
  o.rate = 2.0;
  Schedule s(o);
  EXPECT_EQ(s.due_ns("a", 100 * kS), 0);
  EXPECT_EQ(s.due_ns("a", 101 * kS), 500'000'000);
  EXPECT_EQ(s.due_ns("b", 104 * kS), 2'000'000'000);
}

TEST(ReplaySchedule, SkipsTheStartAndTheTopicsNotAskedFor) {
  ReplayOptions o;
  o.start_s = 3.0;
  o.topics = {"helmsman/vessel_state"};
  Schedule s(o);
  EXPECT_FALSE(s.due_ns("helmsman/vessel_state", 10 * kS));  // fixes the start, too early
  EXPECT_FALSE(s.due_ns("helmsman/trajectory", 14 * kS));    // not asked for
  EXPECT_EQ(s.due_ns("helmsman/vessel_state", 13 * kS), 0);  // first one replayed
  EXPECT_EQ(s.due_ns("helmsman/vessel_state", 15 * kS), 2 * static_cast<std::int64_t>(kS));
  EXPECT_TRUE(s.wanted("helmsman/vessel_state"));
  EXPECT_FALSE(s.wanted("helmsman/mission"));
}

TEST(ReplaySchedule, AStampBeforeTheFirstIsSentAtOnce) {
  Schedule s(ReplayOptions{});
  EXPECT_EQ(s.due_ns("a", 50 * kS), 0);
  EXPECT_EQ(s.due_ns("a", 49 * kS), 0);
}

}  // namespace
}  // namespace helmsman::replay
