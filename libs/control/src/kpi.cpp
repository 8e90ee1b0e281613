#include "helmsman/control/kpi.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

namespace helmsman::control {
namespace {

double segment_distance(const std::array<double, 2>& a, const std::array<double, 2>& b, double x,
                        double y) {
  const double dx = b[0] - a[0], dy = b[1] - a[1], l2 = dx * dx + dy * dy;
  const double w = l2 > 0.0 ? std::clamp(((x - a[0]) * dx + (y - a[1]) * dy) / l2, 0.0, 1.0) : 0.0;
  return std::hypot(x - a[0] - w * dx, y - a[1] - w * dy);
}

std::vector<double> detrended(const std::vector<double>& s) {
  const auto n = static_cast<double>(s.size());
  double st = 0, sy = 0, stt = 0, sty = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto t = static_cast<double>(i);
    st += t, sy += s[i], stt += t * t, sty += t * s[i];
  }
  const double den = n * stt - st * st;
  const double slope = den != 0.0 ? (n * sty - st * sy) / den : 0.0;
  const double icpt = (sy - slope * st) / n;
  std::vector<double> out(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) out[i] = s[i] - icpt - slope * static_cast<double>(i);
  return out;
}

}  // namespace

double total_variation(const std::vector<double>& s) {
  double tv = 0.0;
  for (std::size_t i = 1; i < s.size(); ++i) tv += std::abs(s[i] - s[i - 1]);
  return tv;
}

double dominant_frequency_hz(const std::vector<double>& signal, double dt) {
  if (signal.size() < 4 || !(dt > 0.0)) return 0.0;
  const std::vector<double> s = detrended(signal);
  const std::size_t n = s.size();
  double best = 0.0, best_f = 0.0, energy = 0.0;
  for (double v : s) energy += v * v;
  if (energy < 1e-18 * static_cast<double>(n)) return 0.0;
  for (std::size_t k = 1; k <= n / 2; ++k) {
    // Rotating phasor instead of sin/cos per sample.
    const std::complex<double> w =
        std::polar(1.0, -2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n));
    std::complex<double> ph = 1.0, acc = 0.0;
    for (double v : s) acc += v * ph, ph *= w;
    if (std::norm(acc) > best)
      best = std::norm(acc), best_f = static_cast<double>(k) / (static_cast<double>(n) * dt);
  }
  return best_f;
}

double signed_distance(const Polygon& poly, double x, double y) {
  if (poly.empty()) return std::numeric_limits<double>::infinity();
  double d = std::numeric_limits<double>::infinity();
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    d = std::min(d, segment_distance(poly[j], poly[i], x, y));
    const auto& a = poly[i];
    const auto& b = poly[j];
    if ((a[1] > y) != (b[1] > y) && x < (b[0] - a[0]) * (y - a[1]) / (b[1] - a[1]) + a[0]) {
      inside = !inside;
    }
  }
  return inside ? -d : d;
}

double heading_overshoot_pct(const std::vector<double>& psi, double final_rad) {
  if (psi.empty()) return 0.0;
  // Unwrap the record and express the target near the first sample's branch.
  std::vector<double> u(psi.size());
  u[0] = psi[0];
  for (std::size_t i = 1; i < psi.size(); ++i) u[i] = u[i - 1] + wrap_angle(psi[i] - psi[i - 1]);
  const double change = wrap_angle(final_rad - psi[0]);
  if (std::abs(change) < 1e-6) return 0.0;
  const double target = psi[0] + change;
  double beyond = 0.0;
  for (double v : u) beyond = std::max(beyond, std::copysign(1.0, change) * (v - target));
  return 100.0 * beyond / std::abs(change);
}

