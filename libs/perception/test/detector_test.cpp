#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "helmsman/perception/pipeline.hpp"
#include "test_scenes.hpp"

namespace helmsman::perception {
namespace {

using camera::BodyClass;

TEST(Pipeline, EmptySceneGivesNoObstacle) {
  PerceptionPipeline pipeline{PerceptionParams{}};
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    EXPECT_TRUE(pipeline.observe(test::render_scene({}, seed)).empty()) << seed;
  }
}

TEST(Pipeline, ZeroDepthNeverGivesAnObstacle) {
  camera::Frame f = test::render_scene(test::one_body(BodyClass::kTugboat, 3, 0, 0));
  std::fill(f.depth_mm.begin(), f.depth_mm.end(), std::uint16_t{0});
  PerceptionPipeline pipeline{PerceptionParams{}};
  EXPECT_TRUE(pipeline.observe(f).empty());
}

TEST(Detector, NanDepthNeverGivesAnObstacle) {
  const camera::Frame f = test::render_scene(test::one_body(BodyClass::kTugboat, 3, 0, 0));
  DepthImage depth;
  decimate(f.depth_mm, f.depth_scale_m, f.intrinsics, {}, depth);
  std::fill(depth.depth_m.begin(), depth.depth_m.end(), std::numeric_limits<float>::quiet_NaN());
  spatial_filter({}, depth);
  fill_holes({}, depth);
  const WaterPlane water = water_plane_from_pose(f.camera_pose);
  AboveWaterDetector detector{AboveWaterDetectorParams{}};
  DetectorOutput out;
  detector.detect({f, depth, water}, out);
  EXPECT_TRUE(out.detections.empty());
}

TEST(Detector, FindsBothClassesAndBoxesThemInTheImage) {
  camera::Scene scene;
  scene.bodies = {camera::default_body(1, BodyClass::kTugboat, 3.0, -1.0, 0.5),
                  camera::default_body(2, BodyClass::kOffshoreVessel, 5.0, 1.5, -1.2)};
  const camera::Frame f = test::render_scene(scene);
  PerceptionPipeline pipeline{PerceptionParams{}};
  pipeline.process_depth(f);
  pipeline.fit_water(f);
  const DetectorOutput& out = pipeline.detect(f);
  ASSERT_EQ(out.detections.size(), 2u);
  for (const Detection& d : out.detections) {
    // The body mask at the box centre belongs to the body of the detected class.
    const std::uint32_t id =
        f.body_mask[f.index((d.box.u_min + d.box.u_max) / 2, (d.box.v_min + d.box.v_max) / 2)];
    EXPECT_EQ(d.vessel_class, id == 1 ? VesselClass::kTugboat : VesselClass::kOffshoreVessel);
  }
}

struct KnownPose {
  BodyClass body_class;
  double x, y, psi;
};

class KnownVessel : public ::testing::TestWithParam<KnownPose> {};

TEST_P(KnownVessel, GivesItsPoseAndSizeBack) {
  const KnownPose k = GetParam();
  const camera::Frame f = test::render_scene(test::one_body(k.body_class, k.x, k.y, k.psi));
  PerceptionPipeline pipeline{PerceptionParams{}};
  const auto& objects = pipeline.observe(f);
  ASSERT_EQ(objects.size(), 1u);
  const ObjectEstimate& o = objects[0];
  EXPECT_EQ(o.vessel_class, k.body_class == BodyClass::kTugboat ? VesselClass::kTugboat
                                                                : VesselClass::kOffshoreVessel);
  const camera::BodyDimensions dims = camera::default_dimensions(k.body_class);
  EXPECT_LT((o.position_ne_m - Eigen::Vector2d(k.x, k.y)).norm(), 0.10);
  EXPECT_LT(std::abs(wrap_angle(o.heading_rad - k.psi)), std::numbers::pi / 8);
  EXPECT_NEAR(o.length_m, dims.length_m, 0.1);
  EXPECT_NEAR(o.beam_m, dims.beam_m, 0.05);
  EXPECT_GT(o.height_m, dims.height_m);  // the superstructure stands above the hull
}

INSTANTIATE_TEST_SUITE_P(Poses, KnownVessel,
                         ::testing::Values(KnownPose{BodyClass::kTugboat, 3.0, 0.3, 1.2},
                                           KnownPose{BodyClass::kTugboat, 2.0, -0.5, -2.4},
                                           KnownPose{BodyClass::kOffshoreVessel, 4.0, 0.8, 0.4},
                                           KnownPose{BodyClass::kOffshoreVessel, 5.0, -1.0, 2.9}));

TEST(Pipeline, StaticBoxIsAnUnknownObstacleWithItsExtent) {
  camera::Scene scene;
  camera::Body box = camera::default_body(1, BodyClass::kStaticBox, 4.0, 0.0, 1.5707963);
  box.dimensions = {1.5, 0.4, 0.3};
  scene.bodies.push_back(box);
  PerceptionPipeline pipeline{PerceptionParams{}};
  const auto& objects = pipeline.observe(test::render_scene(scene));
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0].vessel_class, VesselClass::kUnknown);
  // Broadside: the seen face is 1.5 m long, 0.2 m in front of the centre.
  EXPECT_NEAR(objects[0].length_m, 1.5, 0.15);
  EXPECT_NEAR(objects[0].position_ne_m.y(), 0.0, 0.1);
}

