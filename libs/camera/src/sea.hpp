#pragma once
// The moving sea of the hard world: surface height and slope, the ray-surface intersection
// and the per-pixel background (water depth, colour terms, glints) it gives.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "helmsman/camera/frame.hpp"
#include "helmsman/camera/rgbd_renderer.hpp"

namespace helmsman::camera::detail {

struct SeaSample {
  double height_m = 0.0;                       // above the mean water (up), m
  double slope_north = 0.0, slope_east = 0.0;  // d height / d north, d height / d east
};

// The surface's height and gradient; response_length_m > 0 low-passes every train as a
// hull of that length would (1 / (1 + (L / lambda)^2)).
SeaSample sample_sea(const SeaState& sea, double x_m, double y_m, double time_s,
                     double response_length_m = 0.0);

// One water (or sky) pixel of the sea background, before bodies, noise and exposure.
struct SeaPixel {
  float depth_m = 0.0f;        // optical z of the surface hit; 0 = sky
  float fresnel = 0.0f;        // share of the mirrored scene in the water's colour, 0..1
  float haze = 0.0f;           // 0..1
  std::int8_t reflect_dv = 0;  // row offset of the mirror image lookup (wave slope), px
  bool glint = false;
  std::array<float, 3> body_colour{};   // (1 - fresnel) * water body colour
  std::array<float, 3> mirrored_sky{};  // the sky the mirrored ray sees
};

void compute_sea_background(const CameraPose& true_pose, const RgbdRendererParams& params,
                            double time_s, std::vector<SeaPixel>& pixels);

}  // namespace helmsman::camera::detail
