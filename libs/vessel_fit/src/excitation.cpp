#include "helmsman/vessel_fit/excitation.hpp"

#include <array>
#include <cmath>

#include "helmsman/vessel/simulator.hpp"
#include "helmsman/vessel_fit/record.hpp"

namespace helmsman::vessel_fit {
namespace {

// One leg of the manoeuvre: even-indexed azimuths at speed_even, odd ones at speed_odd,
// all at one angle.
struct Leg {
  double duration_s, speed_even_rps, speed_odd_rps, angle_rad, bow_pwm;
};

// Each leg excites what the fit needs: the surge steps thrust against mass and surge
// damping, the zig-zag sway and yaw, the differential legs each azimuth's coefficient on
// its own (through the yaw moment of its lever), the bow pulses the tunnel thruster, the
// tight turns the quadratic yaw damping at high yaw rate, the gentle turns and the
// coast-downs the linear yaw damping (at low yaw rate it dominates, with a time constant of
// some 20 s: without these legs d66 is off by 20-35 % on the sensor model).
constexpr std::array kLegs = {
    Leg{2.0, 0, 0, 0, 0},       Leg{15.0, 25, 25, 0, 0},   Leg{10.0, 40, 40, 0, 0},
    Leg{6.0, 30, 30, 0.5, 0},   Leg{6.0, 30, 30, -0.5, 0}, Leg{6.0, 30, 30, 0.5, 0},
    Leg{6.0, 30, 30, -0.5, 0},  Leg{10.0, 40, 10, 0, 0},   Leg{10.0, 10, 40, 0, 0},
    Leg{8.0, 15, 15, 0, 0.8},   Leg{8.0, 15, 15, 0, -0.8}, Leg{15.0, 40, 40, 1.0, 0},
    Leg{10.0, 40, 40, -1.0, 0}, Leg{8.0, 0, 0, 0, 0},      Leg{12.0, 15, 15, 0.3, 0},
    Leg{12.0, 15, 15, -0.3, 0}, Leg{10.0, 20, 20, 0.6, 0}, Leg{15.0, 0, 0, 0, 0},
};

double schedule_period_s() {
  double t = 0.0;
  for (const auto& leg : kLegs) t += leg.duration_s;
  return t;
}

const Leg& leg_at(double t_s) {
  double t = std::fmod(t_s, schedule_period_s());
  for (const auto& leg : kLegs) {
    if (t < leg.duration_s) return leg;
    t -= leg.duration_s;
  }
  return kLegs.back();
}

runfolder::TraceSample sample(double t_s, const vessel::VesselState& s) {
  runfolder::TraceSample out;
  out.t_s = t_s, out.x_m = s.x_m, out.y_m = s.y_m, out.psi_rad = s.psi_rad;
  out.u_mps = s.u_mps, out.v_mps = s.v_mps, out.r_radps = s.r_radps;
  out.mode = "open_loop";
  return out;
}

std::vector<std::optional<double>> actuator_row(const vessel::ThrusterCommand& c) {
  std::vector<std::optional<double>> row;
  for (const auto& a : c.azimuths) row.insert(row.end(), {a.speed_rps, a.angle_rad});
  row.emplace_back(c.bow_pwm);
  return row;
}

runfolder::RunInfo run_info(const vessel::VesselParams& p) {
  runfolder::RunInfo i;
  i.source = "lockstep";
  i.scenario = "excitation";
  i.start_x_m = 0.0, i.start_y_m = 0.0, i.start_psi_rad = 0.0;
  i.vessel_length_m = p.length_m, i.vessel_beam_m = p.beam_m;
  i.actuators = vessel::actuator_names(p);
  return i;
}

}  // namespace

vessel::ThrusterCommand excitation_command(const vessel::VesselParams& p, double t_s) {
  const Leg& leg = leg_at(t_s);
  vessel::ThrusterCommand c;
  for (std::size_t a = 0; a < p.azimuths.size(); ++a) {
    c.azimuths.push_back({a % 2 == 0 ? leg.speed_even_rps : leg.speed_odd_rps, leg.angle_rad});
  }
  c.bow_pwm = p.bow_thruster.present ? leg.bow_pwm : 0.0;
  return c;
}

runfolder::RunFolder excitation_run(const vessel::VesselParams& p, const ExcitationSettings& s) {
  runfolder::RunFolder f;
  f.run = run_info(p);
  f.actuators.names = f.run.actuators;
  vessel::VesselSimulator sim(p, {}, {}, s.seed);
  const auto period_ns = static_cast<std::int64_t>(std::llround(1e9 / s.control_rate_hz));
  const auto end_ns = static_cast<std::int64_t>(std::llround(s.duration_s * 1e9));
  for (std::int64_t t = 0; t <= end_ns; t += period_ns) {
    sim.advance_to(t);
    const double t_s = static_cast<double>(t) * 1e-9;
    const auto& m = sim.measured();
    if (!s.measured_state) {
      f.trace.push_back(sample(t_s, sim.truth()));
    } else if (m.position_valid && m.heading_valid) {
      f.trace.push_back(sample(t_s, vessel::from_measured(m)));
    }
    const vessel::ThrusterCommand c = excitation_command(p, t_s);
    sim.command(c);
    f.actuators.t_s.push_back(t_s);
    f.actuators.values.push_back(actuator_row(c));
  }
  f.present = {"trace", "actuators"};
  return f;
}

}  // namespace helmsman::vessel_fit
