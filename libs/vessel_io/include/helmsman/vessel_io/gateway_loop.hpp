#pragma once
// One step of the vessel gateway, pure: the latest thruster command (and when it came),
// what the boat sent since the last step and the time in; the reference to send, the vessel
// state to publish and counted faults out. Either backend feeds it: `serial` passes the
// firmware's lines and the receiver's NMEA sentences, `ros2` the lab's topics decoded
// (telemetry numbers, fixes from NavSatFix, yaw, Imu yaw rate) and the bad samples it
// refused; the rules below are the same for both.
//
// Safety rules (each counted):
// - a command older than command_timeout_s, or with a non-finite field, puts an explicit
//   zero reference (propellers and bow 0, angles held) on the wire in that step: the
//   caller steps at least every reference_period_s, so within one period, not after the
//   firmware's own 4 s;
// - the reference is re-sent every reference_period_s and at once after a firmware reset;
// - a fix that is stale, without position, ranked below min_fix, above max_hdop or a jump
//   is not used; with no usable fix for fix_timeout_s the state's position (and velocity)
//   is marked invalid, so control's failsafe holds;
// - no heading sample for telemetry_timeout_s (telemetry without IMU, or no yaw with the yaw
//   source): heading marked invalid.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "helmsman/vessel_io/firmware_protocol.hpp"
#include "helmsman/vessel_io/local_frame.hpp"
#include "helmsman/vessel_io/nav_estimator.hpp"
#include "helmsman/vessel_io/nmea.hpp"

namespace helmsman::vessel_io {

// Where the heading comes from: the magnetometer in the firmware's telemetry, or the yaw
// estimate the lab's ROS 2 bridge publishes (ros2 backend only).
enum class HeadingSource { kMagnetometer, kYaw };
std::optional<HeadingSource> parse_heading_source(std::string_view text);  // magnetometer | yaw

struct GatewayParams {
  FieldOrder field_order = FieldOrder::kPortFirst;
  double reference_period_s = 0.05;  // reference re-sent at least this often [s]
  double command_timeout_s = 0.25;   // older command -> zero reference [s]
  ReferenceLimits limits;
  DeadBands dead_bands;
  Datum datum;
  double fix_timeout_s = 1.0;       // no usable fix this long -> position invalid [s]
  FixRank min_fix = FixRank::kGps;  // fixes ranked below are poor (rtk_fixed: RTK only)
  double max_hdop = 5.0;            // [-]
  // A fix whose UTC time is further than this from now is stale [s]; 0 = not checked (a
  // boat computer without a synchronised clock).
  double max_fix_age_s = 2.0;
  double max_speed_mps = 3.0;        // a fix implying more than this from the last one is a jump
  double jump_floor_m = 0.5;         // ... unless it is closer than this [m]
  double telemetry_timeout_s = 0.5;  // [s]
  HeadingSource heading_source = HeadingSource::kMagnetometer;
  ImuAxes imu_axes = ImuAxes::kZUp;  // the firmware's BNO055 vectors, board flat
  double heading_offset_rad = 0.0;   // magnetometer (or yaw) -> true heading calibration [rad]
  double heading_std_rad = 0.02;     // reported 1-sigma heading error [rad]
  NavEstimatorParams estimator;
};

// Counted events; names (to_string) are the heartbeat diagnostics' names.
enum class GatewayEvent : int {
  kLineTooLong,
  kLineBinaryNoise,
  kLineWrongFieldCount,
  kLineNotANumber,
  kLineUnexpected,
  kFirmwareError,
  kFirmwareWarning,
  kFirmwareReset,
  kTelemetryLost,
  kTelemetryWithoutImu,
  kCommandStale,
  kCommandNonFinite,
  kCommandInDeadBand,
  kCommandClamped,
  kNmeaTooLong,
  kNmeaNoStart,
  kNmeaMissingChecksum,
  kNmeaBadChecksum,
  kNmeaMalformed,
  kFixNone,
  kFixPoor,
  kFixStaleTime,
  kFixJump,
  kFixLost,
  // Bad samples on the lab's ROS 2 topics (ros2 backend), refused before the loop.
  kNavSatFixNonFinite,
  kTelemetryWrongLength,
  kTelemetryNonFinite,
  kYawInvalid,
  kImuInvalid,
  // A lab node publishes on the priority channel: the bridge ignores our references for 3 s.
  kOperatorOverride,
  kCount
};
inline constexpr std::size_t kGatewayEventCount = static_cast<std::size_t>(GatewayEvent::kCount);
const char* to_string(GatewayEvent e);
// Warn-level events are faults of the input; the others are informative.
bool is_fault(GatewayEvent e);

struct TimedText {
  std::int64_t received_ns = 0;
  std::string text;  // one line / sentence without its line end
};

struct TimedTelemetry {
  std::int64_t received_ns = 0;
  Telemetry telemetry;
};

struct TimedFix {
  std::int64_t received_ns = 0;
  Gga fix;  // a GGA, or the equivalent of a NavSatFix (ros2::to_gga)
};

struct TimedValue {
  std::int64_t received_ns = 0;
  double value = 0.0;
};

struct GatewayInputs {
  std::optional<ActuatorSetpoint> command;  // the latest, however old
  std::int64_t command_received_ns = 0;
  bool command_is_new = false;             // arrived since the last step: write at once
  std::vector<TimedText> serial_lines;     // serial backend: the firmware's lines
  std::vector<TimedText> nmea_sentences;   // serial backend: the receiver's sentences
  std::vector<TimedTelemetry> telemetry;   // ros2 backend: the telemetry numbers
  std::vector<TimedFix> fixes;             // ros2 backend: NavSatFix as fixes
  std::vector<TimedValue> yaw_rad;         // ros2 backend: state/yaw [rad]
  std::vector<TimedValue> yaw_rate_radps;  // ros2 backend: Imu gyro z in the IMU axes [rad/s]
  // ros2 backend: refused samples and priority-channel references, counted here.
  std::vector<GatewayEvent> link_events;
  // UTC now [ns since the Unix epoch], for the fixes' UTC age; nullopt: now_ns is UTC. (The
  // node steps on a steady clock, which a clock adjustment cannot turn into a timeout.)
  std::optional<std::int64_t> utc_ns;
};

struct StateEstimate {
  std::int64_t stamp_ns = 0;
  double north_m = 0.0, east_m = 0.0, psi_rad = 0.0;
  double u_mps = 0.0, v_mps = 0.0, r_radps = 0.0;
  bool position_valid = false, heading_valid = false, velocity_valid = false,
       yaw_rate_valid = false;
  double position_std_m = 0.0, heading_std_rad = 0.0;
  double quality = 0.0;  // 0..1
};

struct GatewayStep {
  std::vector<std::string> lines;          // serial: to write to the device, in order
  std::optional<WireReference> reference;  // the same as values (ros2: the JointState)
  std::optional<StateEstimate> state;      // to publish (new fix, telemetry or validity)
  std::vector<GatewayEvent> events;        // counted in this step, in order
  bool zero_reference = false;             // what was written is the safe zero
};

class GatewayLoop {
 public:
  explicit GatewayLoop(const GatewayParams& p);
  GatewayStep step(std::int64_t now_ns, const GatewayInputs& in);
  // The zero reference, for the caller's shutdown and exception paths.
  WireReference zero_reference() const;
  std::string zero_reference_line() const {
    return format_reference(zero_reference(), p_.field_order);
  }
  std::uint64_t count(GatewayEvent e) const { return counts_[static_cast<std::size_t>(e)]; }
  const StateEstimate& last_state() const { return state_; }

