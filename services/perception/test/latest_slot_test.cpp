// The frame mailbox keeps only the newest value per camera and says when it overwrote one.
#include "latest_slot.hpp"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

namespace helmsman::perception_service {
namespace {

TEST(PerceptionNodeLatestSlot, KeepsTheNewestAndCountsTheOverwritten) {
  LatestSlot<std::vector<int>> slot;
  EXPECT_EQ(slot.put("bow", {1}), PutResult::kStored);
  EXPECT_EQ(slot.put("bow", {2}), PutResult::kReplaced);  // {1} never taken: dropped
  EXPECT_EQ(slot.put("bow", {3}), PutResult::kReplaced);
  std::vector<int> out;
  ASSERT_TRUE(slot.take(out));
  EXPECT_EQ(out, std::vector<int>{3});
  EXPECT_EQ(slot.put("bow", {4}), PutResult::kStored);  // the slot was empty again
}

TEST(PerceptionNodeLatestSlot, EveryCameraKeepsItsNewestInArrivalOrder) {
  LatestSlot<int> slot;
  EXPECT_EQ(slot.put("bow", 1), PutResult::kStored);
  EXPECT_EQ(slot.put("starboard", 10), PutResult::kStored);  // not a drop of the bow's
  EXPECT_EQ(slot.put("bow", 2), PutResult::kReplaced);
  EXPECT_EQ(slot.put("port", 20), PutResult::kStored);
  int v = 0;
  ASSERT_TRUE(slot.take(v));
  EXPECT_EQ(v, 2);  // the bow's slot filled first
  ASSERT_TRUE(slot.take(v));
  EXPECT_EQ(v, 10);
  ASSERT_TRUE(slot.take(v));
  EXPECT_EQ(v, 20);
}

TEST(PerceptionNodeLatestSlot, RefusesKeysBeyondItsBound) {
  LatestSlot<int> slot(2);
  EXPECT_EQ(slot.put("a", 1), PutResult::kStored);
  EXPECT_EQ(slot.put("b", 2), PutResult::kStored);
  EXPECT_EQ(slot.put("c", 3), PutResult::kRefused);  // a stream of new ids grows nothing
  EXPECT_EQ(slot.put("a", 4), PutResult::kReplaced);
}

TEST(PerceptionNodeLatestSlot, CloseWakesAWaitingTaker) {
  LatestSlot<int> slot;
  bool taken = true;
  std::thread taker([&] {
    int v = 0;
    taken = slot.take(v);
  });
  slot.close();
  taker.join();
  EXPECT_FALSE(taken);
  EXPECT_EQ(slot.put("bow", 1), PutResult::kRefused);  // closed: nothing is stored
}

}  // namespace
}  // namespace helmsman::perception_service
