#include "settings.hpp"

#include <stdexcept>

namespace helmsman::perception_node {
namespace {

using config::kNonNegative;
using config::kPositive;
using config::Range;
using config::Reader;

constexpr Range kUnit{0.0, 1.0};

void num(Reader& r, std::string_view key, double& v, Range range = kNonNegative) {
  v = r.number_or(key, v, range);
}
void count(Reader& r, std::string_view key, int& v, int min, int max) {
  v = static_cast<int>(r.integer_or(key, v, min, max));
}
void flag(Reader& r, std::string_view key, bool& v) { v = r.boolean_or(key, v); }

// Applies fill to the child map `key` when present, then rejects its unknown keys.
template <class Fill>
void section(Reader& parent, std::string_view key, Fill fill) {
  if (auto c = parent.child_if(key)) {
    fill(*c);
    c->finish();
  }
}

void read_depth(Reader& r, perception::DepthProcessingParams& p) {
  section(r, "decimation", [&](Reader& c) {
    count(c, "factor", p.decimation.factor, 1, 8);
    num(c, "min_depth_m", p.decimation.min_depth_m);
    num(c, "max_depth_m", p.decimation.max_depth_m, kPositive);
  });
  section(r, "spatial", [&](Reader& c) {
    flag(c, "enabled", p.spatial.enabled);
    num(c, "alpha", p.spatial.alpha, kUnit);
    num(c, "delta_m", p.spatial.delta_m);
    num(c, "delta_per_range2", p.spatial.delta_per_range2);
    count(c, "iterations", p.spatial.iterations, 0, 10);
  });
  section(r, "temporal", [&](Reader& c) {
    flag(c, "enabled", p.temporal.enabled);
    num(c, "alpha", p.temporal.alpha, kUnit);
    num(c, "delta_m", p.temporal.delta_m);
    num(c, "delta_per_range2", p.temporal.delta_per_range2);
  });
  section(r, "hole_fill", [&](Reader& c) {
    flag(c, "enabled", p.hole_fill.enabled);
    count(c, "max_run_px", p.hole_fill.max_run_px, 1, 64);
  });
}

void read_water(Reader& c, perception::WaterPlaneParams& p) {
  flag(c, "refine", p.refine);
  num(c, "inlier_band_m", p.inlier_band_m, kPositive);
  num(c, "max_range_m", p.max_range_m, kPositive);
  count(c, "stride_px", p.stride_px, 1, 64);
  count(c, "min_inliers", p.min_inliers, 3, 1000000);
  num(c, "max_tilt_rad", p.max_tilt_rad);
  num(c, "max_height_change_m", p.max_height_change_m);
}

void read_detector(Reader& c, perception::AboveWaterDetectorParams& p) {
  num(c, "min_height_m", p.min_height_m);
  num(c, "max_height_m", p.max_height_m, kPositive);
  num(c, "link_delta_m", p.link_delta_m);
  num(c, "link_delta_per_range2", p.link_delta_per_range2);
  num(c, "flat_link_height_m", p.flat_link_height_m);
  num(c, "flat_link_max_jump_m", p.flat_link_max_jump_m);
  count(c, "min_pixels", p.min_pixels, 1, 1000000);
  num(c, "min_peak_height_m", p.min_peak_height_m);
  num(c, "merge_gap_m", p.merge_gap_m);
  num(c, "stacked_merge_gap_m", p.stacked_merge_gap_m);
  num(c, "stacked_min_column_overlap", p.stacked_min_column_overlap, kUnit);
  section(c, "colour", [&](Reader& k) {
    num(k, "hull_band_max_height_m", p.colour.hull_band_max_height_m);
    num(k, "min_saturation", p.colour.min_saturation);
    num(k, "max_hue_difference_rad", p.colour.max_hue_difference_rad);
    num(k, "min_vote_fraction", p.colour.min_vote_fraction, kUnit);
  });
}

void read_cluster(Reader& c, perception::MedianClusterParams& p) {
  num(c, "half_length_weight", p.half_length_weight);
  num(c, "half_beam_weight", p.half_beam_weight);
  num(c, "margin_m", p.margin_m);
  num(c, "noise_sigmas", p.noise_sigmas);
  num(c, "noise_per_range2", p.noise_per_range2);
  num(c, "max_height_of_freeboard", p.max_height_of_freeboard, kPositive);
}

void read_bearing(Reader& c, perception::ProfileFitParams& p) {
  num(c, "coarse_step_rad", p.coarse_step_rad, kPositive);
  num(c, "fine_step_rad", p.fine_step_rad, kPositive);
  count(c, "max_bins", p.max_bins, 1, 1000);
  num(c, "side_low_m", p.side_low_m);
  num(c, "side_top_of_freeboard", p.side_top_of_freeboard, kPositive);
  num(c, "superstructure_of_freeboard", p.superstructure_of_freeboard, kPositive);
  count(c, "min_superstructure_points", p.min_superstructure_points, 0, 100000);
  num(c, "range_sigma_floor_m", p.range_sigma_floor_m, kPositive);
  num(c, "range_sigma_per_range2", p.range_sigma_per_range2);
  num(c, "extent_sigma_px", p.extent_sigma_px, kPositive);
  num(c, "huber_k", p.huber_k, kPositive);
  num(c, "profile_weight", p.profile_weight);
  num(c, "superstructure_weight", p.superstructure_weight);
  count(c, "pose_iterations", p.pose_iterations, 1, 20);
  count(c, "refined_basins", p.refined_basins, 1, 20);
}

void read_tracker(Reader& c, perception::TrackerParams& p) {
  num(c, "accel_sigma_m_s2", p.accel_sigma_m_s2, kPositive);
  num(c, "initial_speed_sigma_m_s", p.initial_speed_sigma_m_s, kPositive);
  num(c, "gate_chi2", p.gate_chi2, kPositive);
  count(c, "confirm_hits", p.confirm_hits, 1, 100);
  count(c, "max_tentative_misses", p.max_tentative_misses, 0, 100);
  num(c, "max_coast_s", p.max_coast_s, kPositive);
  num(c, "heading_gain", p.heading_gain, kUnit);
  num(c, "size_gain", p.size_gain, kUnit);
  num(c, "min_speed_for_course_m_s", p.min_speed_for_course_m_s);
  num(c, "sure_flip_margin", p.sure_flip_margin);
}

perception::CameraExtrinsics read_mount(Reader& c) {
  perception::CameraExtrinsics m;
  m.position_body_m.x() = c.number_or("x_m", m.position_body_m.x());
  m.position_body_m.y() = c.number_or("y_m", m.position_body_m.y());
  m.position_body_m.z() = c.number_or("z_m", m.position_body_m.z(), {-100.0, -1e-3});
  m.yaw_rad = c.number_or("yaw_rad", m.yaw_rad, {-7.0, 7.0});
  m.pitch_rad = c.number_or("pitch_rad", m.pitch_rad, {-1.6, 1.6});
  c.finish();
  return m;
}

perception::VesselClassInfo with_file_dimensions(perception::VesselClassInfo info,
                                                 const scenario::ClassDimensions& d) {
  info.length_m = d.length_m;
  info.beam_m = d.beam_m;
  info.freeboard_m = d.hull_height_m;
  info.hull_rgb = d.hull_rgb;
  return info;
}

}  // namespace

perception::PerceptionParams read_pipeline_params(Reader r) {
  perception::PerceptionParams p;
  section(r, "depth", [&](Reader& c) { read_depth(c, p.depth); });
  section(r, "water", [&](Reader& c) { read_water(c, p.water); });
  section(r, "detector", [&](Reader& c) { read_detector(c, p.detector); });
  section(r, "roi", [&](Reader& c) {
    num(c, "min_height_m", p.roi.min_height_m);
    num(c, "max_height_m", p.roi.max_height_m, kPositive);
  });
  section(r, "cluster", [&](Reader& c) { read_cluster(c, p.cluster); });
  section(r, "bearing", [&](Reader& c) { read_bearing(c, p.bearing); });
  section(r, "measurement", [&](Reader& c) {
    num(c, "position_sigma_floor_m", p.measurement.position_sigma_floor_m, kPositive);
    num(c, "position_sigma_per_range2", p.measurement.position_sigma_per_range2);
  });
  section(r, "tracker", [&](Reader& c) { read_tracker(c, p.tracker); });
  count(r, "min_cluster_points", p.min_cluster_points, 3, 1000000);
  r.finish();
  try {
    perception::validate(p);
  } catch (const std::invalid_argument& e) {
    // The library's cross-field checks, reported like any other config error.
    throw config::ConfigError(r.file(), r.path(), e.what());
  }
  return p;
}

perception::ClassTable to_class_table(const scenario::ClassTable& file,
                                      const perception::ClassTable& layout) {
  perception::ClassTable t = layout;
  t.tugboat = with_file_dimensions(layout.tugboat, file.at(scenario::VesselClass::kTugboat));
  t.offshore_vessel =
      with_file_dimensions(layout.offshore_vessel, file.at(scenario::VesselClass::kOffshore));
  return t;
}

perception::ClassTable load_class_table(const std::string& classes_yaml) {
  return to_class_table(scenario::load_classes(classes_yaml));
}

PerceptionSettings read_settings(Reader& r, const std::string& fallback_root) {
  PerceptionSettings s;
  s.classes_file = r.existing_file("classes_file", "config/vessels/classes.yaml", fallback_root);
  if (auto p = r.child_if("pipeline")) s.pipeline = read_pipeline_params(*p);
  // One table for both users: the clustering LUT and the detector's colour classifier.
  s.pipeline.classes = load_class_table(s.classes_file);
  s.pipeline.detector.classes = s.pipeline.classes;
  s.pose_source = r.choice_or("camera_pose", "frame", {"frame", "vessel_state"}) == "frame"
                      ? PoseSource::kFrame
                      : PoseSource::kVesselState;
  s.vessel_id = r.text_or("vessel_id", s.vessel_id);
  if (auto m = r.child_if("camera_mount")) s.mount = read_mount(*m);
  s.state_timeout_s = r.number_or("state_timeout_s", s.state_timeout_s, {0.01, 60.0});
  s.max_frame_age_s = r.number_or("max_frame_age_s", s.max_frame_age_s, {0.01, 3600.0});
  s.publish_tentative = r.boolean_or("publish_tentative", s.publish_tentative);
  return s;
}

}  // namespace helmsman::perception_node
