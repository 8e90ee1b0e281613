#pragma once
// Synthetic D435i-like RGB-D camera: renders the water plane, the sky and every body of a
// Scene into aligned colour and depth with a range-squared stereo noise model. Pure: no
// clock reads (the stamp is passed in), no I/O, deterministic for a seed.

#include <array>
#include <cstdint>
#include <memory>

#include "helmsman/camera/frame.hpp"
#include "helmsman/camera/intrinsics.hpp"
#include "helmsman/camera/scene.hpp"

namespace helmsman::camera {

// Where the camera sits on the own ship. Ship motion is 3-DOF (no roll or pitch), so the
// camera has no roll and image rows are lines of constant elevation.
struct CameraMount {
  double x_m = 0.30;       // body x (forward) of the optical centre from the body origin, m
  double y_m = 0.0;        // body y (starboard), m
  double z_m = -0.20;      // body z (down): negative = above the waterline; must be < 0, m
  double yaw_rad = 0.0;    // about body z, clockwise seen from above, rad
  double pitch_rad = 0.0;  // about the camera's right axis, positive = looking up, rad
};

// Stereo depth: error grows with the square of the range (sigma_z = z^2 * sigma_d / (f*b)).
// D435i at 848x480: f ~ 447 px (depth imager), baseline 50 mm, subpixel ~ 0.08 px gives
// k ~ 0.0036 1/m: 1.4 cm at 2 m, 13 cm at 6 m. The paper saw the cloud thin out beyond
// about 8 m, which the range-dependent dropout mimics.
struct DepthNoiseModel {
  double min_range_m = 0.28;           // closer than this: no measurement (D435i min-Z), m
  double max_range_m = 10.0;           // farther than this: no measurement, m; <= 65
  double sigma_per_range2 = 0.0036;    // k in sigma = k * z^2, 1/m
  double dropout_near = 0.01;          // probability a pixel has no depth, at zero range
  double dropout_at_max_range = 0.30;  // the same at max_range_m; quadratic in between
  // Distance from the left (depth reference) to the right imager, m. Background the right
  // imager cannot see past a nearer object has no depth: a band left of the object,
  // fx * b * (1/z_near - 1/z_far) pixels wide, as on a real D435i. 0 = no such band.
  double stereo_baseline_m = 0.050;
};

struct ColourNoiseModel {
  double sigma_levels = 2.0;  // per-channel Gaussian noise, 8-bit levels
};

// How the world looks. Defaults give a pale sky and a blue-green basin.
struct Appearance {
  Rgb8 sky_horizon{196, 208, 218};
  Rgb8 sky_zenith{96, 144, 204};
  Rgb8 water_deep{28, 72, 92};          // looking straight down
  double water_max_reflection = 0.55;   // cap on the Fresnel sky reflection, 0..1
  double water_texture_levels = 14.0;   // ripple brightness amplitude close up, 8-bit levels
  double water_texture_tile_m = 4.0;    // the ripple pattern repeats every this many metres
  double water_drift_north_m_s = 0.03;  // ripples drift with time, m/s
  double water_drift_east_m_s = 0.02;   // m/s
  // Unit vector towards the sun in NED (z negative = above the horizon).
  double sun_north = -0.35, sun_east = 0.45, sun_down = -0.82;
  double ambient = 0.55;       // shade of a face turned away from the sun, 0..1
  double visibility_m = 80.0;  // distant things fade towards the horizon colour, m
  double max_haze = 0.5;       // cap on that fade, 0..1, so the water horizon stays visible
};

// A moving sea instead of the flat basin (the `hard` world; off by default). The surface
// is a sum of long-crested deep-water wave trains; the own ship heaves with the surface at
// the camera and rolls and pitches with its slope, which Frame::camera_pose does not know
// (it stays the 3-DOF navigation pose, as the simulator publishes it).
struct WaveTrain {
  double amplitude_m = 0.0;    // crest height above the mean water, m
  double wavelength_m = 1.0;   // m; the period follows from deep-water dispersion
  double direction_rad = 0.0;  // direction the crests travel, clockwise from north, rad
  double phase_rad = 0.0;      // rad
};

struct SeaState {
  bool enabled = false;
  std::array<WaveTrain, 3> waves{
      {{0.008, 1.6, 0.4, 0.0}, {0.005, 0.9, -0.9, 1.3}, {0.0025, 0.45, 2.0, 2.1}}};
  double roll_pitch_gain = 1.5;  // camera tilt / surface slope at the camera, count
  // Specular glints: a water pixel whose mirrored ray comes within this angle of the sun
  // sparkles (every other pixel, at random) and loses its depth (stereo cannot match a
  // highlight) with this probability.
  double glint_half_angle_rad = 0.08;
  double glint_depth_dropout = 0.9;  // 0..1
  // Mirror images of the bodies in the water (Fresnel-weighted, shifted by the wave slope);
  // this share of such pixels gets the mirror image's depth (below the water), as a real
  // stereo camera matches the reflection instead of the surface.
  double reflection_depth_probability = 0.25;  // 0..1
  double reflection_slope_px = 60.0;           // image shift per unit of surface slope, px
  // Auto-exposure hunting: colour gain 1 + a sin(2 pi t / T + phase(seed)), plus a per-frame
  // jitter of the same size / 3.
  double exposure_amplitude = 0.3;  // 0..0.9
  double exposure_period_s = 6.0;   // s, > 0
};

struct RgbdRendererParams {
  PinholeIntrinsics intrinsics;
  CameraMount mount;
  DepthNoiseModel depth;
  ColourNoiseModel colour;
  Appearance appearance;
  SeaState sea;
  bool body_mask = true;      // fill Frame::body_mask (ground truth for evaluation)
  double near_clip_m = 0.05;  // geometry closer than this along the optical axis is cut, m
  double far_clip_m = 200.0;  // bodies entirely farther than this are not drawn, m
};

// Throws std::invalid_argument naming the first bad field.
void validate(const RgbdRendererParams& params);

// Camera pose for the own ship at own_ship: mount offset and angles applied.
CameraPose camera_pose(const CameraMount& mount, const OwnShipPose& own_ship);

// The hard world's camera: depth to 16 m with the D435i's k z^2 error, a
// moving sea with glints, reflections and exposure changes, a low sun (glints in view).
RgbdRendererParams hard_world_params();

// Height of the sea surface above the mean water (m, up) at NED (x, y) and time t.
double sea_surface_m(const SeaState& sea, double x_m, double y_m, double time_s);

// Where the camera really is on a moving sea: pose heaved and tilted from the 3-DOF pose.
CameraPose sea_camera_pose(const SeaState& sea, const CameraPose& nominal,
                           const OwnShipPose& own_ship, double time_s);

// Renders frames. Holds scratch buffers, so one instance must not render from two threads
// at once. The noise of a frame depends only on (seed, stamp_ns, pixel): the same scene,
// stamp and seed give the identical frame whatever was rendered before.
class RgbdRenderer {
 public:
  RgbdRenderer(RgbdRendererParams params, std::uint64_t seed);
  ~RgbdRenderer();
  RgbdRenderer(RgbdRenderer&&) noexcept;
  RgbdRenderer& operator=(RgbdRenderer&&) noexcept;
  RgbdRenderer(const RgbdRenderer&) = delete;
  RgbdRenderer& operator=(const RgbdRenderer&) = delete;

  // Renders into frame, reusing its buffers (no allocation after the first call).
  // Throws std::invalid_argument for a body with id kNoBody or non-finite/non-positive
  // dimensions or pose.
  void render(const Scene& scene, std::int64_t stamp_ns, Frame& frame);
  Frame render(const Scene& scene, std::int64_t stamp_ns);

  const RgbdRendererParams& params() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace helmsman::camera
