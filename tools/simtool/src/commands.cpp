#include "commands.hpp"

#include <chrono>
#include <cmath>
#include <numbers>

#include "helmsman/vessel/simulator.hpp"

namespace helmsman::simtool {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr double kPaperK = 3.55, kPaperT = 1.67;

}  // namespace

nlohmann::json identify(const vessel::VesselParams& p, const vessel::IdentificationSettings& s,
                        std::ostream& text) {
  const vessel::IdentificationResult r = vessel::identify_nomoto(p, s);
  const auto& f = r.fit;
  text << "Nomoto identification, vessel " << p.name << ": steady surge at " << s.surge_speed_rps
       << " rev/s (" << r.surge_speed_mps << " m/s), step " << s.step_rad * kDeg
       << " deg on both azimuths, " << r.repetitions << " repetitions averaged, "
       << (s.sensor_noise ? "heading sensor with noise" : "true heading") << "\n"
       << "  K = " << f.k_per_s << " 1/s   T = " << f.t_s
       << " s   rms error = " << f.rms_error_rad * kDeg << " deg   (" << f.iterations
       << " LM iterations" << (f.converged ? "" : ", NOT converged") << ")\n"
       << "  paper: K = " << kPaperK << ", T = " << kPaperT << "\n";
  return {{"ok", f.converged},
          {"vessel", p.name},
          {"K", f.k_per_s},
          {"T", f.t_s},
          {"rms_error", f.rms_error_rad},
          {"units", {{"K", "1/s (rad/s per rad)"}, {"T", "s"}, {"rms_error", "rad"}}},
          {"iterations", f.iterations},
          {"converged", f.converged},
          {"surge_speed_mps", r.surge_speed_mps},
          {"surge_propeller_rps", s.surge_speed_rps},
          {"step_rad", s.step_rad},
          {"record_s", s.record_s},
          {"repetitions", r.repetitions},
          {"sensor_noise", s.sensor_noise},
          {"final_yaw_rate_radps", r.final_yaw_rate_radps},
          {"paper", {{"K", kPaperK}, {"T", kPaperT}}}};
}

nlohmann::json turning(const vessel::VesselParams& p, const vessel::TurningCircleSettings& s,
                       std::ostream& text) {
  const vessel::TurningCircleResult r = vessel::turning_circle(p, s);
  const double l = p.length_m;
  text << "Turning circle, vessel " << p.name << ", steering " << s.steering_rad * kDeg
       << " deg to starboard at " << r.approach_speed_mps << " m/s\n"
       << "  advance " << r.advance_m << " m (" << r.advance_m / l << " L)   transfer "
       << r.transfer_m << " m\n"
       << "  tactical diameter " << r.tactical_diameter_m << " m (" << r.tactical_diameter_m / l
       << " L)   steady diameter " << r.steady_diameter_m << " m\n"
       << "  steady speed " << r.steady_speed_mps << " m/s, yaw rate "
       << r.steady_yaw_rate_radps * kDeg << " deg/s; 90 deg at " << r.time_to_90_s
       << " s, 180 deg at " << r.time_to_180_s << " s"
       << (r.completed ? "" : "\n  NOT completed (540 deg not reached)") << "\n";
  return {{"ok", r.completed},
          {"manoeuvre", "turning"},
          {"vessel", p.name},
          {"steering_rad", s.steering_rad},
          {"approach_speed_mps", r.approach_speed_mps},
          {"advance_m", r.advance_m},
          {"transfer_m", r.transfer_m},
          {"tactical_diameter_m", r.tactical_diameter_m},
          {"steady_diameter_m", r.steady_diameter_m},
          {"advance_per_length", r.advance_m / l},
          {"tactical_diameter_per_length", r.tactical_diameter_m / l},
          {"steady_speed_mps", r.steady_speed_mps},
          {"steady_yaw_rate_radps", r.steady_yaw_rate_radps},
          {"time_to_90_s", r.time_to_90_s},
          {"time_to_180_s", r.time_to_180_s}};
}

nlohmann::json zigzag(const vessel::VesselParams& p, const vessel::ZigZagSettings& s,
                      std::ostream& text) {
  const vessel::ZigZagResult r = vessel::zigzag(p, s);
  text << "Zig-zag " << s.steering_rad * kDeg << "/" << s.switch_heading_rad * kDeg << ", vessel "
       << p.name << ", at " << r.approach_speed_mps << " m/s\n"
       << "  first overshoot " << r.first_overshoot_rad * kDeg << " deg   second overshoot "
       << r.second_overshoot_rad * kDeg << " deg\n"
       << "  initial turning time " << r.time_to_first_switch_s << " s, first overshoot after "
       << r.first_overshoot_time_s << " s"
       << (r.completed ? "" : "\n  NOT completed (heading did not come back)") << "\n";
  return {{"ok", r.completed},
          {"manoeuvre", "zigzag"},
          {"vessel", p.name},
          {"steering_rad", s.steering_rad},
          {"switch_heading_rad", s.switch_heading_rad},
          {"approach_speed_mps", r.approach_speed_mps},
          {"first_overshoot_rad", r.first_overshoot_rad},
          {"second_overshoot_rad", r.second_overshoot_rad},
          {"first_overshoot_deg", r.first_overshoot_rad * kDeg},
          {"second_overshoot_deg", r.second_overshoot_rad * kDeg},
          {"initial_turning_time_s", r.time_to_first_switch_s},
          {"first_overshoot_time_s", r.first_overshoot_time_s},
          {"switches", r.switches}};
}

// Wall-clock throughput of full simulator steps (this tool may read the clock; the cores
// never do).
nlohmann::json bench(const vessel::VesselParams& p, double seconds, std::ostream& text) {
  scenario::Environment env;
  env.wave_force_amplitude_n = 0.05;
  env.wave_moment_amplitude_nm = 0.01;
  vessel::VesselSimulator sim(p, env, {}, 1);
  sim.command({std::vector<vessel::AzimuthCommand>(p.azimuths.size(), {20.0, -0.3}), 0.2});
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  long steps = 0;
  double elapsed = 0.0;
  while (elapsed < seconds) {
    for (int i = 0; i < 10000; ++i) sim.step();
    steps += 10000;
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  }
  const double rate = static_cast<double>(steps) / elapsed;
  const double realtime = rate / p.integration_rate_hz;
  text << "Vessel model: " << rate << " steps/s on one core (" << realtime << "x real time at "
       << p.integration_rate_hz << " Hz)\n";
  return {{"ok", vessel::is_finite(sim.truth())},
          {"model_steps_per_s", rate},
          {"real_time_factor", realtime},
          {"integration_rate_hz", p.integration_rate_hz}};
}

}  // namespace helmsman::simtool
