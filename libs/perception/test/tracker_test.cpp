#include "helmsman/perception/tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "helmsman/perception/assignment.hpp"

namespace helmsman::perception {
namespace {

constexpr std::int64_t kPeriodNs = 33'333'333;  // 30 Hz

TrackMeasurement at(double x, double y, double sigma = 0.05) {
  TrackMeasurement m;
  m.position_ne_m = {x, y};
  m.covariance_m2 = Eigen::Matrix2d::Identity() * sigma * sigma;
  m.vessel_class = VesselClass::kTugboat;
  m.length_m = 1.0;
  return m;
}

TEST(Assignment, FindsTheMinimumCostMatching) {
  Eigen::MatrixXd c(3, 3);
  c << 4, 1, 3,  //
      2, 0, 5,   //
      3, 2, 2;
  EXPECT_EQ(solve_assignment(c, 100), (std::vector<int>{1, 0, 2}));
}

TEST(Assignment, RespectsForbiddenPairsAndRectangularShapes) {
  Eigen::MatrixXd c(2, 3);
  c << 1, 50, 50,  //
      50, 50, 2;
  EXPECT_EQ(solve_assignment(c, 10), (std::vector<int>{0, 2}));
  Eigen::MatrixXd d(3, 1);
  d << 50, 3, 1;
  EXPECT_EQ(solve_assignment(d, 10), (std::vector<int>{-1, -1, 0}));
}

TEST(Tracker, FollowsAConstantVelocityTargetWithTheRightVelocityAndOneId) {
  MultiObjectTracker tracker;
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.05);
  const Eigen::Vector2d v(0.3, -0.2);
  std::uint32_t id = 0;
  for (int k = 0; k < 150; ++k) {
    const Eigen::Vector2d p = Eigen::Vector2d(4.0, 1.0) + v * (k * 1.0 / 30);
    tracker.update(k * kPeriodNs, {at(p.x() + noise(rng), p.y() + noise(rng))});
    ASSERT_EQ(tracker.tracks().size(), 1u);
    if (k == 0) id = tracker.tracks()[0].id;
    EXPECT_EQ(tracker.tracks()[0].id, id);
  }
  const Track& t = tracker.tracks()[0];
  EXPECT_TRUE(t.confirmed);
  EXPECT_NEAR(t.state(2), v.x(), 0.05);
  EXPECT_NEAR(t.state(3), v.y(), 0.05);
  EXPECT_LT(t.covariance(2, 2), 0.01);  // velocity sigma under 0.1 m/s
  EXPECT_GT(t.covariance(2, 2), 0.0);
}

TEST(Tracker, CrossingTargetsKeepTheirIds) {
  MultiObjectTracker tracker;
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.03);
  // A goes north-east, B goes north-west; they meet at (5, 0) after 5 s.
  const auto a = [](double t) { return Eigen::Vector2d(2.5 + 0.5 * t, -2.5 + 0.5 * t); };
  const auto b = [](double t) { return Eigen::Vector2d(2.5 + 0.5 * t, 2.5 - 0.5 * t); };
  std::uint32_t id_a = 0, id_b = 0;
  for (int k = 0; k < 300; ++k) {
    const double t = k / 30.0;
    std::vector<TrackMeasurement> ms = {at(a(t).x() + noise(rng), a(t).y() + noise(rng)),
                                        at(b(t).x() + noise(rng), b(t).y() + noise(rng))};
    if (k % 2) std::swap(ms[0], ms[1]);  // the detector's order means nothing
    tracker.update(k * kPeriodNs, ms);
    ASSERT_EQ(tracker.tracks().size(), 2u) << k;
    const auto& tr = tracker.tracks();
    const auto id_near = [&](const Eigen::Vector2d& p) {
      return (tr[0].state.head<2>() - p).norm() < (tr[1].state.head<2>() - p).norm() ? tr[0].id
                                                                                     : tr[1].id;
    };
    if (k == 0) {
      id_a = id_near(a(t));
      id_b = id_near(b(t));
      ASSERT_NE(id_a, id_b);
    } else if (std::abs(t - 5.0) > 0.3) {  // right at the crossing "nearest" means nothing
      EXPECT_EQ(id_near(a(t)), id_a) << "t = " << t;
      EXPECT_EQ(id_near(b(t)), id_b) << "t = " << t;
    }
  }
}

