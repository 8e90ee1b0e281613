#pragma once
// Trajectory-tracking controllers behind one interface (the thing the service swaps by
// config): the analytical PID path follower and the MPC. Pure: time and the step are
// passed in, no clock is read; solve time is for the caller to measure.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>

#include "helmsman/control/heading_autopilot.hpp"
#include "helmsman/control/los_guidance.hpp"
#include "helmsman/control/mpc.hpp"
#include "helmsman/control/surge_speed.hpp"
#include "helmsman/control/thrust_allocator.hpp"
#include "helmsman/control/trajectory.hpp"
#include "helmsman/vessel/actuators.hpp"
#include "helmsman/vessel/fossen_model.hpp"

namespace helmsman::control {

struct ControlOutput {
  vessel::ThrusterCommand command;
  Eigen::Vector3d tau_demand = Eigen::Vector3d::Zero();    // N, N, N m (zero for PID steering)
  Eigen::Vector3d tau_residual = Eigen::Vector3d::Zero();  // demand the allocator could not meet
  double cross_track_m = 0.0;
  double along_track_lag_m = 0.0;  // reference ahead of the vessel along the path
  double heading_error_rad = 0.0;
  bool saturated = false;
  int solver_iterations = 0;
  bool solver_converged = true;
};

class TrackingController {
 public:
  virtual ~TrackingController() = default;
  virtual ControlOutput update(std::int64_t now_ns, const vessel::VesselState& state,
                               const Trajectory& trajectory, double dt_s) = 0;
  virtual void reset() = 0;
  virtual std::string name() const = 0;
};

// LOS guidance -> analytical heading autopilot on the stern azimuths (both at -delta, as
// the Nomoto model was identified) + surge-speed loop; with bow assist the bow thruster
// gives the yaw moment the azimuths cannot.
struct PidTrackerParams {
  LosParams los;
  HeadingAutopilotParams autopilot;
  SurgeSpeedParams speed;
  double design_propeller_rps = 20.0;  // propeller speed at which K was identified
  double max_gain_schedule = 3.0;      // steering scaled by (n_design / n)^2, capped
  double min_steering_rps = 3.0;       // below this (or reversing) the azimuths stay straight
  double speed_preview_s = 2.0;        // reference speed taken this far ahead (surge lag)
  double feedforward_preview_s = 3.0;  // turn-rate feedforward taken this far ahead (the
                                       // Nomoto lag T delays the yaw response)
  // Corner preview: planner paths have sharp corners the hull cannot turn at speed. The
  // speed set-point (after the timing correction) is capped by the largest angle between
  // the heading and the path direction within corner_preview_m ahead: down to
  // corner_speed_mps at 90 degrees or more, linearly from the speed loop's maximum at 0.
  // An absolute cap, so a lagging vessel still catches up once aligned. 0 m: off.
  double corner_preview_m = 1.5;
  // 0.05, not 0.1: turning off the start heading at 0.1 the PID crept 1 m into the paper's
  // first margin (the receding planner replans from where the vessel went).
  double corner_speed_mps = 0.05;
  // Bow assist: the autopilot's output delta is read as a yaw-moment demand, delta times
  // the moment per radian of the azimuths at design_propeller_rps (so the designed loop
  // gain holds); what the azimuths cannot give at their propeller speed and steering limit
  // (slow, setting off, saturated) is asked of the bow thruster. The autopilot may then
  // demand up to max_steering_rad plus the bow's moment. Moments from the vessel file.
  bool bow_assist = true;
  double azimuth_moment_nm_per_rad = 0.0;  // both azimuths, small angles, at design speed
  double bow_moment_nm_per_pwm = 0.0;      // bow thrust per PWM times its lever arm
  double bow_max_pwm = 0.0;
};
// Defaults from the vessel and the identified Nomoto model, designed for settling_time_s.
PidTrackerParams pid_tracker_params(const vessel::VesselParams& vessel, const NomotoModel& nomoto,
                                    double settling_time_s);

class PidTracker : public TrackingController {
 public:
  PidTracker(const PidTrackerParams& p, std::size_t azimuth_count);
  ControlOutput update(std::int64_t now_ns, const vessel::VesselState& state,
                       const Trajectory& trajectory, double dt_s) override;
  void reset() override;
  std::string name() const override { return "pid"; }

 private:
  PidTrackerParams p_;
  std::size_t azimuths_;
  LosGuidance los_;
  HeadingAutopilot autopilot_;
  SurgeSpeedController speed_;
};

struct MpcTrackerParams {
  MpcParams mpc;
  ThrustAllocatorParams allocator;
};
MpcTrackerParams mpc_tracker_params(const vessel::VesselParams& vessel);

// Reference for the MPC at now + k * step: timed positions, course as heading, body
// velocities from the reference speed and course rate.
std::vector<MpcReference> mpc_references(const Trajectory& trajectory, std::int64_t now_ns,
                                         double step_s, int steps);

class MpcTracker : public TrackingController {
 public:
  MpcTracker(const MpcTrackerParams& p, const vessel::HullParams& hull);
  ControlOutput update(std::int64_t now_ns, const vessel::VesselState& state,
                       const Trajectory& trajectory, double dt_s) override;
  void reset() override;
  std::string name() const override { return "mpc"; }
  const MpcSolution& last_solution() const { return last_; }

 private:
  MpcTrackerParams p_;
  ModelPredictiveController mpc_;
  ThrustAllocator allocator_;
  Eigen::Vector3d tau_prev_ = Eigen::Vector3d::Zero();
  MpcSolution last_;
};

}  // namespace helmsman::control
