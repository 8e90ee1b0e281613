#pragma once
// The 3-D stages that run on PCL (the water plane by RANSAC, statistical outlier removal,
// Euclidean clustering), behind an interface of the pipeline's own types: PCL's headers
// are heavy, so only src/cloud_stages.cpp includes them.

#include <vector>

#include "helmsman/perception/depth_processing.hpp"
#include "helmsman/perception/point_cloud.hpp"
#include "helmsman/perception/water_plane.hpp"

namespace helmsman::perception {

// The water plane by RANSAC (pcl::SACSegmentation, SACMODEL_PERPENDICULAR_PLANE about the
// prior's up axis within params.max_tilt_rad, coefficients refined on the inliers): the
// plane of the waves the camera heaves and rolls on, which the 3-DOF pose does not know.
// Points: every stride_px-th processed pixel within max_range_m whose height above the
// prior is within inlier_band_m + tan(max_tilt_rad) * range (a tilted prior is still
// near). Falls back to the prior when too few points or inliers, or the fit is
// implausible (tilt or height change beyond the limits).
WaterPlaneFit fit_water_plane_ransac(const DepthImage& depth, const WaterPlane& prior,
                                     const WaterPlaneParams& params);

struct CloudFilterParams {
  // pcl::StatisticalOutlierRemoval: a point whose mean distance to its mean_k neighbours
  // is more than stddev_mul sigmas above the cloud's mean is dropped (stray stereo
  // matches, mirror-image depth, hole-fill bridges).
  bool outlier_removal = true;
  int outlier_mean_k = 8;           // count
  double outlier_stddev_mul = 2.5;  // sigmas
  // pcl::EuclideanClusterExtraction: only the largest cluster of the detection stays
  // (what a 2-D component joined across a gap: a second object, spray); the tolerance
  // grows with the stereo noise at the cloud's range.
  bool euclidean_clustering = false;            // off by default: it splits grazing decks (README)
  double cluster_tolerance_m = 0.08;            // at zero range, m
  double cluster_tolerance_per_range2 = 0.004;  // extra per squared metre of range, 1/m
  int max_points = 600;  // larger clouds are thinned evenly first (speed), count
};

// Both filters in order on points (NED); camera_ned_m gives the range. Clouds smaller
// than outlier_mean_k + 1 points are left alone.
void filter_object_cloud(std::vector<CloudPoint>& points, const Eigen::Vector3d& camera_ned_m,
                         const CloudFilterParams& params);

// The clusters of points (pcl::EuclideanClusterExtraction with the tolerance above at the
// cloud's mean range), largest first, each of at least min_points: the objects a 2-D
// detection joined (a vessel in front of a quay, two hulls on one bearing).
std::vector<std::vector<CloudPoint>> euclidean_clusters(const std::vector<CloudPoint>& points,
                                                        const Eigen::Vector3d& camera_ned_m,
                                                        const CloudFilterParams& params,
                                                        int min_points);

}  // namespace helmsman::perception
