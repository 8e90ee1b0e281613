#include "helmsman/vessel/sensors.hpp"

#include <cmath>

namespace helmsman::vessel {
namespace {

std::int64_t period_ns(double rate_hz) {
  return static_cast<std::int64_t>(std::llround(1e9 / rate_hz));
}
std::int64_t to_ns(double s) { return static_cast<std::int64_t>(std::llround(s * 1e9)); }

}  // namespace

SensorModel::SensorModel(const SensorParams& p, std::uint64_t seed)
    : p_(p),
      rng_(seed),
      gnss_period_ns_(period_ns(p.gnss.rate_hz)),
      heading_period_ns_(period_ns(p.heading.rate_hz)) {}

bool SensorModel::dropped(double probability) {
  return probability > 0.0 && uniform_(rng_) < probability;
}

void SensorModel::sample_gnss(std::int64_t t_ns, const VesselState& s) {
  if (dropped(p_.gnss.dropout_probability)) {
    ++out_.position_dropouts;
    return;
  }
  const double c = std::cos(s.psi_rad), sn = std::sin(s.psi_rad);
  const double pn = p_.gnss.position_noise_m, vn = p_.gnss.velocity_noise_mps;
  gnss_queue_.push_back({t_ns, s.x_m + pn * normal_(rng_), s.y_m + pn * normal_(rng_),
                         c * s.u_mps - sn * s.v_mps + vn * normal_(rng_),
                         sn * s.u_mps + c * s.v_mps + vn * normal_(rng_)});
}

void SensorModel::sample_heading(std::int64_t t_ns, const VesselState& s) {
  if (dropped(p_.heading.dropout_probability)) {
    ++out_.heading_dropouts;
    return;
  }
  const double psi = wrap_angle(s.psi_rad + p_.heading.heading_noise_rad * normal_(rng_));
  const double r = s.r_radps + p_.heading.yaw_rate_noise_radps * normal_(rng_);
  heading_queue_.push_back({t_ns, psi, r, 0.0, 0.0});
}

void SensorModel::release(std::int64_t now_ns) {
  const std::int64_t gnss_lat = to_ns(p_.gnss.latency_s), head_lat = to_ns(p_.heading.latency_s);
  while (!gnss_queue_.empty() && gnss_queue_.front().stamp_ns + gnss_lat <= now_ns) {
    const Fix& f = gnss_queue_.front();
    out_.position_stamp_ns = f.stamp_ns;
    out_.x_m = f.a;
    out_.y_m = f.b;
    out_.velocity_north_mps = f.c;
    out_.velocity_east_mps = f.d;
    ++out_.position_seq;
    gnss_queue_.pop_front();
  }
  while (!heading_queue_.empty() && heading_queue_.front().stamp_ns + head_lat <= now_ns) {
    const Fix& f = heading_queue_.front();
    out_.heading_stamp_ns = f.stamp_ns;
    out_.psi_rad = f.a;
    out_.r_radps = f.b;
    ++out_.heading_seq;
    heading_queue_.pop_front();
  }
}

const MeasuredState& SensorModel::step(std::int64_t now_ns, const VesselState& truth) {
  // Samples due between calls all see the current truth: call at >= the sensor rates.
  for (; next_gnss_ns_ <= now_ns; next_gnss_ns_ += gnss_period_ns_)
    sample_gnss(next_gnss_ns_, truth);
  for (; next_heading_ns_ <= now_ns; next_heading_ns_ += heading_period_ns_) {
    sample_heading(next_heading_ns_, truth);
  }
  release(now_ns);
  out_.position_valid =
      out_.position_seq > 0 && now_ns - out_.position_stamp_ns <= to_ns(p_.gnss.stale_after_s);
  out_.heading_valid =
      out_.heading_seq > 0 && now_ns - out_.heading_stamp_ns <= to_ns(p_.heading.stale_after_s);
  return out_;
}

VesselState from_measured(const MeasuredState& m) {
  const double c = std::cos(m.psi_rad), s = std::sin(m.psi_rad);
  return {m.x_m,
          m.y_m,
          m.psi_rad,
          c * m.velocity_north_mps + s * m.velocity_east_mps,
          -s * m.velocity_north_mps + c * m.velocity_east_mps,
          m.r_radps};
}

}  // namespace helmsman::vessel
