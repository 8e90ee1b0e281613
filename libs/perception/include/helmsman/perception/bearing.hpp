#pragma once
// Stage 5b: orientation (and centre) of a clustered vessel, behind an interface so a
// learned estimator on the BEV image can replace the geometric ones.

#include <Eigen/Core>
#include <vector>

#include "helmsman/perception/point_cloud.hpp"
#include "helmsman/perception/types.hpp"

namespace helmsman::perception {

struct BearingInput {
  const std::vector<CloudPoint>& points;  // the clustered object, NED
  Eigen::Vector2d camera_ne_m;            // optical centre, NED north/east, m
  VesselClass vessel_class = VesselClass::kUnknown;
  const VesselClassInfo* vessel = nullptr;  // class geometry; nullptr for kUnknown
  double pixel_angle_rad = 1.0 / 306.0;     // angle one processed-depth pixel subtends, rad
  // The object runs off the image edge on the side of lower (left) / higher (right) azimuth,
  // so its silhouette ends there are not its own.
  bool low_azimuth_truncated = false;
  bool high_azimuth_truncated = false;
};

struct BearingEstimate {
  bool valid = false;
  double heading_rad = 0.0;                               // NED, clockwise from north, [-pi, pi]
  Eigen::Vector2d centre_ne_m = Eigen::Vector2d::Zero();  // footprint centre, NED, m
  double length_m = 0.0;                                  // along the heading, m
  double beam_m = 0.0;                                    // across, m
  // Cost of the best pose with bow and stern swapped minus the best cost; near 0 means
  // the hull shape did not tell bow from stern (the tracker's course can).
  double flip_margin = 0.0;
  // How badly the class's footprint fits (ProfileFit: the robust cost of the best pose,
  // comparable between classes for the same cloud); 0 for the PCA estimator.
  double cost = 0.0;
};

class BearingEstimator {
 public:
  virtual ~BearingEstimator() = default;
  virtual BearingEstimate estimate(const BearingInput& input) = 0;
};

// Rotated rectangle from a PCA of the BEV points: axis from the principal direction,
// box from the extents, bow towards the side where the superstructure (points higher
// than superstructure_of_freeboard freeboards) sits, if the class has it off-centre.
struct PcaBearingParams {
  double superstructure_of_freeboard = 1.25;  // count of freeboards
  double generic_freeboard_m = 0.1;           // for an unknown class, m
};
class PcaBearingEstimator final : public BearingEstimator {
 public:
  explicit PcaBearingEstimator(PcaBearingParams params = {}) : params_(params) {}
  BearingEstimate estimate(const BearingInput& input) override;

 private:
  PcaBearingParams params_;
};

// Fits the class's footprint (a rotated rectangle with a tapered bow) and superstructure
// box to what a depth camera sees of them: the silhouette's azimuth extent (precise,
// independent of depth noise), the range profile of the hull side over azimuth (noisy,
// robustly weighted) and the superstructure's azimuth extent (bow/stern cue). Searches
// the heading over the full circle, so the bow/stern choice comes from the hull shape.
struct ProfileFitParams {
  double coarse_step_rad = 0.0873;            // heading grid of the full-circle search (5 deg), rad
  double fine_step_rad = 0.0044;              // finest refinement step (0.25 deg), rad
  int max_bins = 40;                          // azimuth bins of the range profile, count
  double side_low_m = 0.03;                   // hull side points start at this height, m
  double side_top_of_freeboard = 0.85;        // and end at this fraction of the freeboard
  double superstructure_of_freeboard = 1.25;  // superstructure points above this, count
  int min_superstructure_points = 6;          // fewer: the cue is not used, count
  double range_sigma_floor_m = 0.02;          // profile noise floor, m
  double range_sigma_per_range2 = 0.002;      // profile noise per squared metre, 1/m
  double extent_sigma_px = 1.0;               // silhouette edge noise, processed pixels
  double huber_k = 2.0;                       // robust loss knee, sigmas
  double profile_weight = 12.0;               // the profile's total weight vs one edge term
  double superstructure_weight = 1.0;         // count
  int pose_iterations = 3;                    // centre updates per heading, count
  int refined_basins = 4;                     // lowest grid minima refined, count
};
class ProfileFitBearingEstimator final : public BearingEstimator {
 public:
  explicit ProfileFitBearingEstimator(ProfileFitParams params = {}) : params_(params) {}
  // Falls back to the PCA estimator for an unknown class (no footprint to fit).
  BearingEstimate estimate(const BearingInput& input) override;

 private:
  ProfileFitParams params_;
  PcaBearingEstimator fallback_;
};

}  // namespace helmsman::perception
