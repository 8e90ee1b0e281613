#include "helmsman/camera/rgbd_renderer.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "background.hpp"
#include "body_mesh.hpp"
#include "noise.hpp"
#include "rasteriser.hpp"
#include "sea.hpp"

namespace helmsman::camera {
namespace {

using detail::RowBackground;

// Flat-shaded, hazed colour and owner of one drawn face.
struct FaceLook {
  std::array<int, 3> colour;
  std::uint32_t body_id;
};

void require(bool ok, const std::string& field, const std::string& why) {
  if (!ok) throw std::invalid_argument("camera parameter " + field + ": " + why);
}

bool finite_all(std::initializer_list<double> values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

void validate_body(const Body& b) {
  if (b.id == kNoBody) throw std::invalid_argument("body id 0 is reserved for 'no body'");
  const BodyDimensions& d = b.dimensions;
  if (!finite_all({b.x_m, b.y_m, b.psi_rad, d.length_m, d.beam_m, d.height_m})) {
    throw std::invalid_argument("body " + std::to_string(b.id) + ": non-finite pose or dimensions");
  }
  if (d.length_m <= 0 || d.beam_m <= 0 || d.height_m <= 0) {
    throw std::invalid_argument("body " + std::to_string(b.id) + ": dimensions must be positive");
  }
}

std::int64_t pixel_index(int i, int j, int width) { return std::int64_t(j) * width + i; }

std::uint8_t saturate(int v) { return static_cast<std::uint8_t>(std::clamp(v, 0, 255)); }

std::uint16_t to_depth_units(float z_m) {
  const float mm = std::clamp(z_m * 1000.0f + 0.5f, 1.0f, 65535.0f);
  return static_cast<std::uint16_t>(mm);
}

void validate_sea(const SeaState& sea) {
  for (const WaveTrain& w : sea.waves) {
    require(finite_all({w.amplitude_m, w.wavelength_m, w.direction_rad, w.phase_rad}), "sea.waves",
            "must be finite");
    require(w.amplitude_m >= 0 && w.amplitude_m <= 0.5, "sea.waves.amplitude_m",
            "must be 0..0.5 m");
    require(w.wavelength_m >= 0.05, "sea.waves.wavelength_m", "must be >= 0.05 m");
  }
  require(
      std::isfinite(sea.roll_pitch_gain) && sea.roll_pitch_gain >= 0 && sea.roll_pitch_gain <= 5,
      "sea.roll_pitch_gain", "must be 0..5");
  require(sea.glint_half_angle_rad >= 0 && sea.glint_half_angle_rad < 1.5,
          "sea.glint_half_angle_rad", "must be 0..1.5 rad");
  for (double share : {sea.glint_depth_dropout, sea.reflection_depth_probability}) {
    require(share >= 0 && share <= 1, "sea.glint_depth_dropout/reflection_depth_probability",
            "must be 0..1");
  }
  require(std::abs(sea.reflection_slope_px) <= 1000, "sea.reflection_slope_px",
          "must be within +-1000 px");
  require(sea.exposure_amplitude >= 0 && sea.exposure_amplitude <= 0.9, "sea.exposure_amplitude",
          "must be 0..0.9");
  require(sea.exposure_period_s > 0, "sea.exposure_period_s", "must be > 0");
}

// Auto-exposure hunting: a slow swing plus a per-frame jitter, both from the seed.
double exposure_gain(const SeaState& sea, std::uint64_t seed, double time_s) {
  const double phase = double(detail::splitmix64(seed ^ 0xe4905u) >> 11) / double(1ULL << 53);
  const double jitter =
      double(detail::splitmix64(seed ^ std::uint64_t(std::llround(time_s * 1e3))) >> 11) /
          double(1ULL << 53) * 2 -
      1;
  const double a = sea.exposure_amplitude;
  return 1 + a * std::sin(2 * std::numbers::pi * (time_s / sea.exposure_period_s + phase)) +
         a / 3 * jitter;
}

// Mirror image of a face in the mean water plane (NED z -> -z).
detail::MeshFace mirrored(const detail::MeshFace& f) {
  detail::MeshFace m = f;
  for (int i = 0; i < m.polygon.count; ++i) m.polygon.vertex[i].z() = -m.polygon.vertex[i].z();
  m.outward_normal.z() = -m.outward_normal.z();
  return m;
}

}  // namespace

void validate(const RgbdRendererParams& p) {
  const PinholeIntrinsics& k = p.intrinsics;
  require(k.width_px > 0 && k.width_px <= 8192, "intrinsics.width_px", "must be 1..8192");
  require(k.height_px > 0 && k.height_px <= 8192, "intrinsics.height_px", "must be 1..8192");
  require(finite_all({k.fx_px, k.fy_px, k.cx_px, k.cy_px}), "intrinsics", "must be finite");
  require(k.fx_px > 0 && k.fy_px > 0, "intrinsics.fx_px/fy_px", "must be positive");
  const CameraMount& m = p.mount;
  require(finite_all({m.x_m, m.y_m, m.z_m, m.yaw_rad, m.pitch_rad}), "mount", "must be finite");
  require(m.z_m < 0, "mount.z_m", "camera must be above the water (z_m < 0, NED)");
  require(std::abs(m.pitch_rad) < 1.5, "mount.pitch_rad", "must be within +-1.5 rad");
  const DepthNoiseModel& d = p.depth;
  require(finite_all({d.min_range_m, d.max_range_m, d.sigma_per_range2, d.dropout_near,
                      d.dropout_at_max_range, d.stereo_baseline_m}),
          "depth", "must be finite");
  require(d.min_range_m >= 0 && d.min_range_m < d.max_range_m, "depth.min_range_m",
          "must be >= 0 and below max_range_m");
  require(d.max_range_m <= 65.0, "depth.max_range_m", "must fit 16-bit millimetres (<= 65)");
  require(d.sigma_per_range2 >= 0, "depth.sigma_per_range2", "must be >= 0");
  require(d.stereo_baseline_m >= 0 && d.stereo_baseline_m <= 1, "depth.stereo_baseline_m",
          "must be 0..1 m");
  require(d.dropout_near >= 0 && d.dropout_near <= 1, "depth.dropout_near", "must be 0..1");
  require(d.dropout_at_max_range >= 0 && d.dropout_at_max_range <= 1, "depth.dropout_at_max_range",
          "must be 0..1");
  require(std::isfinite(p.colour.sigma_levels) && p.colour.sigma_levels >= 0 &&
              p.colour.sigma_levels <= 50,
          "colour.sigma_levels", "must be 0..50");
  const Appearance& a = p.appearance;
  require(a.water_max_reflection >= 0 && a.water_max_reflection <= 1,
          "appearance.water_max_reflection", "must be 0..1");
  require(a.water_texture_levels >= 0 && a.water_texture_levels <= 127,
          "appearance.water_texture_levels", "must be 0..127");
  require(a.water_texture_tile_m > 0, "appearance.water_texture_tile_m", "must be positive");
  require(a.ambient >= 0 && a.ambient <= 1, "appearance.ambient", "must be 0..1");
  require(a.visibility_m > 0, "appearance.visibility_m", "must be positive");
  require(a.max_haze >= 0 && a.max_haze <= 1, "appearance.max_haze", "must be 0..1");
  require(Eigen::Vector3d(a.sun_north, a.sun_east, a.sun_down).norm() > 1e-6, "appearance.sun_*",
          "must not be the zero vector");
  require(p.near_clip_m > 0 && p.far_clip_m > p.near_clip_m, "near_clip_m/far_clip_m",
          "need 0 < near < far");
  validate_sea(p.sea);
}

CameraPose camera_pose(const CameraMount& mount, const OwnShipPose& own_ship) {
  const Eigen::Matrix3d ship =
      Eigen::AngleAxisd(own_ship.psi_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // Camera body axes (forward, right, down): yaw about down, then pitch about right
  // (positive nose up, as for a ship or aircraft).
  const Eigen::Matrix3d mount_rotation =
      (Eigen::AngleAxisd(mount.yaw_rad, Eigen::Vector3d::UnitZ()) *
       Eigen::AngleAxisd(mount.pitch_rad, Eigen::Vector3d::UnitY()))
          .toRotationMatrix();
  // Optical (right, down, forward) to camera body (forward, right, down).
  Eigen::Matrix3d body_from_optical;
  body_from_optical << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  CameraPose pose;
  pose.position_ned_m = Eigen::Vector3d(own_ship.x_m, own_ship.y_m, 0.0) +
                        ship * Eigen::Vector3d(mount.x_m, mount.y_m, mount.z_m);
  pose.world_from_optical = ship * mount_rotation * body_from_optical;
  return pose;
}

struct RgbdRenderer::Impl {
  Impl(RgbdRendererParams p, std::uint64_t s)
      : params(std::move(p)), seed(s), colour_noise(params.colour.sigma_levels) {}

  struct Layer {  // one z-buffered image of bodies (direct, or their mirror images)
    std::vector<float> inverse_depth;
    std::vector<std::uint32_t> face_index;
    std::vector<std::uint8_t> row_has_face;
    std::vector<FaceLook> looks;
  };
  void draw_bodies(const Scene& scene, const CameraPose& pose);
  void draw_body(const Body& body, const CameraPose& pose, bool mirror_image, Layer& layer);
  void draw_mirror_images(const Scene& scene, const CameraPose& pose);
  void compose_sea(std::uint64_t frame_key, double exposure_gain, Frame& frame);
  void compose_sea_row(int j, std::uint64_t frame_key, const std::uint8_t* hidden, float gain,
                       Frame& frame) const;
  std::array<int, 3> sea_colour(int i, int j, const detail::SeaPixel& w) const;
  bool maybe_visible(const Body& body, const CameraPose& pose) const;
  FaceLook face_look(const detail::MeshFace& face, const CameraPose& pose,
                     std::uint32_t body_id) const;
  void compose(std::uint64_t frame_key, Frame& frame);
  void compose_row(int j, std::uint64_t frame_key, const std::uint8_t* hidden, Frame& frame) const;
  void mark_stereo_shadow(int j, const float* background_iz);

  RgbdRendererParams params;
  std::uint64_t seed;
  detail::GaussianTable gaussian;
  detail::ColourNoiseTable colour_noise;
  detail::WaterTexture water_texture;
  // Scratch, reused from frame to frame.
  Layer direct, mirror;
  std::vector<float>& inverse_depth = direct.inverse_depth;
  std::vector<std::uint32_t>& face_index = direct.face_index;
  std::vector<std::uint8_t>& row_has_face = direct.row_has_face;
  std::vector<FaceLook>& looks = direct.looks;
  std::vector<std::uint8_t> stereo_hidden;  // one row: 1 = the right imager cannot see it
  std::vector<float> background_iz;         // one row of the sea's 1/z (stereo shadow)
  std::vector<detail::MeshFace> mesh;
  std::vector<RowBackground> rows;
  std::vector<detail::SeaPixel> sea;
};

bool RgbdRenderer::Impl::maybe_visible(const Body& body, const CameraPose& pose) const {
  const detail::BoundingSphere sphere = detail::bounding_sphere(body);
  const Eigen::Vector3d c = pose.to_optical(sphere.centre_ned_m);
  const double r = sphere.radius_m;
  if (c.z() + r < params.near_clip_m || c.z() - r > params.far_clip_m) return false;
  // Side planes of the view frustum through the optical centre, normals pointing inwards.
  const PinholeIntrinsics& k = params.intrinsics;
  const double left = k.cx_px / k.fx_px, right = (k.width_px - k.cx_px) / k.fx_px;
  const double top = k.cy_px / k.fy_px, bottom = (k.height_px - k.cy_px) / k.fy_px;
  const Eigen::Vector3d inward[] = {{1, 0, left}, {-1, 0, right}, {0, 1, top}, {0, -1, bottom}};
  for (const Eigen::Vector3d& n : inward) {
    if (n.normalized().dot(c) < -r) return false;
  }
  return true;
}

FaceLook RgbdRenderer::Impl::face_look(const detail::MeshFace& face, const CameraPose& pose,
                                       std::uint32_t body_id) const {
  const Appearance& a = params.appearance;
  const Eigen::Vector3d sun = Eigen::Vector3d(a.sun_north, a.sun_east, a.sun_down).normalized();
  const double shade = a.ambient + (1 - a.ambient) * std::max(0.0, face.outward_normal.dot(sun));
  const Eigen::Vector3d centroid =
      (face.polygon.vertex[0] + face.polygon.vertex[face.polygon.count / 2]) / 2;
  const double haze =
      std::min(a.max_haze, 1 - std::exp(-(centroid - pose.position_ned_m).norm() / a.visibility_m));
  const Eigen::Vector3d base(face.colour.r, face.colour.g, face.colour.b);
  const Eigen::Vector3d horizon(a.sky_horizon.r, a.sky_horizon.g, a.sky_horizon.b);
  const Eigen::Vector3d c = (1 - haze) * shade * base + haze * horizon;
  return {{int(std::lround(c.x())), int(std::lround(c.y())), int(std::lround(c.z()))}, body_id};
}

void RgbdRenderer::Impl::draw_body(const Body& body, const CameraPose& pose, bool mirror_image,
                                   Layer& layer) {
  mesh.clear();
  detail::append_body_faces(body, mesh);
  const Eigen::Matrix3d optical_from_world = pose.world_from_optical.transpose();
  detail::InverseDepthTarget target{params.intrinsics.width_px, params.intrinsics.height_px,
                                    layer.inverse_depth.data(), layer.face_index.data(),
                                    layer.row_has_face.data()};
  for (const detail::MeshFace& lit : mesh) {
    const detail::MeshFace face = mirror_image ? mirrored(lit) : lit;
    detail::Polygon3 optical;
    optical.count = face.polygon.count;
    for (int i = 0; i < face.polygon.count; ++i) {
      optical.vertex[i] = pose.to_optical(face.polygon.vertex[i]);
    }
    const auto index = static_cast<std::uint32_t>(layer.looks.size());
    if (detail::rasterise_face(optical, optical_from_world * face.outward_normal, params.intrinsics,
                               params.near_clip_m, index, target)) {
      layer.looks.push_back(face_look(lit, pose, body.id));  // the mirror shows the lit side
    }
  }
}

void RgbdRenderer::Impl::draw_bodies(const Scene& scene, const CameraPose& pose) {
  const std::size_t n = std::size_t(params.intrinsics.pixel_count());
  inverse_depth.assign(n, 0.0f);
  face_index.resize(n);
  row_has_face.assign(std::size_t(params.intrinsics.height_px), 0);
  looks.clear();
  for (const Body& body : scene.bodies) {
    if (maybe_visible(body, pose)) draw_body(body, pose, false, direct);
  }
}

void RgbdRenderer::Impl::draw_mirror_images(const Scene& scene, const CameraPose& pose) {
  const std::size_t n = std::size_t(params.intrinsics.pixel_count());
  mirror.inverse_depth.assign(n, 0.0f);
  mirror.face_index.resize(n);
  mirror.row_has_face.assign(std::size_t(params.intrinsics.height_px), 0);
  mirror.looks.clear();
  for (const Body& body : scene.bodies) draw_body(body, pose, true, mirror);
}

// Scanning right to left, a pixel is hidden from the right imager when a nearer pixel to
// its right lands at or left of it in the right image (x_right = x - fx * b / z).
// background_iz: the row's background 1/z per pixel, or nullptr for the flat basin's row.
void RgbdRenderer::Impl::mark_stereo_shadow(int j, const float* background) {
  const int width = params.intrinsics.width_px;
  const float* iz = inverse_depth.data() + std::size_t(j) * std::size_t(width);
  const RowBackground& bg = rows.empty() ? RowBackground{} : rows[std::size_t(j)];
  const float row_iz = bg.water ? 1.0f / bg.depth_m : 0.0f;
  const auto fb = float(params.intrinsics.fx_px * params.depth.stereo_baseline_m);
  stereo_hidden.resize(std::size_t(width));
  float leftmost = 1e30f;
  for (int i = width - 1; i >= 0; --i) {
    // On the sea a crest in front of a body hides it; in the basin a body is always in front.
    const float seen =
        background != nullptr ? std::max(iz[i], background[i]) : (iz[i] > 0.0f ? iz[i] : row_iz);
    const float x_right = float(i) - fb * seen;
    stereo_hidden[std::size_t(i)] = x_right >= leftmost;
    leftmost = std::min(leftmost, x_right);
  }
}

void RgbdRenderer::Impl::compose_row(int j, std::uint64_t frame_key, const std::uint8_t* hidden,
                                     Frame& frame) const {
  const int width = params.intrinsics.width_px;
  const std::size_t row = std::size_t(j) * std::size_t(width);
  const RowBackground& bg = rows[std::size_t(j)];
  const detail::DepthResponse response(params.depth);
  const float* iz = inverse_depth.data() + row;
  const std::uint32_t* face = face_index.data() + row;
  std::uint8_t* rgb = frame.rgb.data() + 3 * row;
  std::uint16_t* depth = frame.depth_mm.data() + row;
  std::uint32_t* mask = frame.body_mask.empty() ? nullptr : frame.body_mask.data() + row;
  std::uint32_t s = bg.s0, t = bg.t0;
  for (int i = 0; i < width; ++i, s += bg.ds, t += bg.dt) {
    const std::uint64_t bits =
        detail::pixel_bits(frame_key, std::uint64_t(pixel_index(i, j, width)));
    std::array<int, 3> colour = bg.base;
    float z = bg.depth_m, sigma = bg.sigma_m;
    bool measurable = bg.depth_measurable;
    std::uint32_t dropout = bg.dropout_threshold, id = kNoBody;
    if (iz[i] > 0.0f) {
      const FaceLook& look = looks[face[i]];
      colour = look.colour;
      id = look.body_id;
      z = 1.0f / iz[i];
      measurable = response.measurable(z);
      sigma = response.sigma(z);
      dropout = response.dropout_threshold(z);
    }
    if (hidden != nullptr && hidden[i] != 0)
      measurable = false;
    else if (bg.texture_gain_q8 != 0) {
      const int ripple = (water_texture.at(s, t) * bg.texture_gain_q8) >> 8;
      for (int& c : colour) c += ripple;
    }
    const auto draw = std::uint32_t(bits >> detail::kGaussianBits) & (detail::kDropoutScale - 1);
    depth[i] = measurable && draw >= dropout ? to_depth_units(z + sigma * gaussian[bits]) : 0;
    rgb[3 * i + 0] = saturate(colour[0] + colour_noise[bits >> 32]);
    rgb[3 * i + 1] = saturate(colour[1] + colour_noise[bits >> 40]);
    rgb[3 * i + 2] = saturate(colour[2] + colour_noise[bits >> 48]);
    if (mask != nullptr) mask[i] = id;
  }
}

void RgbdRenderer::Impl::compose(std::uint64_t frame_key, Frame& frame) {
  const bool stereo = params.depth.stereo_baseline_m > 0;
  for (int j = 0; j < params.intrinsics.height_px; ++j) {
    const bool shadowed = stereo && row_has_face[std::size_t(j)] != 0;
    if (shadowed) mark_stereo_shadow(j, nullptr);
    compose_row(j, frame_key, shadowed ? stereo_hidden.data() : nullptr, frame);
  }
}

std::array<int, 3> RgbdRenderer::Impl::sea_colour(int i, int j, const detail::SeaPixel& w) const {
  if (w.depth_m <= 0.0f) {
    return {int(w.mirrored_sky[0]), int(w.mirrored_sky[1]), int(w.mirrored_sky[2])};
  }
  const int width = params.intrinsics.width_px;
  const int jr = std::clamp(j + w.reflect_dv, 0, params.intrinsics.height_px - 1);
  const std::size_t m = std::size_t(jr) * std::size_t(width) + std::size_t(i);
  std::array<float, 3> seen = w.mirrored_sky;
  if (mirror.inverse_depth[m] > 0.0f) {
    const auto& c = mirror.looks[mirror.face_index[m]].colour;
    seen = {float(c[0]), float(c[1]), float(c[2])};
  }
  const Rgb8 h = params.appearance.sky_horizon;
  const std::array<float, 3> horizon{float(h.r), float(h.g), float(h.b)};
  std::array<int, 3> out{};
  for (int k = 0; k < 3; ++k) {
    const float water = w.body_colour[std::size_t(k)] + w.fresnel * seen[std::size_t(k)];
    out[std::size_t(k)] = int((1 - w.haze) * water + w.haze * horizon[std::size_t(k)] + 0.5f);
  }
  return out;
}

void RgbdRenderer::Impl::compose_sea_row(int j, std::uint64_t frame_key, const std::uint8_t* hidden,
                                         float gain, Frame& frame) const {
  const int width = params.intrinsics.width_px;
  const std::size_t row = std::size_t(j) * std::size_t(width);
  const detail::DepthResponse response(params.depth);
  const SeaState& sea_state = params.sea;
  const auto glint_dropout = std::uint32_t(sea_state.glint_depth_dropout * 256.0);
  const auto mirror_depth = std::uint32_t(sea_state.reflection_depth_probability * 256.0);
  std::uint8_t* rgb = frame.rgb.data() + 3 * row;
  std::uint16_t* depth = frame.depth_mm.data() + row;
  std::uint32_t* mask = frame.body_mask.empty() ? nullptr : frame.body_mask.data() + row;
  for (int i = 0; i < width; ++i) {
    const std::uint64_t bits =
        detail::pixel_bits(frame_key, std::uint64_t(pixel_index(i, j, width)));
    const std::uint32_t byte = std::uint32_t(bits >> 56);  // the 8 bits the basin leaves unused
    const detail::SeaPixel& w = sea[row + std::size_t(i)];
    const float iz = inverse_depth[row + std::size_t(i)];
    std::array<int, 3> colour{};
    float z = w.depth_m;
    bool measurable = z > 0.0f;
    std::uint32_t id = kNoBody;
    if (iz > 0.0f && (w.depth_m <= 0.0f || 1.0f / iz < w.depth_m)) {
      const FaceLook& look = looks[face_index[row + std::size_t(i)]];
      colour = look.colour;
      id = look.body_id;
      z = 1.0f / iz;
    } else if (w.glint && (detail::splitmix64(bits) & 1) != 0) {  // sparkle, not a sheet
      colour = {255, 252, 240};
      measurable = measurable && byte >= glint_dropout;
    } else {
      colour = sea_colour(i, j, w);
      const int jr = std::clamp(j + w.reflect_dv, 0, params.intrinsics.height_px - 1);
      const float mz = mirror.inverse_depth[std::size_t(jr) * std::size_t(width) + std::size_t(i)];
      if (measurable && mz > 0.0f && byte < mirror_depth) z = 1.0f / mz;  // stereo sees the image
    }
    measurable = measurable && response.measurable(z) && (hidden == nullptr || hidden[i] == 0);
    const auto draw = std::uint32_t(bits >> detail::kGaussianBits) & (detail::kDropoutScale - 1);
    depth[i] = measurable && draw >= response.dropout_threshold(z)
                   ? to_depth_units(z + response.sigma(z) * gaussian[bits])
                   : 0;
    for (int k = 0; k < 3; ++k) {
      const int exposed = int(float(colour[std::size_t(k)]) * gain + 0.5f);
      rgb[3 * i + k] = saturate(exposed + colour_noise[bits >> (32 + 8 * k)]);
    }
    if (mask != nullptr) mask[i] = id;
  }
}

void RgbdRenderer::Impl::compose_sea(std::uint64_t frame_key, double exposure_gain, Frame& frame) {
  const bool stereo = params.depth.stereo_baseline_m > 0;
  const int width = params.intrinsics.width_px;
  background_iz.resize(std::size_t(width));
  for (int j = 0; j < params.intrinsics.height_px; ++j) {
    const bool shadowed = stereo && row_has_face[std::size_t(j)] != 0;
    if (shadowed) {
      for (int i = 0; i < width; ++i) {
        const float z = sea[std::size_t(j) * std::size_t(width) + std::size_t(i)].depth_m;
        background_iz[std::size_t(i)] = z > 0.0f ? 1.0f / z : 0.0f;
      }
      mark_stereo_shadow(j, background_iz.data());
    }
    compose_sea_row(j, frame_key, shadowed ? stereo_hidden.data() : nullptr, float(exposure_gain),
                    frame);
  }
}

RgbdRenderer::RgbdRenderer(RgbdRendererParams params, std::uint64_t seed) {
  validate(params);
  impl_ = std::make_unique<Impl>(std::move(params), seed);
}

RgbdRenderer::~RgbdRenderer() = default;
RgbdRenderer::RgbdRenderer(RgbdRenderer&&) noexcept = default;
RgbdRenderer& RgbdRenderer::operator=(RgbdRenderer&&) noexcept = default;

const RgbdRendererParams& RgbdRenderer::params() const { return impl_->params; }

void RgbdRenderer::render(const Scene& scene, std::int64_t stamp_ns, Frame& frame) {
  for (const Body& body : scene.bodies) validate_body(body);
  Impl& m = *impl_;
  const std::size_t n = std::size_t(m.params.intrinsics.pixel_count());
  frame.stamp_ns = stamp_ns;
  frame.intrinsics = m.params.intrinsics;
  frame.camera_pose = camera_pose(m.params.mount, scene.own_ship);
  frame.depth_scale_m = 0.001;
  frame.rgb.resize(3 * n);
  frame.depth_mm.resize(n);
  if (m.params.body_mask) {
    frame.body_mask.resize(n);
  } else {
    frame.body_mask.clear();
  }
  const std::uint64_t key =
      detail::splitmix64(m.seed ^ detail::splitmix64(std::uint64_t(stamp_ns)));
  const double time_s = double(stamp_ns) * 1e-9;
  if (!m.params.sea.enabled) {
    m.draw_bodies(scene, frame.camera_pose);
    detail::compute_row_backgrounds(frame.camera_pose, m.params, time_s, m.rows);
    m.compose(key, frame);
    return;
  }
  // The frame keeps the 3-DOF pose; the picture is taken from where the sea put the camera.
  const CameraPose seen_from =
      sea_camera_pose(m.params.sea, frame.camera_pose, scene.own_ship, time_s);
  m.rows.clear();
  m.draw_bodies(scene, seen_from);
  m.draw_mirror_images(scene, seen_from);
  detail::compute_sea_background(seen_from, m.params, time_s, m.sea);
  m.compose_sea(key, exposure_gain(m.params.sea, m.seed, time_s), frame);
}

Frame RgbdRenderer::render(const Scene& scene, std::int64_t stamp_ns) {
  Frame frame;
  render(scene, stamp_ns, frame);
  return frame;
}

}  // namespace helmsman::camera
