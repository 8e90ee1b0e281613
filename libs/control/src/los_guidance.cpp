#include "helmsman/control/los_guidance.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace helmsman::control {

LosGuidance::LosGuidance(const LosParams& p) : p_(p) {
  if (!(p.lookahead_m > 0.0)) throw std::invalid_argument("LOS lookahead_m must be > 0");
  if (p.integral_gain_per_s < 0.0) throw std::invalid_argument("LOS integral gain must be >= 0");
  if (!(p.lookahead_time_s >= 0.0))
    throw std::invalid_argument("LOS lookahead_time_s must be >= 0");
  if (!(p.tangent_preview_m >= 0.0) || !(p.tangent_preview_time_s >= 0.0) ||
      !(p.tangent_chord_m >= 0.0))
    throw std::invalid_argument("LOS tangent preview must be >= 0");
}

void LosGuidance::reset() {
  segment_ = 0;
  integral_m_ = 0.0;
  primed_ = false;
}

LosOutput LosGuidance::update(const Trajectory& path, double x, double y, double u, double v,
                              double dt) {
  const std::size_t first = primed_ ? segment_ - std::min(segment_, p_.search_back_segments) : 0;
  const std::size_t last = primed_ ? segment_ + p_.search_ahead_segments : path.segments();
  PathProjection pr = path.project(x, y, first, last);
  segment_ = pr.segment;
  primed_ = true;
  if (pr.along_m >= path.length_m() - 1e-9 && !path.empty()) {
    // Past the goal: continue along the final direction, so the along-track position
    // keeps growing and the speed loop can bring the vessel back.
    const auto& g = path.points().back();
    const double t = path.tangent_at(path.length_m());
    const double dx = x - g.x_m, dy = y - g.y_m;
    pr.along_m = path.length_m() + dx * std::cos(t) + dy * std::sin(t);
    pr.cross_m = -dx * std::sin(t) + dy * std::cos(t);
    pr.tangent_rad = t;
  }
  const double delta = std::max(p_.lookahead_m, p_.lookahead_time_s * std::abs(u));
  // ILOS (Borhaug et al.): the integral grows slower far from the path.
  const double e = pr.cross_m;
  integral_m_ =
      std::clamp(integral_m_ + dt * p_.integral_gain_per_s * delta * e / (delta * delta + e * e),
                 -p_.max_integral_m, p_.max_integral_m);
  LosOutput out;
  out.cross_track_m = e;
  out.along_m = pr.along_m;
  out.path_tangent_rad = pr.tangent_rad;
  const double preview = std::max(p_.tangent_preview_m, p_.tangent_preview_time_s * std::abs(u));
  const double ahead = pr.along_m + preview;
  const double tangent = p_.tangent_chord_m > 0.0 ? path.chord_direction(ahead - p_.tangent_chord_m,
                                                                         ahead + p_.tangent_chord_m)
                                                  : path.tangent_at(ahead);
  out.course_ref_rad = wrap_angle(tangent - std::atan((e + integral_m_) / delta));
  const double sideslip = u > p_.min_speed_for_sideslip_mps ? std::atan2(v, u) : 0.0;
  out.heading_ref_rad = wrap_angle(out.course_ref_rad - sideslip);
  return out;
}

}  // namespace helmsman::control
