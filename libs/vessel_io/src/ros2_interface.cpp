#include "helmsman/vessel_io/ros2_interface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace helmsman::vessel_io::ros2 {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// Entry i of a per-joint array that is empty or as long as the names.
std::optional<double> entry(const std::vector<double>& v, std::size_t i) {
  if (v.empty()) return std::nullopt;
  return v[i];
}

// Horizontal 1-sigma of an ENU covariance [m]; nullopt when unknown or not a variance.
std::optional<double> horizontal_sigma_m(const NavSatFix& f) {
  if (f.position_covariance_type == kCovarianceUnknown) return std::nullopt;
  const double var = std::max(f.position_covariance[0], f.position_covariance[4]);
  if (!std::isfinite(var) || var < 0.0) return std::nullopt;
  return std::sqrt(var);
}

int gga_quality(const NavSatFix& f, std::optional<double> sigma_m, double rtk_fixed_max_std_m) {
  switch (static_cast<NavSatStatus>(f.status)) {
    case NavSatStatus::kFix:
      return static_cast<int>(GgaQuality::kGps);
    case NavSatStatus::kSbasFix:
      return static_cast<int>(GgaQuality::kDgps);
    case NavSatStatus::kGbasFix:
      return static_cast<int>(sigma_m && *sigma_m <= rtk_fixed_max_std_m ? GgaQuality::kRtkFixed
                                                                         : GgaQuality::kRtkFloat);
    default:
      return static_cast<int>(GgaQuality::kNoFix);
  }
}

NavSatStatus status_of(int gga_quality) {
  switch (fix_rank(gga_quality)) {
    case FixRank::kGps:
      return NavSatStatus::kFix;
    case FixRank::kDgps:
      return NavSatStatus::kSbasFix;
    case FixRank::kRtkFloat:
    case FixRank::kRtkFixed:
      return NavSatStatus::kGbasFix;
    default:
      return NavSatStatus::kNoFix;
  }
}

}  // namespace

JointReference to_joint_reference(const WireReference& r) {
  JointReference j;
  j.name = {std::string(kStarboardPropeller), std::string(kPortPropeller),
            std::string(kBowPropeller), std::string(kStarboardAzimuth), std::string(kPortAzimuth)};
  j.velocity = {r.starboard_rpm, r.port_rpm, r.bow, kNan, kNan};
  j.position = {kNan, kNan, kNan, degrees_to_rad(r.starboard_angle_deg),
                degrees_to_rad(r.port_angle_deg)};
  return j;
}

JointApplied apply_joint_reference(const JointReference& j, const WireReference& held) {
  JointApplied out;
  out.reference = held;
  const std::size_t n = j.name.size();
  auto fits = [n](const std::vector<double>& v) { return v.empty() || v.size() == n; };
  if (!fits(j.position) || !fits(j.velocity)) return out;
  out.accepted = true;
  auto& w = out.reference;
  for (std::size_t i = 0; i < n; ++i) {
    const std::string_view name = j.name[i];
    const bool propeller =
        name == kStarboardPropeller || name == kPortPropeller || name == kBowPropeller;
    const bool azimuth = name == kStarboardAzimuth || name == kPortAzimuth;
    if (!propeller && !azimuth) {
      ++out.unknown_joints;
      continue;
    }
    const auto v = propeller ? entry(j.velocity, i) : entry(j.position, i);
    if (!v) continue;  // this message does not set that field
    if (!std::isfinite(*v)) {
      ++out.non_finite_values;
      continue;
    }
    if (name == kStarboardPropeller) w.starboard_rpm = *v;
    if (name == kPortPropeller) w.port_rpm = *v;
    if (name == kBowPropeller) w.bow = *v;
    // Clamped before the int conversion: a huge angle must not overflow it.
    if (azimuth) {
      const int deg = rad_to_whole_degrees(std::clamp(*v, -4.0, 4.0));
      (name == kStarboardAzimuth ? w.starboard_angle_deg : w.port_angle_deg) = deg;
    }
  }
  return out;
}

DecodedFix to_gga(const NavSatFix& f, double rtk_fixed_max_std_m) {
  DecodedFix out;
  Gga g;
  g.utc_s_of_day = std::fmod(static_cast<double>(f.stamp_ns) * 1e-9, 86400.0);
  if (g.utc_s_of_day < 0.0) g.utc_s_of_day += 86400.0;
  const auto sigma = horizontal_sigma_m(f);
  g.quality = gga_quality(f, sigma, rtk_fixed_max_std_m);
  if (g.quality != static_cast<int>(GgaQuality::kNoFix)) {
    const bool finite = std::isfinite(f.latitude_deg) && std::isfinite(f.longitude_deg) &&
                        std::isfinite(f.altitude_m) && std::abs(f.latitude_deg) <= 90.0 &&
                        std::abs(f.longitude_deg) <= 180.0 && std::abs(f.altitude_m) <= 10000.0;
    if (!finite) {
      out.fault = FixFault::kNonFinite;
      return out;
    }
    g.has_position = true;
    g.latitude_deg = f.latitude_deg;
    g.longitude_deg = f.longitude_deg;
    g.altitude_m = f.altitude_m;
    g.hdop = sigma ? *sigma / sigma_per_hdop_m(g.quality) : 1.0;
  }
  out.gga = g;
  return out;
}

NavSatFix to_navsatfix(const FixReport& r, std::int64_t utc_ns) {
  NavSatFix f;
  f.stamp_ns = utc_ns;
  f.status = static_cast<int>(status_of(r.quality));
  f.latitude_deg = r.latitude_deg;
  f.longitude_deg = r.longitude_deg;
  f.altitude_m = r.altitude_m;
  const double sigma = sigma_per_hdop_m(r.quality) * r.hdop;
  f.position_covariance = {sigma * sigma,      0.0, 0.0, 0.0, sigma * sigma, 0.0, 0.0, 0.0,
                           4.0 * sigma * sigma};
  f.position_covariance_type = kCovarianceApproximated;
  return f;
}

DecodedTelemetry decode_telemetry(const std::vector<float>& data) {
  DecodedTelemetry out;
  if (data.size() != kTelemetryFields) {
    out.fault = TelemetryFault::kWrongLength;
    return out;
  }
  std::array<double, kTelemetryFields> v{};
  for (std::size_t i = 0; i < kTelemetryFields; ++i) {
    if (!std::isfinite(data[i])) {
      out.fault = TelemetryFault::kNonFinite;
      return out;
    }
    v[i] = data[i];
  }
  out.telemetry = telemetry_from_fields(v);
  return out;
}

std::vector<float> encode_telemetry(const Telemetry& t) {
  std::vector<float> out;
  for (double v : telemetry_fields(t)) out.push_back(static_cast<float>(v));
  return out;
}

std::optional<double> usable_yaw(double yaw_rad) {
  if (!std::isfinite(yaw_rad) || std::abs(yaw_rad) > 2.0 * std::numbers::pi) return std::nullopt;
  return yaw_rad;
}

std::optional<double> usable_yaw_rate(double r) {
  if (!std::isfinite(r) || std::abs(r) > kMaxYawRateRadps) return std::nullopt;
  return r;
}

std::array<double, 4> yaw_quaternion(double psi_rad) {
  return {std::cos(0.5 * psi_rad), 0.0, 0.0, std::sin(0.5 * psi_rad)};
}

}  // namespace helmsman::vessel_io::ros2
