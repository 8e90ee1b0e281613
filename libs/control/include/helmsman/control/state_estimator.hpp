#pragma once
// State estimator between the sensor model and the trackers. Raw GNSS velocity (2 cm/s
// noise at 0.2 m/s) rotated into the body frame gives a sideslip v that is mostly noise,
// and raw heading noise goes straight through the autopilot's high-frequency gain. Two
// small Kalman filters fix both:
//  - heading [psi, r]: constant yaw rate driven by white yaw acceleration, measured psi and
//    r (the gyro is much better than differentiating psi: a complementary blend);
//  - position/velocity per NED axis [p, v]: constant body velocity (the NED velocity is
//    rotated with the estimated yaw rate in the prediction, so turns do not lag), white
//    acceleration, measured p and v; the GNSS latency is compensated in the measurement
//    model (a fix taken L ago sees p - v L).
// With the hull and the force the commands produce (set_tau) the prediction integrates the
// 3-DOF model instead of holding the body velocity. Both axes share one covariance (same sensor,
// same model: the rotation leaves it unchanged). Body u, v come from the filtered NED velocity and
// filtered heading. Pure: time is passed in. A sample identical to the previous one is a held
// sample (the control rate is above the sensor rates), not new information: only the prediction
// runs.

#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "helmsman/vessel/fossen_model.hpp"
#include "helmsman/vessel/params.hpp"

namespace helmsman::control {

struct StateEstimatorParams {
  bool enabled = true;
  double position_noise_m = 0.02;       // GNSS position 1-sigma per axis [m]
  double velocity_noise_mps = 0.02;     // GNSS velocity 1-sigma per axis [m/s]
  double gnss_latency_s = 0.1;          // measurement instant to release [s]
  double heading_noise_rad = 0.01;      // heading 1-sigma [rad]
  double yaw_rate_noise_radps = 0.005;  // gyro 1-sigma [rad/s]
  double heading_latency_s = 0.02;      // [s]
  // Process noise, tuned on the paper-like track with the sensor model (helmsman-ctltool
  // track --measured): white acceleration per NED axis [m^2/s^3] and yaw acceleration
  // [rad^2/s^3] the model leaves unexplained. Kinematic (no tau known): the PID's turns.
  double acceleration_psd_m2ps3 = 3e-4;
  double yaw_acceleration_psd_rad2ps3 = 2e-4;
  // Model-aided (set_tau, the default in the ControlLoop and the tracking case): the 3-DOF
  // model driven by the commanded thrust explains most of the motion, so the filter can
  // trust it far more; this is what brings the PID under target (a kinematic model either
  // passes the noise or lags the turns).
  double model_acceleration_psd_m2ps3 = 3e-5;
  double model_yaw_acceleration_psd_rad2ps3 = 2e-5;
  double reset_after_s = 1.0;  // no measurement this long: restart from the next one [s]
};

// Noise and latency from the vessel's sensor model, the process noise at its defaults.
StateEstimatorParams estimator_params(const vessel::SensorParams& sensors);

class StateEstimator {
 public:
  // With a hull, the prediction uses the 3-DOF model driven by set_tau's force.
  explicit StateEstimator(const StateEstimatorParams& p,
                          const std::optional<vessel::HullParams>& hull = std::nullopt);
  // The force applied from now on [N, N, N m] (body frame); nullopt: unknown (kinematic).
  void set_tau(const std::optional<Eigen::Vector3d>& tau) { tau_ = tau; }
  // `measured`: the sensor state as the trackers would see it (body velocity from the
  // GNSS velocity rotated by the measured heading). Returns the estimate at now_ns.
  vessel::VesselState update(std::int64_t now_ns, const vessel::VesselState& measured);
  void reset();
  const StateEstimatorParams& params() const { return p_; }

 private:
  void predict(double dt_s);
  void start(std::int64_t now_ns, const vessel::VesselState& m);
  vessel::VesselState estimate() const;

  StateEstimatorParams p_;
  bool started_ = false;
  std::int64_t last_ns_ = 0;
  std::int64_t last_measurement_ns_ = 0;
  // Mean: position (x, y) with NED velocity (vn, ve); heading with yaw rate.
  Eigen::Vector2d pos_ = Eigen::Vector2d::Zero(), vel_ = Eigen::Vector2d::Zero();
  double psi_ = 0.0, r_ = 0.0;
  Eigen::Matrix2d p_pos_ = Eigen::Matrix2d::Identity();  // [p, v] covariance, per axis
  Eigen::Matrix2d p_psi_ = Eigen::Matrix2d::Identity();  // [psi, r] covariance
  std::optional<vessel::VesselState> last_raw_;
  std::optional<vessel::FossenModel> model_;
  std::optional<Eigen::Vector3d> tau_;
};

}  // namespace helmsman::control
