#include "frame_stream.hpp"

#include <gtest/gtest.h>

namespace helmsman::perception_service {
namespace {

using Verdict = FrameStream::Verdict;
constexpr std::int64_t kMs = 1'000'000;

TEST(FrameStream, AListIsTrustedAfterConfirmHitsFramesWithinTheGap) {
  FrameStream s(1.0, 3);
  EXPECT_EQ(s.on_frame("bow", 0), Verdict::kWarmingUp);
  EXPECT_EQ(s.on_frame("bow", 100 * kMs), Verdict::kWarmingUp);
  EXPECT_EQ(s.on_frame("bow", 200 * kMs), Verdict::kTrusted);
  EXPECT_EQ(s.on_frame("bow", 1200 * kMs), Verdict::kTrusted);  // exactly the gap: still steady
}

// The 10 % packet-loss run: camera frames arrived seconds apart, the tracker confirmed
// nothing, and its empty lists let guidance plan to 0.28 m of an unseen box.
TEST(FrameStream, AfterAGapListsAreWithheldUntilTheStreamIsSteadyAgain) {
  FrameStream s(1.0, 3);
  for (int k = 0; k < 5; ++k) s.on_frame("bow", k * 100 * kMs);
  EXPECT_EQ(s.on_frame("bow", 3000 * kMs), Verdict::kAfterGap);
  EXPECT_EQ(s.on_frame("bow", 6000 * kMs), Verdict::kAfterGap);  // starved: every frame alone
  EXPECT_EQ(s.on_frame("bow", 6100 * kMs), Verdict::kAfterGap);
  EXPECT_EQ(s.on_frame("bow", 6200 * kMs), Verdict::kTrusted);
}

TEST(FrameStream, EachCameraIsJudgedOnItsOwnFrames) {
  FrameStream s(1.0, 2);
  s.on_frame("bow", 0);
  EXPECT_EQ(s.on_frame("bow", 100 * kMs), Verdict::kTrusted);
  EXPECT_EQ(s.on_frame("port", 150 * kMs), Verdict::kWarmingUp);
  EXPECT_EQ(s.on_frame("bow", 5000 * kMs), Verdict::kAfterGap);
  EXPECT_EQ(s.on_frame("port", 250 * kMs), Verdict::kTrusted);
}

}  // namespace
}  // namespace helmsman::perception_service
