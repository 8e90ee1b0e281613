#pragma once
// Stage 7: multi-object tracking in NED. Constant-velocity Kalman filter per track,
// Mahalanobis-gated minimum-cost association (Hungarian), tentative -> confirmed ->
// deleted life cycle, stable ids per tracker instance. Time is passed in (ns).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "helmsman/perception/types.hpp"

namespace helmsman::perception {

struct TrackMeasurement {
  Eigen::Vector2d position_ne_m = Eigen::Vector2d::Zero();             // centre, NED, m
  Eigen::Matrix2d covariance_m2 = Eigen::Matrix2d::Identity() * 0.01;  // of the centre, m^2
  double heading_rad = 0.0;                                            // NED, [-pi, pi]
  // Hull-shape confidence of the bow/stern choice (BearingEstimate::flip_margin); below
  // TrackerParams::sure_flip_margin the track's course decides bow from stern.
  double flip_margin = 0.0;
  VesselClass vessel_class = VesselClass::kUnknown;
  double length_m = 0.0, beam_m = 0.0, height_m = 0.0;  // m
  // The detection touches the image side: the size is a lower bound, so it may only grow
  // the track's size (passing alongside, a moored vessel fills the view and is cut).
  bool truncated = false;
};

struct Track {
  std::uint32_t id = 0;  // stable for the track's life, never reused by the tracker
  VesselClass vessel_class = VesselClass::kUnknown;          // majority of the measurements
  Eigen::Vector4d state = Eigen::Vector4d::Zero();           // x, y (m), vx, vy (m/s), NED
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Identity();  // of state, m^2, m^2/s, m^2/s^2
  double heading_rad = 0.0;                                  // NED, [-pi, pi]
  double length_m = 0.0, beam_m = 0.0, height_m = 0.0;       // smoothed, m
  bool confirmed = false;
  int hits = 0;    // measurements associated, count
  int misses = 0;  // consecutive frames that could have seen it without one, count
  std::int64_t last_update_ns = 0;
  // Last time the track was hit or could not be seen (outside the camera's view): misses
  // count only from here, so a moored vessel the ship passes is not forgotten.
  std::int64_t accountable_ns = 0;
  bool unobservable = false;         // this cycle: slow and outside the view, held where it was
  std::array<int, 3> class_votes{};  // per VesselClass value, count
};

struct TrackerParams {
  double accel_sigma_m_s2 = 0.3;         // white-acceleration process noise, m/s^2
  double initial_speed_sigma_m_s = 1.0;  // velocity uncertainty of a new track, m/s
  double gate_chi2 = 11.8;               // Mahalanobis gate, 2 dof (99.7 %), dimensionless
  int confirm_hits = 3;                  // hits that confirm a tentative track, count
  int max_tentative_misses = 1;          // a tentative track missed this often is dropped, count
                                         // (or unhit for max_coast_s, out of view)
  double max_coast_s = 1.0;              // a confirmed track without a hit this long is dropped, s
  // A slow established track outside the camera's view is held (no prediction) and dropped
  // only after this long without a hit, s.
  double max_unseen_coast_s = 120.0;
  // An established track under way that leaves the view coasts on its velocity (covariance
  // growing) and is dropped after this long without a hit, s.
  double max_unseen_moving_coast_s = 20.0;
  // From this many hits a slow track is established: out of view it is held, and its pose
  // is no longer updated from truncated detections.
  int established_hits = 20;
  // A detection whose footprint overlaps an established track's footprint (grown by this)
  // and that the gate did not give it is a fragment of that vessel (a part seen up close,
  // or a second estimate of it with a wrong heading), not a new one: it starts no track, m.
  double fragment_pad_m = 0.3;
  double heading_gain = 0.4;               // weight of a new heading measurement, 0..1
  double size_gain = 0.2;                  // weight of a new size measurement, 0..1
  double min_speed_for_course_m_s = 0.08;  // faster tracks resolve bow/stern by course, m/s
  double sure_flip_margin = 4.0;           // hull-shape bow/stern choices above this are kept
};

class MultiObjectTracker {
 public:
  explicit MultiObjectTracker(TrackerParams params = {});

  // Predicts every track to stamp_ns, associates, updates, creates and deletes tracks.
  // A stamp earlier than the last one is treated as the same time (no prediction back).
  // observable(position): whether a vessel there would be in the camera's view; empty:
  // everywhere.
  using Observable = std::function<bool(const Eigen::Vector2d& position_ne_m)>;
  void update(std::int64_t stamp_ns, const std::vector<TrackMeasurement>& measurements,
              const Observable& observable = {});

  const std::vector<Track>& tracks() const { return tracks_; }  // tentative and confirmed
  std::vector<Track> confirmed_tracks() const;
  void reset();

 private:
  void predict(Track& t, double dt_s) const;
  void correct(Track& t, const TrackMeasurement& m, std::int64_t stamp_ns) const;
  Track start_track(const TrackMeasurement& m, std::int64_t stamp_ns);
  double gate_distance(const Track& t, const TrackMeasurement& m) const;
  bool inside_known_vessel(const TrackMeasurement& m) const;

  TrackerParams params_;
  std::vector<Track> tracks_;
  std::uint32_t next_id_ = 1;
  std::int64_t last_stamp_ns_ = 0;
  bool started_ = false;
};

}  // namespace helmsman::perception