// Per turn of the reference: a span where its course rate keeps one sign above
// kTurnRate and which changes the course by at least kMinTurn (a corner, not the ripple of
// a refined plan); how far the heading swings past the reference's course from the turn's
// end until the next span begins, in % of the turn. No turn: the whole run as one step.
double turn_overshoot_pct(const RunLog& log, const Trajectory& ref) {
  constexpr double kTurnRate = 0.01;  // [rad/s]
  constexpr double kMinTurn = 0.17;   // [rad], 10 degrees
  constexpr double kMovingMps = 0.02;
  struct Span {
    std::size_t begin, end;
  };
  std::vector<Span> spans;
  std::vector<TrajectorySample> r;
  for (const auto& s : log.samples) r.push_back(ref.at_s(s.t_s));
  int sign = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const double rate = r[i].course_rate_radps;
    const int now = rate > kTurnRate ? 1 : rate < -kTurnRate ? -1 : 0;
    if (now != 0 && (now != sign || spans.back().end + 1 < i)) spans.push_back({i, i});
    if (now != 0) spans.back().end = i;
    sign = now;
  }
  double worst = 0.0;
  bool any = false;
  for (std::size_t t = 0; t < spans.size(); ++t) {
    const double c1 = r[spans[t].end].course_rad;
    const double change = wrap_angle(c1 - r[spans[t].begin].course_rad);
    if (std::abs(change) < kMinTurn) continue;
    any = true;
    const std::size_t stop = t + 1 < spans.size() ? spans[t + 1].begin : r.size();
    for (std::size_t i = spans[t].end; i < stop; ++i) {
      // A reference at rest (the goal held) has no course to overshoot.
      if (std::hypot(r[i].vx_mps, r[i].vy_mps) < kMovingMps) continue;
      // Past the reference's course at that instant (which may still drift on slowly).
      const double beyond =
          std::copysign(1.0, change) * wrap_angle(log.samples[i].psi_rad - r[i].course_rad);
      worst = std::max(worst, 100.0 * beyond / std::abs(change));
    }
  }
  if (any || r.empty()) return worst;
  std::vector<double> psi;
  for (const auto& s : log.samples) psi.push_back(s.psi_rad);
  return heading_overshoot_pct(psi, r.back().course_rad);
}

Kpis compute_kpis(const RunLog& log, const Trajectory& ref, const std::vector<Polygon>& obstacles,
                  const KpiSettings& st) {
  Kpis k;
  k.min_clearance_m = std::numeric_limits<double>::infinity();
  if (log.samples.empty() || ref.empty()) return k;
  const auto& goal = ref.points().back();
  const double t_end = log.samples.back().t_s;
  double ss_sum = 0.0, dev_sum = 0.0;
  int ss_n = 0;
  for (const auto& s : log.samples) {
    const double dev = ref.distance_to_path_m(s.x_m, s.y_m);
    k.max_path_deviation_m = std::max(k.max_path_deviation_m, dev);
    dev_sum += dev;
    for (const auto& o : obstacles) {
      k.min_clearance_m =
          std::min(k.min_clearance_m, signed_distance(o, s.x_m, s.y_m) - st.vessel_radius_m);
    }
    if (s.t_s >= t_end - st.steady_state_window_s) {
      ss_sum += std::hypot(s.x_m - goal.x_m, s.y_m - goal.y_m);
      ++ss_n;
    }
  }
  k.mean_path_deviation_m = dev_sum / static_cast<double>(log.samples.size());
  k.steady_state_error_m = ss_n ? ss_sum / ss_n : 0.0;
  k.obstacles_avoided = k.min_clearance_m > 0.0;
  k.heading_overshoot_pct = turn_overshoot_pct(log, ref);
  const double dt = log.samples.size() > 1 ? (log.samples.back().t_s - log.samples.front().t_s) /
                                                 static_cast<double>(log.samples.size() - 1)
                                           : 0.0;
  for (std::size_t a = 0; a < log.actuator_names.size(); ++a) {
    std::vector<double> sig;
    for (const auto& s : log.samples) sig.push_back(a < s.actuators.size() ? s.actuators[a] : 0.0);
    k.actuators.push_back(
        {log.actuator_names[a], total_variation(sig), dominant_frequency_hz(sig, dt)});
  }
  return k;
}

}  // namespace helmsman::control
