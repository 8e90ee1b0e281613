#include "helmsman/vessel_io/firmware_emulator.hpp"

#include <algorithm>
#include <cmath>

namespace helmsman::vessel_io {
namespace {

std::int64_t to_ns(double s) { return static_cast<std::int64_t>(std::llround(s * 1e9)); }

}  // namespace

std::optional<std::string> FirmwareEmulator::on_host_line(std::int64_t now_ns,
                                                          std::string_view line) {
  if (!booted_) reset(now_ns);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  if (line.empty()) return std::nullopt;
  // s;name;value / g;name / c;... are the firmware's other commands: acknowledged, no effect.
  if (line.size() >= 2 && (line[0] == 's' || line[0] == 'g' || line[0] == 'c') && line[1] == ';') {
    return "[Info] command '" + std::string(1, line[0]) + "' not emulated\n";
  }
  std::string error;
  const auto r = parse_reference(line, p_.field_order, error);
  if (!r) {
    ++errors_;
    return "[Error] " + error + "\n";
  }
  reference_ = r;
  reference_ns_ = now_ns;
  ++taken_;
  return std::nullopt;
}

bool FirmwareEmulator::watchdog_tripped(std::int64_t now_ns) const {
  return !reference_ || now_ns - reference_ns_ > to_ns(p_.watchdog_s);
}

WireReference FirmwareEmulator::output(std::int64_t now_ns) const {
  if (watchdog_tripped(now_ns)) return {};
  WireReference o = *reference_;
  auto rpm = [&](double v) {
    v = std::clamp(v, -p_.limits.max_rpm, p_.limits.max_rpm);
    return std::abs(v) <= p_.dead_bands.propeller_rpm ? 0.0 : v;
  };
  o.port_rpm = rpm(o.port_rpm);
  o.starboard_rpm = rpm(o.starboard_rpm);
  o.bow = std::clamp(o.bow, -p_.limits.max_bow, p_.limits.max_bow);
  if (std::abs(o.bow) <= p_.dead_bands.bow) o.bow = 0.0;
  o.port_angle_deg =
      std::clamp(o.port_angle_deg, -p_.limits.max_angle_deg, p_.limits.max_angle_deg);
  o.starboard_angle_deg =
      std::clamp(o.starboard_angle_deg, -p_.limits.max_angle_deg, p_.limits.max_angle_deg);
  return o;
}

Telemetry FirmwareEmulator::telemetry(std::int64_t now_ns, const FirmwareSensors& s) const {
  const WireReference o = output(now_ns);
  Telemetry t;
  t.reference_rpm_port = o.port_rpm;
  t.reference_rpm_starboard = o.starboard_rpm;
  t.bow_output = o.bow;
  t.reference_angle_port_deg = o.port_angle_deg;
  t.reference_angle_starboard_deg = o.starboard_angle_deg;
  t.measured_rpm_port = s.measured_rpm_port;
  t.measured_rpm_starboard = s.measured_rpm_starboard;
  auto motor = [&](double rpm) {
    return std::min(255.0, std::abs(rpm) / p_.limits.max_rpm * 255.0);
  };
  t.motor_output_port = motor(o.port_rpm);
  t.motor_output_starboard = motor(o.starboard_rpm);
  t.arduino_clock_ms = static_cast<double>((now_ns - boot_ns_) / 1'000'000);
  if (s.imu_enabled) {
    t.accelerometer_mps2 = s.accelerometer_mps2;
    t.gyro_radps = s.gyro_radps;
    t.magnetometer_ut = s.magnetometer_ut;
  }
  t.esc_signal_port = 1500.0 + 500.0 * o.port_rpm / p_.limits.max_rpm;
  t.esc_signal_starboard = 1500.0 + 500.0 * o.starboard_rpm / p_.limits.max_rpm;
  return t;
}

void FirmwareEmulator::reset(std::int64_t now_ns) {
  reference_.reset();
  boot_ns_ = now_ns;
  booted_ = true;
}

}  // namespace helmsman::vessel_io