TEST(Tracker, ConfirmsAfterHitsAndDropsLostTracks) {
  MultiObjectTracker tracker;
  tracker.update(0, {at(3, 0)});
  EXPECT_FALSE(tracker.tracks()[0].confirmed);
  tracker.update(kPeriodNs, {at(3, 0)});
  tracker.update(2 * kPeriodNs, {at(3, 0)});
  EXPECT_TRUE(tracker.tracks()[0].confirmed);
  EXPECT_EQ(tracker.confirmed_tracks().size(), 1u);
  // A lone false alarm is dropped after one miss; the confirmed track coasts for 1 s.
  tracker.update(3 * kPeriodNs, {at(3, 0), at(8, 4)});
  ASSERT_EQ(tracker.tracks().size(), 2u);
  tracker.update(4 * kPeriodNs, {});
  tracker.update(5 * kPeriodNs, {});
  ASSERT_EQ(tracker.tracks().size(), 1u);
  tracker.update(2 * kPeriodNs + 1'100'000'000, {});
  EXPECT_TRUE(tracker.tracks().empty());
  // Ids are never reused.
  tracker.update(3'000'000'000, {at(1, 1)});
  EXPECT_EQ(tracker.tracks()[0].id, 3u);
}

TEST(Tracker, CourseResolvesAnUnsureBowStern) {
  MultiObjectTracker tracker;
  for (int k = 0; k < 60; ++k) {
    TrackMeasurement m = at(2.0 + 0.01 * k, 0.0);
    // Moving north, but the hull shape keeps (unsurely) saying south.
    m.heading_rad = 3.1;
    m.flip_margin = 0.5;
    tracker.update(k * kPeriodNs, {m});
  }
  EXPECT_LT(std::abs(tracker.tracks()[0].heading_rad), 0.1);
}

MultiObjectTracker confirmed_at(double x, double y, int hits = 25) {
  MultiObjectTracker tracker;
  for (int i = 0; i < hits; ++i) tracker.update(i * kPeriodNs, {at(x, y)});
  return tracker;
}

TEST(Tracker, AFragmentOfAKnownVesselStartsNoTrack) {
  MultiObjectTracker tracker = confirmed_at(3, 0);  // 1 m long, heading north
  TrackMeasurement part = at(3.45, 0.1);            // its bow, seen up close
  part.length_m = 0.1;
  tracker.update(25 * kPeriodNs, {at(3, 0), part});
  tracker.update(26 * kPeriodNs, {at(3, 0), part});
  EXPECT_EQ(tracker.tracks().size(), 1u);
  tracker.update(27 * kPeriodNs, {at(3, 0), at(6, 0)});  // a vessel beyond it does start one
  EXPECT_EQ(tracker.tracks().size(), 2u);
}

// The paper run's ghost: a second estimate of a moored box, turned 60 degrees, its centre
// beside the hull but its footprint across it, started a track that blocked the goal.
TEST(Tracker, AMisturnedEstimateAcrossAKnownVesselStartsNoTrack) {
  MultiObjectTracker tracker = confirmed_at(3, 0);  // 1 m long, heading north
  TrackMeasurement ghost = at(3.2, 0.75);           // centre 0.75 m abeam, outside the pad
  ghost.heading_rad = 1.05;
  ghost.length_m = 1.5;
  ghost.beam_m = 0.3;
  for (int k = 25; k < 30; ++k) tracker.update(k * kPeriodNs, {at(3, 0), ghost});
  EXPECT_EQ(tracker.tracks().size(), 1u);
  TrackMeasurement beside = ghost;  // the same box 1.5 m abeam: a vessel alongside
  beside.position_ne_m = {3.0, 1.5};
  beside.heading_rad = 0.0;
  for (int k = 30; k < 35; ++k) tracker.update(k * kPeriodNs, {at(3, 0), beside});
  EXPECT_EQ(tracker.tracks().size(), 2u);
}

TEST(Tracker, AFragmentOutOfViewIsNotRemembered) {
  MultiObjectTracker tracker = confirmed_at(3, 0, 5);  // confirmed, not established
  ASSERT_EQ(tracker.confirmed_tracks().size(), 1u);
  const auto nowhere = [](const Eigen::Vector2d&) { return false; };
  tracker.update(2'000'000'000LL, {}, nowhere);
  EXPECT_TRUE(tracker.tracks().empty());
}

TEST(Tracker, AMooredVesselOutOfViewIsHeldNotDropped) {
  MultiObjectTracker tracker = confirmed_at(3, 0);
  const Eigen::Vector2d seen = tracker.tracks()[0].state.head<2>();
  const auto nowhere = [](const Eigen::Vector2d&) { return false; };
  // 60 s unseen (the ship passed it): still there, where it was, not spread out.
  for (int s = 1; s <= 60; ++s) tracker.update(s * 1'000'000'000LL, {}, nowhere);
  ASSERT_EQ(tracker.confirmed_tracks().size(), 1u);
  EXPECT_LT((tracker.tracks()[0].state.head<2>() - seen).norm(), 1e-9);
  // Back in view and not detected: dropped after the ordinary 1 s coast.
  const auto everywhere = [](const Eigen::Vector2d&) { return true; };
  tracker.update(60'500'000'000LL, {}, everywhere);
  EXPECT_EQ(tracker.tracks().size(), 1u);
  tracker.update(61'100'000'000LL, {}, everywhere);
  EXPECT_TRUE(tracker.tracks().empty());
}

// A vessel under way passing out of every view (abeam, astern) is predicted on, not
// forgotten after the 1 s coast; dropped once unseen for max_unseen_moving_coast_s.
TEST(Tracker, AMovingVesselOutOfViewCoastsOnItsVelocity) {
  MultiObjectTracker tracker;
  for (int i = 0; i < 25; ++i) tracker.update(i * kPeriodNs, {at(3 + 0.01 * i, 0)});
  ASSERT_EQ(tracker.confirmed_tracks().size(), 1u);
  const double x = tracker.tracks()[0].state(0), vx = tracker.tracks()[0].state(2);
  ASSERT_NEAR(vx, 0.3, 0.05);  // 0.01 m per 1/30 s
  const auto nowhere = [](const Eigen::Vector2d&) { return false; };
  const std::int64_t last = 24 * kPeriodNs;
  tracker.update(last + 10'000'000'000LL, {}, nowhere);
  ASSERT_EQ(tracker.confirmed_tracks().size(), 1u);
  EXPECT_NEAR(tracker.tracks()[0].state(0), x + 10.0 * vx, 1e-9);
  tracker.update(last + 21'000'000'000LL, {}, nowhere);
  EXPECT_TRUE(tracker.tracks().empty());
}

TEST(Tracker, InViewMissesStillDropATrack) {
  MultiObjectTracker tracker = confirmed_at(3, 0);
  const auto everywhere = [](const Eigen::Vector2d&) { return true; };
  tracker.update(2'000'000'000LL, {}, everywhere);
  EXPECT_TRUE(tracker.tracks().empty());
}

// Two cameras taking turns: the vessel is in the first one's view only. The other's frames
// are no misses, so its track is confirmed; unseen by both for max_coast_s it is dropped.
TEST(Tracker, AVesselInAnotherCamerasViewIsNotMissed) {
  MultiObjectTracker tracker;
  const auto east_only = [](const Eigen::Vector2d& p) { return p.y() > 0.0; };
  const auto west_only = [](const Eigen::Vector2d& p) { return p.y() < 0.0; };
  for (int k = 0; k < 6; k += 2) {
    tracker.update(k * kPeriodNs, {at(3, 2)}, east_only);
    tracker.update((k + 1) * kPeriodNs, {}, west_only);
  }
  ASSERT_EQ(tracker.confirmed_tracks().size(), 1u);
  tracker.update(6 * kPeriodNs, {at(5, -2)}, west_only);  // a tentative one in the other view
  ASSERT_EQ(tracker.tracks().size(), 2u);
  const auto nowhere = [](const Eigen::Vector2d&) { return false; };
  for (int k = 7; k < 7 + 40; ++k) tracker.update(k * kPeriodNs, {}, nowhere);
  EXPECT_TRUE(tracker.tracks().empty());
}

TEST(Tracker, ATruncatedViewOfAnEstablishedMooredVesselKeepsItsPose) {
  MultiObjectTracker tracker = confirmed_at(3, 0);
  for (int i = 25; i < 30; ++i) tracker.update(i * kPeriodNs, {at(3, 0)});
  const Track before = tracker.tracks()[0];
  TrackMeasurement cut = at(3.06, 0.04);  // the visible part's centre, inside the gate
  cut.heading_rad = 1.5, cut.truncated = true;
  for (int i = 30; i < 60; ++i) tracker.update(i * kPeriodNs, {cut});
  ASSERT_EQ(tracker.tracks().size(), 1u);
  const Track& after = tracker.tracks()[0];
  EXPECT_LT((after.state.head<2>() - before.state.head<2>()).norm(), 0.01);
  EXPECT_NEAR(after.heading_rad, before.heading_rad, 1e-9);
  EXPECT_EQ(after.last_update_ns, 59 * kPeriodNs);  // kept alive
}

TEST(Tracker, ATruncatedDetectionOnlyGrowsTheSize) {
  TrackerParams params;
  params.established_hits = 1000;  // the size rule alone
  MultiObjectTracker tracker(params);
  for (int i = 0; i < 5; ++i) tracker.update(i * kPeriodNs, {at(3, 0)});
  const double length = tracker.tracks()[0].length_m;
  TrackMeasurement cut = at(3, 0);
  cut.length_m = 0.2, cut.truncated = true;
  for (int i = 5; i < 30; ++i) tracker.update(i * kPeriodNs, {cut});
  EXPECT_NEAR(tracker.tracks()[0].length_m, length, 1e-12);
  cut.length_m = 1.6;
  tracker.update(30 * kPeriodNs, {cut});
  EXPECT_GT(tracker.tracks()[0].length_m, length);
}

}  // namespace
}  // namespace helmsman::perception
