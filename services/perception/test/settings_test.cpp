// Settings: the shipped config file is complete and strict, and the class tables of the
// synthetic camera, of perception's defaults and of config/vessels/classes.yaml agree.
#include "settings.hpp"

#include <gtest/gtest.h>

#include "helmsman/camera/scene.hpp"

namespace helmsman::perception_node {
namespace {

const std::string kRoot = HELMSMAN_SOURCE_DIR;
const std::string kClasses = kRoot + "/config/vessels/classes.yaml";

PerceptionSettings settings_from(const std::string& yaml) {
  auto r = config::Reader::from_string(yaml, "test.yaml");
  auto s = read_settings(r, kRoot);
  r.finish();
  return s;
}

void expect_same_class(const perception::VesselClassInfo& a, const perception::VesselClassInfo& b) {
  EXPECT_DOUBLE_EQ(a.length_m, b.length_m);
  EXPECT_DOUBLE_EQ(a.beam_m, b.beam_m);
  EXPECT_DOUBLE_EQ(a.freeboard_m, b.freeboard_m);
  EXPECT_EQ(a.hull_rgb, b.hull_rgb);
  EXPECT_DOUBLE_EQ(a.superstructure_centre_of_length, b.superstructure_centre_of_length);
}

TEST(PerceptionNodeSettings, ClassDefaultsAgreeWithClassesYamlAndTheCamera) {
  const perception::ClassTable from_file = load_class_table(kClasses);
  const perception::ClassTable defaults;
  expect_same_class(from_file.tugboat, defaults.tugboat);
  expect_same_class(from_file.offshore_vessel, defaults.offshore_vessel);
  for (auto [body, info] : {std::pair{camera::BodyClass::kTugboat, defaults.tugboat},
                            {camera::BodyClass::kOffshoreVessel, defaults.offshore_vessel}}) {
    const camera::BodyDimensions d = camera::default_dimensions(body);
    EXPECT_DOUBLE_EQ(d.length_m, info.length_m);
    EXPECT_DOUBLE_EQ(d.beam_m, info.beam_m);
    EXPECT_DOUBLE_EQ(d.height_m, info.freeboard_m);
  }
}

TEST(PerceptionNodeSettings, ClassesFileFeedsClusteringAndTheColourClassifier) {
  const auto s = settings_from("classes_file: " + kClasses + "\n");
  EXPECT_EQ(s.classes_file, kClasses);
  EXPECT_DOUBLE_EQ(s.pipeline.classes.tugboat.length_m, 0.97);
  EXPECT_DOUBLE_EQ(s.pipeline.detector.classes.offshore_vessel.beam_m, 0.33);
}

TEST(PerceptionNodeSettings, ShippedConfigLoadsWithTheLibraryDefaults) {
  auto r = config::Reader::load_file(kRoot + "/config/perception.yaml");
  const auto s = read_settings(r, kRoot);
  r.number_or("heartbeat_period_s", 0.5);  // the skeleton's keys
  r.child_if("dds");
  r.finish();
  const perception::PerceptionParams d;
  EXPECT_EQ(s.pose_source, PoseSource::kFrame);
  EXPECT_EQ(s.pipeline.depth.decimation.factor, d.depth.decimation.factor);
  EXPECT_DOUBLE_EQ(s.pipeline.depth.spatial.delta_per_range2, d.depth.spatial.delta_per_range2);
  EXPECT_EQ(s.pipeline.depth.temporal.enabled, d.depth.temporal.enabled);
  EXPECT_DOUBLE_EQ(s.pipeline.detector.stacked_merge_gap_m, d.detector.stacked_merge_gap_m);
  EXPECT_DOUBLE_EQ(s.pipeline.detector.colour.min_vote_fraction,
                   d.detector.colour.min_vote_fraction);
  EXPECT_DOUBLE_EQ(s.pipeline.cluster.noise_per_range2, d.cluster.noise_per_range2);
  EXPECT_DOUBLE_EQ(s.pipeline.bearing.fine_step_rad, d.bearing.fine_step_rad);
  EXPECT_EQ(s.pipeline.bearing.refined_basins, d.bearing.refined_basins);
  EXPECT_DOUBLE_EQ(s.pipeline.tracker.gate_chi2, d.tracker.gate_chi2);
  EXPECT_DOUBLE_EQ(s.pipeline.tracker.sure_flip_margin, d.tracker.sure_flip_margin);
  EXPECT_EQ(s.pipeline.min_cluster_points, d.min_cluster_points);
  EXPECT_DOUBLE_EQ(s.mount.position_body_m.z(), -0.20);
}

TEST(PerceptionNodeSettings, UnknownOrBadKeysAreConfigErrors) {
  EXPECT_THROW(settings_from("pipeline: {depth: {decimation: {fator: 2}}}\n"), config::ConfigError);
  EXPECT_THROW(settings_from("pipeline: {tracker: {confirm_hits: 0}}\n"), config::ConfigError);
  EXPECT_THROW(settings_from("camera_pose: gps\n"), config::ConfigError);
  EXPECT_THROW(settings_from("classes_file: /nonexistent/classes.yaml\n"), config::ConfigError);
  // A cross-field check of the library (fine step above the coarse one) names the field.
  try {
    settings_from("pipeline: {bearing: {coarse_step_rad: 0.01, fine_step_rad: 0.02}}\n");
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("bearing.fine_step_rad"), std::string::npos) << e.what();
  }
}

TEST(PerceptionNodeSettings, VesselStatePoseSourceReadsTheMount) {
  const auto s = settings_from(
      "camera_pose: vessel_state\ncamera_mount: {x_m: 0.4, z_m: -0.3, pitch_rad: -0.1}\n");
  EXPECT_EQ(s.pose_source, PoseSource::kVesselState);
  EXPECT_DOUBLE_EQ(s.mount.position_body_m.x(), 0.4);
  EXPECT_DOUBLE_EQ(s.mount.position_body_m.z(), -0.3);
  EXPECT_DOUBLE_EQ(s.mount.pitch_rad, -0.1);
  EXPECT_THROW(settings_from("camera_mount: {z_m: 0.2}\n"), config::ConfigError);  // under water
}

}  // namespace
}  // namespace helmsman::perception_node
