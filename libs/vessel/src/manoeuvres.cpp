#include "helmsman/vessel/manoeuvres.hpp"

#include <cmath>
#include <numbers>
#include <optional>

#include "trial.hpp"

namespace helmsman::vessel {
namespace {

constexpr double kPi = std::numbers::pi;

struct Sample {
  double t_s, change_rad, along_m, across_m;
};

// Position relative to the execute point in approach-course axes (across > 0 = starboard).
Sample sample(const VesselSimulator& sim, const VesselState& s0, double t0_s, double change) {
  const double dx = sim.truth().x_m - s0.x_m, dy = sim.truth().y_m - s0.y_m;
  const double c = std::cos(s0.psi_rad), s = std::sin(s0.psi_rad);
  return {static_cast<double>(sim.time_ns()) * 1e-9 - t0_s, change, c * dx + s * dy,
          -s * dx + c * dy};
}

// Linear interpolation between two samples at a heading change crossing `level`.
Sample crossing(const Sample& a, const Sample& b, double level) {
  const double f = (level - a.change_rad) / (b.change_rad - a.change_rad);
  auto lerp = [f](double x, double y) { return x + f * (y - x); };
  return {lerp(a.t_s, b.t_s), level, lerp(a.along_m, b.along_m), lerp(a.across_m, b.across_m)};
}

struct TurnMarks {
  std::optional<Sample> at90, at180, at360, at540;
};

void mark(TurnMarks& m, const Sample& prev, const Sample& cur) {
  auto hit = [&](std::optional<Sample>& slot, double deg) {
    const double level = deg * kPi / 180.0;
    if (!slot && cur.change_rad >= level) slot = crossing(prev, cur, level);
  };
  hit(m.at90, 90);
  hit(m.at180, 180);
  hit(m.at360, 360);
  hit(m.at540, 540);
}

}  // namespace

TurningCircleResult turning_circle(const VesselParams& p, const TurningCircleSettings& s) {
  VesselSimulator sim = trial::approach(p, {}, s.approach.surge_speed_rps, s.approach.settle_s, 1);
  TurningCircleResult res;
  res.approach_speed_mps = trial::speed_over_ground(sim.truth());
  const VesselState s0 = sim.truth();
  const double t0 = static_cast<double>(sim.time_ns()) * 1e-9;
  const std::int64_t end = sim.time_ns() + trial::seconds_to_ns(s.max_time_s);
  trial::HeadingUnwrapper unwrap(s0.psi_rad);
  sim.command(trial::steering_command(p, s.approach.surge_speed_rps, s.steering_rad));
  TurnMarks m;
  Sample prev = sample(sim, s0, t0, 0.0);
  while (sim.time_ns() < end && !m.at540) {
    sim.step();
    const Sample cur = sample(sim, s0, t0, unwrap(sim.truth().psi_rad) - s0.psi_rad);
    mark(m, prev, cur);
    prev = cur;
  }
  res.steady_speed_mps = trial::speed_over_ground(sim.truth());
  res.steady_yaw_rate_radps = sim.truth().r_radps;
  if (m.at90) {
    res.advance_m = m.at90->along_m;
    res.transfer_m = m.at90->across_m;
    res.time_to_90_s = m.at90->t_s;
  }
  if (m.at180) {
    res.tactical_diameter_m = m.at180->across_m;
    res.time_to_180_s = m.at180->t_s;
  }
  if (m.at360 && m.at540) {
    res.steady_diameter_m =
        std::hypot(m.at540->along_m - m.at360->along_m, m.at540->across_m - m.at360->across_m);
  }
  res.completed = m.at540.has_value();
  return res;
}

namespace {

// Zig-zag state: current steering sign, switch count, and the running heading peak.
struct ZigZagRun {
  double sign = 1.0;
  int switches = 0;
  double peak_rad = 0.0;  // extreme heading change since the last switch, in `sign` sense
  double switch_time_s = 0.0;
  double peak_time_s = 0.0;
};

}  // namespace

ZigZagResult zigzag(const VesselParams& p, const ZigZagSettings& s) {
  VesselSimulator sim = trial::approach(p, {}, s.approach.surge_speed_rps, s.approach.settle_s, 1);
  ZigZagResult res;
  res.approach_speed_mps = trial::speed_over_ground(sim.truth());
  const double psi0 = sim.truth().psi_rad;
  const double t0 = static_cast<double>(sim.time_ns()) * 1e-9;
  const std::int64_t end = sim.time_ns() + trial::seconds_to_ns(s.max_time_s);
  trial::HeadingUnwrapper unwrap(psi0);
  const double speed = s.approach.surge_speed_rps;
  sim.command(trial::steering_command(p, speed, s.steering_rad));
  ZigZagRun z;
  while (sim.time_ns() < end && z.switches < 3) {
    sim.step();
    const double t = static_cast<double>(sim.time_ns()) * 1e-9 - t0;
    const double change = unwrap(sim.truth().psi_rad) - psi0;
    // After a switch the heading keeps going the old way: track that excursion's peak.
    if (z.switches > 0 && -z.sign * change > z.peak_rad) {
      z.peak_rad = -z.sign * change;
      z.peak_time_s = t;
    }
    if (z.sign * change < s.switch_heading_rad) continue;
    if (z.switches == 1) res.first_overshoot_rad = z.peak_rad - s.switch_heading_rad;
    if (z.switches == 1) res.first_overshoot_time_s = z.peak_time_s - z.switch_time_s;
    if (z.switches == 2) res.second_overshoot_rad = z.peak_rad - s.switch_heading_rad;
    if (z.switches == 0) res.time_to_first_switch_s = t;
    z.sign = -z.sign;
    ++z.switches;
    z.peak_rad = -z.sign * change;
    z.switch_time_s = t;
    sim.command(trial::steering_command(p, speed, z.sign * s.steering_rad));
  }
  res.switches = z.switches;
  res.completed = z.switches >= 3;
  return res;
}

}  // namespace helmsman::vessel
