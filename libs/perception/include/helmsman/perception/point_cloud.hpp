#pragma once
// Stages 3 and 4: the detection's region of interest as a point cloud in NED through the
// intrinsics and the camera pose, then median clustering and outlier removal.

#include <Eigen/Core>
#include <vector>

#include "helmsman/camera/frame.hpp"
#include "helmsman/perception/depth_processing.hpp"
#include "helmsman/perception/types.hpp"
#include "helmsman/perception/water_plane.hpp"

namespace helmsman::perception {

struct CloudPoint {
  Eigen::Vector3d ned_m;  // position in the world frame, m
  double height_m = 0.0;  // above the water plane, m
};

struct RoiCloudParams {
  double min_height_m = 0.03;  // lower points are water (or the waterline), m
  double max_height_m = 5.0;   // higher points are not part of a vessel, m
};

// The processed-depth pixels covering a full-resolution box (rounded outward, clipped to
// the image).
ImageBox processed_pixels_of(const DepthImage& depth, const ImageBox& full_resolution);

// Points of the pixels inside box (full-resolution pixels) that stand above the water.
// With a label image (the detector's), only pixels carrying label are used; an empty
// label image or label < 0 takes every pixel in the box. Replaces out's contents.
void extract_roi_cloud(const DepthImage& depth, const ImageBox& box, const std::vector<int>& labels,
                       int label, const WaterPlane& water, const camera::CameraPose& pose,
                       const RoiCloudParams& params, std::vector<CloudPoint>& out);

// Keeps the points within a radius of the median point in the bird's-eye view. The paper
// used half the class's beam, which cuts a hull seen broadside; the radius here is
// half_length_weight * L / 2 + half_beam_weight * B / 2 + margin + noise_sigmas * k r^2
// (r the range of the median point). Points higher than max_height_of_freeboard times
// the freeboard are outliers too.
struct MedianClusterParams {
  double half_length_weight = 1.0;       // paper: 0, count
  double half_beam_weight = 1.0;         // paper: 1, count
  double margin_m = 0.05;                // m
  double noise_sigmas = 2.0;             // stereo noise allowance, sigmas
  double noise_per_range2 = 0.0036;      // stereo depth noise k in sigma = k r^2, 1/m
  double max_height_of_freeboard = 4.0;  // count of freeboards
};

// Returns the median point (NED); removes rejected points from points.
Eigen::Vector3d median_cluster(std::vector<CloudPoint>& points, const Eigen::Vector3d& camera_ned_m,
                               const VesselClassInfo& vessel, const MedianClusterParams& params);

}  // namespace helmsman::perception
