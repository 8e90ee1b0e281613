#include "helmsman/perception/params_yaml.hpp"

#include <stdexcept>

namespace helmsman::perception {
namespace {

using config::Fields;
using config::kNonNegative;
using config::kPositive;
using config::Range;

constexpr Range kUnit{0.0, 1.0};

void depth_fields(Fields& f, DepthProcessingParams& p) {
  f.section("decimation", [&](Fields& c) {
    c.integer("factor", p.decimation.factor, 1, 8);
    c.number("min_depth_m", p.decimation.min_depth_m, kNonNegative);
    c.number("max_depth_m", p.decimation.max_depth_m, kPositive);
  });
  f.section("spatial", [&](Fields& c) {
    c.boolean("enabled", p.spatial.enabled);
    c.number("alpha", p.spatial.alpha, kUnit);
    c.number("delta_m", p.spatial.delta_m, kNonNegative);
    c.number("delta_per_range2", p.spatial.delta_per_range2, kNonNegative);
    c.integer("iterations", p.spatial.iterations, 0, 10);
  });
  f.section("temporal", [&](Fields& c) {
    c.boolean("enabled", p.temporal.enabled);
    c.number("alpha", p.temporal.alpha, kUnit);
    c.number("delta_m", p.temporal.delta_m, kNonNegative);
    c.number("delta_per_range2", p.temporal.delta_per_range2, kNonNegative);
  });
  f.section("hole_fill", [&](Fields& c) {
    c.boolean("enabled", p.hole_fill.enabled);
    c.integer("max_run_px", p.hole_fill.max_run_px, 1, 64);
  });
}

void water_fields(Fields& f, WaterPlaneParams& p) {
  f.boolean("refine", p.refine);
  f.number("inlier_band_m", p.inlier_band_m, kPositive);
  f.number("max_range_m", p.max_range_m, kPositive);
  f.integer("stride_px", p.stride_px, 1, 64);
  f.integer("min_inliers", p.min_inliers, 3, 1000000);
  f.number("max_tilt_rad", p.max_tilt_rad, kNonNegative);
  f.number("max_height_change_m", p.max_height_change_m, kNonNegative);
  f.number("ransac_distance_m", p.ransac_distance_m, kPositive);
  f.integer("ransac_iterations", p.ransac_iterations, 1, 100000);
}

void cloud_fields(Fields& f, CloudFilterParams& p) {
  f.boolean("outlier_removal", p.outlier_removal);
  f.integer("outlier_mean_k", p.outlier_mean_k, 1, 1000);
  f.number("outlier_stddev_mul", p.outlier_stddev_mul, kPositive);
  f.boolean("euclidean_clustering", p.euclidean_clustering);
  f.number("cluster_tolerance_m", p.cluster_tolerance_m, kPositive);
  f.number("cluster_tolerance_per_range2", p.cluster_tolerance_per_range2, kNonNegative);
  f.integer("max_points", p.max_points, 10, 1000000);
}

void shape_fields(Fields& f, ShapeClassifierParams& p) {
  f.boolean("enabled", p.enabled);
  f.integer("min_points", p.min_points, 3, 1000000);
  f.number("min_width_m", p.min_width_m, kNonNegative);
  f.number("max_length_m", p.max_length_m, kPositive);
  f.number("min_top_m", p.min_top_m, kNonNegative);
  f.number("max_top_m", p.max_top_m, kPositive);
  f.number("top_sigma_m", p.top_sigma_m, kPositive);
  f.number("max_fit_cost", p.max_fit_cost, kPositive);
  f.number("max_flat_top_share", p.max_flat_top_share, kUnit);
  f.number("flat_top_tolerance_m", p.flat_top_tolerance_m, kNonNegative);
  f.integer("flat_top_min_bins", p.flat_top_min_bins, 1, 100000);
  f.number("flat_top_min_width_m", p.flat_top_min_width_m, kNonNegative);
  f.number("fragment_pad_m", p.fragment_pad_m, kNonNegative);
  f.boolean("split_rejected", p.split_rejected);
}

void detector_fields(Fields& f, AboveWaterDetectorParams& p) {
  f.number("min_height_m", p.min_height_m, kNonNegative);
  f.number("max_height_m", p.max_height_m, kPositive);
  f.number("link_delta_m", p.link_delta_m, kNonNegative);
  f.number("link_delta_per_range2", p.link_delta_per_range2, kNonNegative);
  f.number("flat_link_height_m", p.flat_link_height_m, kNonNegative);
  f.number("flat_link_max_jump_m", p.flat_link_max_jump_m, kNonNegative);
  f.integer("min_pixels", p.min_pixels, 1, 1000000);
  f.integer("open_width_px", p.open_width_px, 1, 31);
  f.number("min_peak_height_m", p.min_peak_height_m, kNonNegative);
  f.number("merge_gap_m", p.merge_gap_m, kNonNegative);
  f.number("stacked_merge_gap_m", p.stacked_merge_gap_m, kNonNegative);
  f.number("stacked_min_column_overlap", p.stacked_min_column_overlap, kUnit);
  f.section("colour", [&](Fields& k) {
    k.number("hull_band_max_height_m", p.colour.hull_band_max_height_m, kNonNegative);
    k.number("min_saturation", p.colour.min_saturation, kNonNegative);
    k.number("max_hue_difference_rad", p.colour.max_hue_difference_rad, kNonNegative);
    k.number("min_vote_fraction", p.colour.min_vote_fraction, kUnit);
  });
}

void cluster_fields(Fields& f, MedianClusterParams& p) {
  f.number("half_length_weight", p.half_length_weight, kNonNegative);
  f.number("half_beam_weight", p.half_beam_weight, kNonNegative);
  f.number("margin_m", p.margin_m, kNonNegative);
  f.number("noise_sigmas", p.noise_sigmas, kNonNegative);
  f.number("noise_per_range2", p.noise_per_range2, kNonNegative);
  f.number("max_height_of_freeboard", p.max_height_of_freeboard, kPositive);
}

void bearing_fields(Fields& f, ProfileFitParams& p) {
  f.number("coarse_step_rad", p.coarse_step_rad, kPositive);
  f.number("fine_step_rad", p.fine_step_rad, kPositive);
  f.integer("max_bins", p.max_bins, 1, 1000);
  f.number("side_low_m", p.side_low_m, kNonNegative);
  f.number("side_top_of_freeboard", p.side_top_of_freeboard, kPositive);
  f.number("superstructure_of_freeboard", p.superstructure_of_freeboard, kPositive);
  f.integer("min_superstructure_points", p.min_superstructure_points, 0, 100000);
  f.number("range_sigma_floor_m", p.range_sigma_floor_m, kPositive);
  f.number("range_sigma_per_range2", p.range_sigma_per_range2, kNonNegative);
  f.number("extent_sigma_px", p.extent_sigma_px, kPositive);
  f.number("huber_k", p.huber_k, kPositive);
  f.number("profile_weight", p.profile_weight, kNonNegative);
  f.number("superstructure_weight", p.superstructure_weight, kNonNegative);
  f.integer("pose_iterations", p.pose_iterations, 1, 20);
  f.integer("refined_basins", p.refined_basins, 1, 20);
}

void tracker_fields(Fields& f, TrackerParams& p) {
  f.number("accel_sigma_m_s2", p.accel_sigma_m_s2, kPositive);
  f.number("initial_speed_sigma_m_s", p.initial_speed_sigma_m_s, kPositive);
  f.number("gate_chi2", p.gate_chi2, kPositive);
  f.integer("confirm_hits", p.confirm_hits, 1, 100);
  f.integer("max_tentative_misses", p.max_tentative_misses, 0, 100);
  f.number("max_coast_s", p.max_coast_s, kPositive);
  f.number("max_unseen_coast_s", p.max_unseen_coast_s, kPositive);
  f.number("max_unseen_moving_coast_s", p.max_unseen_moving_coast_s, kPositive);
  f.integer("established_hits", p.established_hits, 1, 100000);
  f.number("fragment_pad_m", p.fragment_pad_m, kNonNegative);
  f.number("heading_gain", p.heading_gain, kUnit);
  f.number("size_gain", p.size_gain, kUnit);
  f.number("min_speed_for_course_m_s", p.min_speed_for_course_m_s, kNonNegative);
  f.number("sure_flip_margin", p.sure_flip_margin, kNonNegative);
}

std::string label_classes_text(const std::vector<VesselClass>& classes) {
  std::string text;
  for (VesselClass c : classes) text += (text.empty() ? "" : ",") + std::string(to_string(c));
  return text;
}

std::vector<VesselClass> label_classes(std::string_view text) {
  std::vector<VesselClass> out;
  while (!text.empty()) {
    const auto comma = text.find(',');
    std::string_view name = text.substr(0, comma);
    while (!name.empty() && name.front() == ' ') name.remove_prefix(1);
    while (!name.empty() && name.back() == ' ') name.remove_suffix(1);
    const auto c = vessel_class_named(name);
    if (!c) {
      throw std::invalid_argument("learned_detector.label_classes: '" + std::string(name) +
                                  "' is not unknown, tugboat or offshore_vessel");
    }
    out.push_back(*c);
    text = comma == std::string_view::npos ? std::string_view() : text.substr(comma + 1);
  }
  return out;
}

void learned_detector_fields(Fields& f, OnnxDetectorParams& p) {
  f.boolean("enabled", p.enabled);
  f.text("model", p.model_path);
  f.choice("layout", p.layout,
           {{"yolov5", OnnxOutputLayout::kYoloV5}, {"ssd", OnnxOutputLayout::kSsd}});
  f.integer("input_width_px", p.input_width_px, 1, 4096);
  f.integer("input_height_px", p.input_height_px, 1, 4096);
  f.number("scale", p.scale, kPositive);
  f.number("mean_r", p.mean_r);
  f.number("mean_g", p.mean_g);
  f.number("mean_b", p.mean_b);
  f.boolean("bgr_input", p.bgr_input);
  f.number("score_threshold", p.score_threshold, kUnit);
  f.number("nms_iou", p.nms_iou, kUnit);
  f.integer("max_detections", p.max_detections, 1, 10000);
  std::string classes = label_classes_text(p.class_of_label);
  f.text("label_classes", classes);
  p.class_of_label = label_classes(classes);
}

void fields(Fields& f, PerceptionParams& p) {
  f.section("depth", [&](Fields& c) { depth_fields(c, p.depth); });
  f.section("water", [&](Fields& c) { water_fields(c, p.water); });
  f.section("detector", [&](Fields& c) { detector_fields(c, p.detector); });
  f.section("learned_detector", [&](Fields& c) { learned_detector_fields(c, p.learned_detector); });
  f.section("roi", [&](Fields& c) {
    c.number("min_height_m", p.roi.min_height_m, kNonNegative);
    c.number("max_height_m", p.roi.max_height_m, kPositive);
  });
  f.section("cloud", [&](Fields& c) { cloud_fields(c, p.cloud); });
  f.section("shape", [&](Fields& c) { shape_fields(c, p.shape); });
  f.section("cluster", [&](Fields& c) { cluster_fields(c, p.cluster); });
  f.section("bearing", [&](Fields& c) { bearing_fields(c, p.bearing); });
  f.section("measurement", [&](Fields& c) {
    c.number("position_sigma_floor_m", p.measurement.position_sigma_floor_m, kPositive);
    c.number("position_sigma_per_range2", p.measurement.position_sigma_per_range2, kNonNegative);
  });
  f.section("tracker", [&](Fields& c) { tracker_fields(c, p.tracker); });
  f.integer("min_cluster_points", p.min_cluster_points, 3, 1000000);
}

VesselClassInfo with_file_dimensions(VesselClassInfo info, const scenario::ClassDimensions& d) {
  info.length_m = d.length_m;
  info.beam_m = d.beam_m;
  info.freeboard_m = d.hull_height_m;
  info.hull_rgb = d.hull_rgb;
  return info;
}

}  // namespace

PerceptionParams read_perception_params(config::Reader r) {
  PerceptionParams p;
  config::FieldReader f(r);
  try {
    fields(f, p);
    r.finish();
    // A relative model path is found like every other file a config names.
    if (p.learned_detector.enabled) {
      p.learned_detector.model_path = r.child("learned_detector").existing_file("model", "");
    }
    validate(p);
  } catch (const std::invalid_argument& e) {
    // The library's cross-field checks, reported like any other config error.
    throw config::ConfigError(r.file(), r.path(), e.what());
  }
  return p;
}

config::FieldValues describe(const PerceptionParams& p) {
  config::FieldValues out;
  config::FieldList f(out);
  PerceptionParams copy = p;
  fields(f, copy);
  return out;
}

ClassTable to_class_table(const scenario::ClassTable& file, const ClassTable& layout) {
  ClassTable t = layout;
  t.tugboat = with_file_dimensions(layout.tugboat, file.at(scenario::VesselClass::kTugboat));
  t.offshore_vessel =
      with_file_dimensions(layout.offshore_vessel, file.at(scenario::VesselClass::kOffshore));
  return t;
}

ClassTable load_class_table(const std::string& classes_yaml) {
  return to_class_table(scenario::load_classes(classes_yaml));
}

PerceptionParams load_perception_params(const std::string& perception_yaml) {
  auto r = config::Reader::load_file(perception_yaml);
  const std::string classes = r.existing_file("classes_file", "config/vessels/classes.yaml");
  PerceptionParams p;
  if (auto pipeline = r.child_if("pipeline")) p = read_perception_params(*pipeline);
  // One table for both users: the clustering LUT and the detector's colour classifier.
  p.classes = load_class_table(classes);
  p.detector.classes = p.classes;
  return p;
}

std::string shipped_perception_config() { return config::shipped_file("config/perception.yaml"); }

}  // namespace helmsman::perception
