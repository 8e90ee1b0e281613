#pragma once
// The Tito Neri Arduino firmware's serial line protocol (115200 baud, lines ending in '\n'),
// both directions: reference lines `r<a>;<b>;<bow>;<angle_a>;<angle_b>` to the boat, 25 Hz
// telemetry `t;` + 21 numbers and `[Info]/[Warn]/[Error]` lines from it. Pure: text in,
// values out; no I/O. See docs/gateway.md for the facts this follows.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace helmsman::vessel_io {

// The firmware drops longer lines; so does the gateway (counted).
inline constexpr std::size_t kMaxLineBytes = 256;
inline constexpr std::size_t kTelemetryFields = 21;

// Order of the two propeller and two angle fields in a reference line. The firmware reads
// port first; the lab's 2024 ROS bridge writes starboard first. So it is a setting.
enum class FieldOrder { kPortFirst, kStarboardFirst };
std::optional<FieldOrder> parse_field_order(std::string_view text);  // port_first | starboard_first
const char* to_string(FieldOrder order);

// One reference as it goes on the wire.
struct WireReference {
  double port_rpm = 0.0;
  double starboard_rpm = 0.0;
  double bow = 0.0;  // bow thruster, normalised -1..1, + pushes to starboard
  int port_angle_deg = 0;
  int starboard_angle_deg = 0;
  bool operator==(const WireReference&) const = default;
};

// "r<a>;<b>;<bow>;<angle_a>;<angle_b>\n", rpm with 1 decimal, bow with 3.
std::string format_reference(const WireReference& r, FieldOrder order);

// The firmware's side: a host line that starts with 'r'. nullopt and `error` set when it is
// not exactly 5 numeric fields (angles whole numbers).
std::optional<WireReference> parse_reference(std::string_view line, FieldOrder order,
                                             std::string& error);

struct Telemetry {
  double reference_rpm_port = 0.0;
  double reference_rpm_starboard = 0.0;
  double bow_output = 0.0;  // -1..1
  double reference_angle_port_deg = 0.0;
  double reference_angle_starboard_deg = 0.0;
  double measured_rpm_port = 0.0;
  double measured_rpm_starboard = 0.0;
  double motor_output_port = 0.0;  // 0..255
  double motor_output_starboard = 0.0;
  double arduino_clock_ms = 0.0;                               // since the firmware started
  std::array<double, 3> accelerometer_mps2{-1.0, -1.0, -1.0};  // body x, y, z
  std::array<double, 3> gyro_radps{-1.0, -1.0, -1.0};          // body x, y, z
  std::array<double, 3> magnetometer_ut{-1.0, -1.0, -1.0};     // body x, y, z
  double esc_signal_port = 0.0;
  double esc_signal_starboard = 0.0;
  // With the IMU disabled the firmware sends -1 in all nine IMU fields.
  bool imu_present() const;
};

std::string format_telemetry(const Telemetry& t);  // "t;...\n"
// The 21 telemetry numbers in the firmware's order, and back (the lab's ROS 2 bridge
// publishes them as they come, as a Float32MultiArray).
std::array<double, kTelemetryFields> telemetry_fields(const Telemetry& t);
Telemetry telemetry_from_fields(const std::array<double, kTelemetryFields>& f);

// What a line from the boat was.
enum class LineKind { kTelemetry, kInfo, kWarning, kFirmwareError, kBad };
enum class LineFault {
  kNone,
  kEmpty,
  kTooLong,          // over kMaxLineBytes
  kBinaryNoise,      // a byte that is not printable ASCII
  kWrongFieldCount,  // `t;` with other than 21 numbers
  kNotANumber,       // a telemetry field that is not a finite number
  kUnexpected,       // neither `t;` nor a `[...]` diagnostic
};
const char* to_string(LineFault f);

struct BoatLine {
  LineKind kind = LineKind::kBad;
  LineFault fault = LineFault::kNone;
  Telemetry telemetry;  // kind == kTelemetry
  std::string text;     // diagnostics: the message after the tag
};
// One line without its '\n' (a trailing '\r' is ignored). Never throws.
BoatLine parse_boat_line(std::string_view line);

// Splits a byte stream into lines. A line that grows past kMaxLineBytes is cut there and
// handed on as it is (the parser then reports it too long); the rest up to '\n' is skipped.
class LineAssembler {
 public:
  std::vector<std::string> feed(std::string_view bytes);
  void reset();

 private:
  std::string partial_;
  bool skipping_ = false;
};

// Units between the model (rev/s, rad) and the wire (rpm, whole degrees).
double rps_to_rpm(double rps);
double rpm_to_rps(double rpm);
int rad_to_whole_degrees(double rad);  // rounded to the nearest degree
double degrees_to_rad(double deg);

// Where the firmware switches an actuator off.
struct DeadBands {
  double propeller_rpm = 480.0;  // |rpm| <= this: motor off
  double bow = 0.03;             // |bow| <= this: off
};

// Limits the gateway clamps to before writing.
struct ReferenceLimits {
  double max_rpm = 3600.0;  // 60 rev/s
  int max_angle_deg = 135;  // servo travel either side of straight aft
  double max_bow = 1.0;
};

// A command in model units (ThrusterCommand's layout).
struct ActuatorSetpoint {
  double starboard_rps = 0.0;
  double starboard_angle_rad = 0.0;
  double port_rps = 0.0;
  double port_angle_rad = 0.0;
  double bow = 0.0;
  bool finite() const;
};

struct EncodedReference {
  WireReference wire;
  int in_dead_band = 0;  // non-zero fields the firmware will switch off
  int clamped = 0;       // fields beyond the limits, clamped
};
// Model units -> wire reference; the setpoint must be finite.
EncodedReference encode(const ActuatorSetpoint& s, const ReferenceLimits& limits,
                        const DeadBands& dead_bands);

}  // namespace helmsman::vessel_io
