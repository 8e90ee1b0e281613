#include "helmsman/vessel_fit/record.hpp"

#include <algorithm>
#include <cmath>

#include "helmsman/vessel/fossen_model.hpp"

namespace helmsman::vessel_fit {
namespace {

// Set-point changes that count as excitation (a transient to learn the dynamics from).
constexpr double kMinSpeedStepRps = 1.0;
constexpr double kMinAngleStepRad = 0.05;
constexpr double kMinPwmStep = 0.05;
constexpr double kMinHeadingSpanRad = 0.17;  // ~10 deg: yaw damping observable

std::size_t column_of(const runfolder::ActuatorLog& log, const std::string& name) {
  const auto it = std::find(log.names.begin(), log.names.end(), name);
  return it == log.names.end() ? log.names.size()
                               : static_cast<std::size_t>(it - log.names.begin());
}

// Indices of the vessel's actuator columns in the log, in vessel::actuator_names order; the
// bow column may be absent (index = names.size()).
std::vector<std::size_t> column_indices(const runfolder::ActuatorLog& log,
                                        const vessel::VesselParams& p) {
  std::vector<std::size_t> idx;
  for (const auto& name : vessel::actuator_names(p)) {
    idx.push_back(column_of(log, name));
    if (idx.back() == log.names.size() && name != "bow_pwm") {
      throw FitInputError("actuators.csv has no column '" + name + "', an actuator of vessel '" +
                          p.name + "'");
    }
  }
  return idx;
}

void keep_known(const std::vector<std::optional<double>>& row, std::size_t col, double& value) {
  if (col < row.size() && row[col]) value = *row[col];
}

std::vector<CommandSample> commands_from(const runfolder::ActuatorLog& log,
                                         const vessel::VesselParams& p) {
  const auto idx = column_indices(log, p);
  std::vector<CommandSample> out;
  vessel::ThrusterCommand held;
  held.azimuths.resize(p.azimuths.size());
  for (std::size_t i = 0; i < log.t_s.size(); ++i) {
    const auto& row = log.values[i];
    for (std::size_t a = 0; a < p.azimuths.size(); ++a) {
      keep_known(row, idx[2 * a], held.azimuths[a].speed_rps);
      keep_known(row, idx[2 * a + 1], held.azimuths[a].angle_rad);
    }
    if (p.bow_thruster.present) keep_known(row, idx.back(), held.bow_pwm);
    out.push_back({log.t_s[i], held});
  }
  return out;
}

std::vector<PoseSample> poses_from(const std::vector<runfolder::TraceSample>& trace) {
  std::vector<PoseSample> out;
  for (const auto& s : trace) {
    if (!out.empty() && s.t_s <= out.back().t_s) continue;  // a repeated stamp adds nothing
    out.push_back({s.t_s, s.x_m, s.y_m, s.psi_rad, s.u_mps, s.v_mps, s.r_radps});
  }
  return out;
}

void mark_driven(ManoeuvreRecord& r) {
  const std::size_t n = r.commands.empty() ? 0 : r.commands.front().command.azimuths.size();
  r.azimuth_driven.assign(n, false);
  for (const auto& c : r.commands) {
    for (std::size_t a = 0; a < n; ++a) {
      if (c.command.azimuths[a].speed_rps != 0.0) r.azimuth_driven[a] = true;
    }
    if (c.command.bow_pwm != 0.0) r.bow_driven = true;
  }
}

bool set_point_changes(const ManoeuvreRecord& r) {
  const vessel::ThrusterCommand& first = r.commands.front().command;
  for (const auto& c : r.commands) {
    if (std::abs(c.command.bow_pwm - first.bow_pwm) >= kMinPwmStep) return true;
    for (std::size_t a = 0; a < first.azimuths.size(); ++a) {
      const auto &now = c.command.azimuths[a], &then = first.azimuths[a];
      if (std::abs(now.speed_rps - then.speed_rps) >= kMinSpeedStepRps ||
          std::abs(now.angle_rad - then.angle_rad) >= kMinAngleStepRad) {
        return true;
      }
    }
  }
  return false;
}

double heading_span_rad(const std::vector<PoseSample>& poses) {
  double lo = 0.0, hi = 0.0, unwrapped = 0.0;
  for (std::size_t i = 1; i < poses.size(); ++i) {
    unwrapped += vessel::wrap_angle(poses[i].psi_rad - poses[i - 1].psi_rad);
    lo = std::min(lo, unwrapped), hi = std::max(hi, unwrapped);
  }
  return hi - lo;
}

// Excitation: some thrust, a change of set-point (a transient to learn the dynamics from)
// and a turn (yaw damping is invisible on a straight course).
void check_excitation(const ManoeuvreRecord& r) {
  if (std::none_of(r.azimuth_driven.begin(), r.azimuth_driven.end(), [](bool d) { return d; })) {
    throw FitInputError("no excitation: no azimuth was ever commanded a propeller speed");
  }
  if (!set_point_changes(r)) {
    throw FitInputError(
        "no excitation: the set-points never change (by 1 rev/s, 0.05 rad or "
        "0.05 PWM)");
  }
  if (heading_span_rad(r.poses) < kMinHeadingSpanRad) {
    throw FitInputError(
        "no excitation: the heading never changes by 10 deg (no turn: yaw "
        "damping is not observable)");
  }
}

}  // namespace

ManoeuvreRecord record_from_run(const runfolder::RunFolder& run, const vessel::VesselParams& p,
                                std::size_t min_samples) {
  if (!run.has("trace")) throw FitInputError("the run folder has no trace.csv");
  if (!run.has("actuators")) throw FitInputError("the run folder has no actuators.csv");
  ManoeuvreRecord r;
  r.poses = poses_from(run.trace);
  if (r.poses.size() < min_samples) {
    throw FitInputError("trace.csv has " + std::to_string(r.poses.size()) +
                        " samples, a fit needs at least " + std::to_string(min_samples));
  }
  r.commands = commands_from(run.actuators, p);
  if (r.commands.empty()) throw FitInputError("actuators.csv has no rows");
  mark_driven(r);
  check_excitation(r);
  return r;
}

}  // namespace helmsman::vessel_fit
