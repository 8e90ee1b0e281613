#pragma once
// Depth post-processing in the order of the RealSense chain: decimation, edge-preserving
// spatial filter, temporal filter, hole filling. Each stage is optional and works on a
// float depth image in metres (0 = no measurement). The colour-aligned input comes
// straight from the frame (the D435i and the synthetic camera both align depth to colour).

#include <cstdint>
#include <vector>

#include "helmsman/camera/intrinsics.hpp"

namespace helmsman::perception {

struct DepthImage {
  camera::PinholeIntrinsics intrinsics;  // of this image (scaled when decimated)
  int scale = 1;                         // full-resolution pixels per pixel of this image, per axis
  std::vector<float> depth_m;            // optical z, row-major, metres; 0 = no measurement

  int width() const { return intrinsics.width_px; }
  int height() const { return intrinsics.height_px; }
  std::size_t index(int u, int v) const {
    return std::size_t(v) * std::size_t(intrinsics.width_px) + std::size_t(u);
  }
};

struct DecimationParams {
  int factor = 2;             // block size, pixels per axis; 1 = only convert and clip
  double min_depth_m = 0.28;  // nearer values are dropped (D435i min-Z), m
  double max_depth_m = 16.0;  // farther values are dropped, m
};

// Median of the valid depths of each factor x factor block (the RealSense decimation
// filter for factor 2-3); a block with no valid depth stays 0. Reuses out's buffer.
void decimate(const std::vector<std::uint16_t>& depth_units, double depth_scale_m,
              const camera::PinholeIntrinsics& intrinsics, const DecimationParams& params,
              DepthImage& out);

// Recursive edge-preserving (domain transform) filter, as in the RealSense spatial filter,
// with an edge threshold that grows with the stereo noise (range squared) so that far
// surfaces are smoothed too.
struct SpatialFilterParams {
  bool enabled = true;
  double alpha = 0.5;               // weight of the new pixel in the recursion, 0..1
  double delta_m = 0.02;            // edge threshold at zero range, m
  double delta_per_range2 = 0.008;  // extra threshold per squared metre of range, 1/m
  int iterations = 2;               // horizontal + vertical sweeps, count
};
void spatial_filter(const SpatialFilterParams& params, DepthImage& image);

// Exponential smoothing against the previous frame where the change is small; a pixel
// with a large change or no history takes the new value (no persistence of old depth).
struct TemporalFilterParams {
  bool enabled = false;   // off by default: it lags moving vessels and the own ship's turn
  double alpha = 0.4;     // weight of the new frame, 0..1
  double delta_m = 0.05;  // change threshold at zero range, m
  double delta_per_range2 = 0.008;  // extra threshold per squared metre of range, 1/m
};
class TemporalDepthFilter {
 public:
  explicit TemporalDepthFilter(TemporalFilterParams params) : params_(params) {}
  void apply(DepthImage& image);
  void reset() { previous_.clear(); }

 private:
  TemporalFilterParams params_;
  std::vector<float> previous_;
};

// Fills runs of missing depth that are bounded on both sides, along rows and then
// columns, with the larger (farther) of the two bounding depths: the RealSense
// "farthest from around" rule, so a stereo shadow takes the background's depth. Runs
// longer than max_run_px (e.g. the sky) are left empty.
struct HoleFillParams {
  bool enabled = true;
  int max_run_px = 4;  // longest hole filled, pixels of this image
};
void fill_holes(const HoleFillParams& params, DepthImage& image);

struct DepthProcessingParams {
  DecimationParams decimation;
  SpatialFilterParams spatial;
  TemporalFilterParams temporal;
  HoleFillParams hole_fill;
};

// Throws std::invalid_argument naming the first bad field.
void validate(const DepthProcessingParams& params);

}  // namespace helmsman::perception
