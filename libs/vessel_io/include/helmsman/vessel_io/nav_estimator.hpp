#pragma once
// Velocity over ground and yaw rate from what the boat measures: alpha-beta filters on the
// NED position of each GNSS fix and on the (unwrapped) heading; the gyro's yaw rate is
// taken as it is when the IMU reports one. Heading from a yaw estimate, or from the
// magnetometer's horizontal components plus a calibration offset. Time is passed in.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace helmsman::vessel_io {

struct NavEstimatorParams {
  double position_gain = 0.5;  // alpha on each fix [-], (0, 1]
  double velocity_gain = 0.2;  // beta [-], (0, 2)
  double heading_gain = 0.6;   // alpha on each heading sample [-]
  double yaw_rate_gain = 0.2;  // beta on each heading sample [-]
  // Gap between fixes (or heading samples) after which the filter starts over [s].
  double restart_after_s = 1.0;
};

// The axes of the IMU's vectors (accelerometer, gyro, magnetometer) in the firmware's
// telemetry. The firmware sends the BNO055's raw vectors, in the chip's own right-handed
// frame with z out of its top: with the board flat, x forward, that is kZUp (x forward, y
// to port, z up; at rest the accelerometer reads +g, the gyro's z is anticlockwise). kZDown
// is the body frame itself (x forward, y starboard, z down). A board mounted with x aft is
// kZUp with a heading offset of pi (what the lab's ROS bridge adds).
enum class ImuAxes { kZUp, kZDown };
const char* to_string(ImuAxes a);
std::optional<ImuAxes> parse_imu_axes(std::string_view name);

// A vector in the IMU's axes in the body frame (x forward, y starboard, z down), and back
// (each mapping is its own inverse).
std::array<double, 3> body_from_imu(const std::array<double, 3>& v, ImuAxes axes);
std::array<double, 3> imu_from_body(const std::array<double, 3>& v, ImuAxes axes);

// Body frame x forward, y starboard, z down; the field points to magnetic north and down, so
// at heading psi m_x = B cos(psi), m_y = -B sin(psi). offset: magnetic -> true heading plus
// the sensor's mounting error [rad]. nullopt when the horizontal field is ~0.
std::optional<double> magnetometer_heading(double mx, double my, double offset_rad);

double wrap_pi(double rad);  // to [-pi, pi)

// A gyro yaw rate beyond this is not a measurement (a MEMS gyro's range, 2000 deg/s); the
// estimator then estimates the rate from the heading instead [rad/s].
inline constexpr double kMaxYawRateRadps = 35.0;

class NavEstimator {
 public:
  explicit NavEstimator(const NavEstimatorParams& p) : p_(p) {}
  void on_fix(std::int64_t t_ns, double north_m, double east_m);
  // gyro_r: the IMU's yaw rate (clockwise +) [rad/s], or nullopt to estimate it (so is a
  // non-finite one or one beyond kMaxYawRateRadps).
  void on_heading(std::int64_t t_ns, double psi_rad, std::optional<double> gyro_r);
  void reset_position() { fixes_ = 0; }

  bool has_position() const { return fixes_ > 0; }
  bool has_velocity() const { return fixes_ > 1; }
  bool has_heading() const { return headings_ > 0; }
  double north_m() const { return north_; }
  double east_m() const { return east_; }
  double velocity_north_mps() const { return vn_; }
  double velocity_east_mps() const { return ve_; }
  double psi_rad() const { return wrap_pi(psi_); }
  double r_radps() const { return r_; }

 private:
  NavEstimatorParams p_;
  int fixes_ = 0, headings_ = 0;
  std::int64_t fix_ns_ = 0, heading_ns_ = 0;
  double north_ = 0.0, east_ = 0.0, vn_ = 0.0, ve_ = 0.0;
  double psi_ = 0.0, r_ = 0.0;  // psi_ unwrapped
};

}  // namespace helmsman::vessel_io
