#pragma once
// The perception pipeline over one aligned RGB-D frame: depth processing, water plane,
// detection, ROI cloud, median clustering, bearing, NED estimate, tracking. Pure: the
// time is the frame's stamp. Every stage is a public member so that a benchmark can time
// the stages one by one; observe() and step() run them in order.

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "helmsman/camera/frame.hpp"
#include "helmsman/perception/bearing.hpp"
#include "helmsman/perception/bev.hpp"
#include "helmsman/perception/cloud_stages.hpp"
#include "helmsman/perception/depth_processing.hpp"
#include "helmsman/perception/detector.hpp"
#include "helmsman/perception/onnx_detector.hpp"
#include "helmsman/perception/point_cloud.hpp"
#include "helmsman/perception/tracker.hpp"
#include "helmsman/perception/types.hpp"
#include "helmsman/perception/water_plane.hpp"

namespace helmsman::perception {

// Position noise of one single-frame estimate: sigma = floor + per_range2 * r^2.
struct MeasurementNoiseParams {
  double position_sigma_floor_m = 0.03;      // m
  double position_sigma_per_range2 = 0.002;  // 1/m
};

// Class from shape and size, not paint: size gates first (what no vessel of the table can
// be: a buoy, debris, a quay), then the class whose footprint and superstructure height
// fit the cloud best (ProfileFit cost + ((top height - class top) / sigma)^2).
struct ShapeClassifierParams {
  bool enabled = true;         // false: the detector's class (hull colour) is kept
  int min_points = 20;         // fewer cloud points say nothing about the shape, count
  double min_width_m = 0.18;   // narrower across the line of sight: a buoy or post, m
  double max_length_m = 2.4;   // a longer footprint (PCA extent): a quay or pontoon, m
  double min_top_m = 0.07;     // lower top (95th percentile height): debris, m
  double max_top_m = 0.55;     // higher: not a vessel of the table, m
  double top_sigma_m = 0.05;   // spread of the measured top about the class's, m
  double max_fit_cost = 90.0;  // a best cost above this: no class fits (unknown), cost units
  // A flat top edge (a wall, a box): when at least this share of the object's azimuth bins
  // (flat_top_min_bins or more, two processed pixels each) reach within the tolerance of
  // its top, it is no vessel of the table.
  double max_flat_top_share = 0.95;    // 0..1
  double flat_top_tolerance_m = 0.03;  // m
  int flat_top_min_bins = 8;           // count
  // ... and when it is wider across the line of sight than this: a vessel seen bow- or
  // stern-on shows only its beam, nearly all of it under a flat superstructure top, m.
  double flat_top_min_width_m = 0.45;
  // A smaller vessel report whose centre is within a larger one's footprint + this is a
  // fragment of it and becomes an obstacle of unknown class, m.
  double fragment_pad_m = 0.3;
  // An object no class fits is split into its Euclidean clusters (CloudFilterParams'
  // tolerance, PCL), each classified on its own: a vessel joined in the image to a quay
  // behind it or to another hull. Kept whole when no part is a vessel.
  bool split_rejected = true;
};

// Whether a nearer object hides an object's left / right end in the image.
struct Occlusion {
  bool left = false, right = false;
};

struct PerceptionParams {
  DepthProcessingParams depth;
  WaterPlaneParams water;
  AboveWaterDetectorParams detector;    // for the default detector
  OnnxDetectorParams learned_detector;  // replaces it when enabled
  RoiCloudParams roi;
  CloudFilterParams cloud;
  ShapeClassifierParams shape;
  MedianClusterParams cluster;
  ProfileFitParams bearing;  // for the default bearing estimator
  MeasurementNoiseParams measurement;
  TrackerParams tracker;
  ClassTable classes;
  int min_cluster_points = 5;  // fewer points after clustering: no estimate, count
};

// Throws std::invalid_argument naming the first bad field.
void validate(const PerceptionParams& params);

// One object in one frame, in NED.
struct ObjectEstimate {
  Detection detection;
  VesselClass vessel_class = VesselClass::kUnknown;
  Eigen::Vector2d position_ne_m = Eigen::Vector2d::Zero();               // footprint centre, m
  Eigen::Matrix2d position_covariance_m2 = Eigen::Matrix2d::Identity();  // m^2
  double heading_rad = 0.0;                                              // NED, [-pi, pi]
  double flip_margin = 0.0;                             // BearingEstimate::flip_margin
  double length_m = 0.0, beam_m = 0.0, height_m = 0.0;  // m
  double range_m = 0.0;                                 // horizontal, camera to centre, m
  bool truncated = false;   // the detection touches the image side (size is a lower bound)
  int points = 0;           // cluster size, count
  double shape_cost = 0.0;  // the shape classifier's best cost (0 when it did not run)
};

class PerceptionPipeline {
 public:
  explicit PerceptionPipeline(PerceptionParams params);  // default detector and estimator
  PerceptionPipeline(PerceptionParams params, std::unique_ptr<Detector> detector,
                     std::unique_ptr<BearingEstimator> bearing);

  // Stages, in order; each uses the previous one's result for the same frame.
  const DepthImage& process_depth(const camera::Frame& frame);
  const WaterPlaneFit& fit_water(const camera::Frame& frame);
  const DetectorOutput& detect(const camera::Frame& frame);
  const std::vector<ObjectEstimate>& estimate_objects(const camera::Frame& frame);
  const std::vector<Track>& track(const camera::Frame& frame);

  // Single-frame estimates (no tracking).
  const std::vector<ObjectEstimate>& observe(const camera::Frame& frame);
  // observe() then the tracker at frame.stamp_ns; returns every track (see Track::confirmed).
  const std::vector<Track>& step(const camera::Frame& frame);

  // BEV image of the last cluster of detection index i (for a learned estimator / display).
  void bev_of(std::size_t i, BevImage& out, const BevParams& params = {}) const;

  const PerceptionParams& params() const { return params_; }
  void reset();  // forgets the temporal filter's history and every track

 private:
  ObjectEstimate estimate_one(const camera::Frame& frame, const Detection& d,
                              std::vector<CloudPoint>& cloud);
  // The estimate of an object whose filtered cloud is given.
  ObjectEstimate estimate_cloud(const camera::Frame& frame, const Detection& d,
                                std::vector<CloudPoint>& cloud, Occlusion hidden);
  // The parts of a rejected object, when one of them is a vessel; else nothing.
  std::vector<ObjectEstimate> split_rejected(const camera::Frame& frame, const Detection& d);
  // The class by shape and size (ShapeClassifierParams), kUnknown for no vessel.
  VesselClass classify_by_shape(const camera::Frame& frame, const Detection& d,
                                const std::vector<CloudPoint>& cloud, Occlusion hidden,
                                double& cost);

  PerceptionParams params_;
  std::unique_ptr<Detector> detector_;
  std::unique_ptr<BearingEstimator> bearing_;
  ProfileFitBearingEstimator shape_fit_;  // the shape classifier's footprint fit
  TemporalDepthFilter temporal_;
  MultiObjectTracker tracker_;
  DepthImage depth_;
  WaterPlaneFit water_;
  DetectorOutput detections_;
  std::vector<std::vector<CloudPoint>> clouds_;
  std::vector<ObjectEstimate> estimates_;
  std::vector<TrackMeasurement> measurements_;
};

}  // namespace helmsman::perception