// A tug 0.45 m in front of a quay wall is one object in the image (the stacked rule joins
// them); no class fits the whole, so its Euclidean clusters are classified one by one.
TEST(Pipeline, ATugInFrontOfAQuayIsSplitFromIt) {
  camera::Scene scene = test::one_body(BodyClass::kTugboat, 5.0, 0.0, 1.5707963);
  camera::Body quay = camera::default_body(2, BodyClass::kStaticBox, 5.8, 0.0, 1.5707963);
  quay.dimensions = {6.0, 0.4, 0.3};
  scene.bodies.push_back(quay);
  const camera::Frame f = test::render_scene(scene);
  const auto tugs = [&](bool split) {
    PerceptionParams p;
    p.shape.split_rejected = split;
    PerceptionPipeline pipeline{p};
    std::vector<ObjectEstimate> found;
    for (const ObjectEstimate& e : pipeline.observe(f)) {
      if (e.vessel_class == VesselClass::kTugboat) found.push_back(e);
    }
    return found;
  };
  EXPECT_TRUE(tugs(false).empty()) << "the scene no longer joins the tug and the quay";
  const auto split = tugs(true);
  ASSERT_EQ(split.size(), 1u);
  EXPECT_NEAR(split[0].position_ne_m.x(), 5.0, 0.15);
  EXPECT_NEAR(split[0].position_ne_m.y(), 0.0, 0.15);
}

TEST(ColourClassifier, UsesHullChromaticity) {
  const ClassTable t;
  const ColourClassifierParams p;
  EXPECT_EQ(classify_by_colour(150 / 210.0, 32 / 210.0, t, p), VesselClass::kTugboat);
  EXPECT_EQ(classify_by_colour(32 / 202.0, 52 / 202.0, t, p), VesselClass::kOffshoreVessel);
  EXPECT_EQ(classify_by_colour(1 / 3.0, 1 / 3.0, t, p), VesselClass::kUnknown);  // grey
}

}  // namespace
}  // namespace helmsman::perception

namespace helmsman::perception {
namespace {

TEST(Pipeline, TracksAMovingVesselWithItsVelocityHeadingAndOneId) {
  PerceptionPipeline pipeline{PerceptionParams{}};
  camera::RgbdRenderer renderer(camera::RgbdRendererParams{}, 9);
  const Eigen::Vector2d start(4.0, -1.0), velocity(0.1, 0.3);  // heading ~ 1.25 rad
  const double heading = std::atan2(velocity.y(), velocity.x());
  camera::Frame f;
  std::uint32_t id = 0;
  for (int k = 0; k < 60; ++k) {
    const double t = k / 30.0;
    const Eigen::Vector2d p = start + velocity * t;
    renderer.render(test::one_body(BodyClass::kTugboat, p.x(), p.y(), heading),
                    std::int64_t(k) * 33'333'333, f);
    const auto& tracks = pipeline.step(f);
    ASSERT_EQ(tracks.size(), 1u) << "frame " << k;
    if (k == 0) id = tracks[0].id;
    EXPECT_EQ(tracks[0].id, id);
  }
  const Track& t = pipeline.step(f)[0];
  const Eigen::Vector2d p = start + velocity * (59 / 30.0);
  EXPECT_TRUE(t.confirmed);
  EXPECT_EQ(t.vessel_class, VesselClass::kTugboat);
  EXPECT_LT((t.state.head<2>() - p).norm(), 0.08);
  EXPECT_LT((t.state.tail<2>() - velocity).norm(), 0.1);
  EXPECT_LT(std::abs(wrap_angle(t.heading_rad - heading)), std::numbers::pi / 8);
}

}  // namespace
}  // namespace helmsman::perception

namespace helmsman::perception {
namespace {

// A post two processed pixels wide next to a tug: the opening (open_width_px 3) drops the
// post and keeps the tug; without it both are objects.
TEST(Detector, MaskOpeningDropsSpecksNarrowerThanItsElement) {
  camera::Scene scene = test::one_body(BodyClass::kTugboat, 3, -0.6, 0.3);
  camera::Body post = camera::default_body(9, BodyClass::kStaticBox, 3.0, 0.6, 0.0);
  post.dimensions = {0.015, 0.015, 0.2};  // 3 full-resolution pixels at 3 m
  scene.bodies.push_back(post);
  const camera::Frame f = test::render_scene(scene);
  DepthImage depth;
  decimate(f.depth_mm, f.depth_scale_m, f.intrinsics, {}, depth);
  const WaterPlane water = water_plane_from_pose(f.camera_pose);
  const auto count = [&](int open_width_px) {
    AboveWaterDetectorParams p;
    p.min_pixels = 3;
    p.open_width_px = open_width_px;
    AboveWaterDetector detector{p};
    DetectorOutput out;
    detector.detect({f, depth, water}, out);
    return out.detections.size();
  };
  EXPECT_EQ(count(1), 2u);
  EXPECT_EQ(count(3), 1u);
}

}  // namespace
}  // namespace helmsman::perception