 private:
  void note(GatewayStep& out, GatewayEvent e);
  void on_serial_line(GatewayStep& out, const TimedText& line);
  void on_telemetry(GatewayStep& out, std::int64_t t_ns, const Telemetry& t);
  void on_heading(std::int64_t t_ns, double psi_rad, std::optional<double> gyro_r);
  void on_sentence(GatewayStep& out, std::int64_t utc_ns, const TimedText& s);
  void on_gga(GatewayStep& out, std::int64_t utc_ns, std::int64_t t_ns, const Gga& g);
  bool is_jump(std::int64_t t_ns, const Ned& p);
  void write_reference(GatewayStep& out, std::int64_t now_ns, const GatewayInputs& in);
  bool refresh_state(std::int64_t now_ns);

  GatewayParams p_;
  LocalFrame frame_;
  NavEstimator estimator_;
  std::array<std::uint64_t, kGatewayEventCount> counts_{};
  // Command side.
  std::optional<WireReference> written_;
  std::int64_t written_ns_ = 0;
  bool command_stale_ = false;
  bool resend_ = false;  // firmware reset seen: send the reference now
  WireReference held_;   // last commanded angles, kept by the zero reference
  // Telemetry side.
  std::optional<double> arduino_clock_ms_;
  std::int64_t telemetry_ns_ = 0;
  bool telemetry_fresh_ = false;
  std::int64_t heading_ns_ = 0;
  bool heading_seen_ = false;
  std::optional<TimedValue> yaw_rate_;  // the latest Imu yaw rate (yaw source)
  // GNSS side.
  std::optional<double> last_fix_utc_s_;
  std::int64_t fix_ns_ = 0;
  bool fix_seen_ = false, fix_fresh_ = false;
  Ned last_fix_{};
  std::optional<Ned> jump_candidate_;
  std::int64_t jump_candidate_ns_ = 0;
  double hdop_ = 99.0;
  int quality_ = 0;
  StateEstimate state_;
};

}  // namespace helmsman::vessel_io
