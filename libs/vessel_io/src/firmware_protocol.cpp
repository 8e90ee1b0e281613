#include "helmsman/vessel_io/firmware_protocol.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "helmsman/support/enum_table.hpp"
#include "text.hpp"

namespace helmsman::vessel_io {

std::optional<FieldOrder> parse_field_order(std::string_view t) {
  if (t == "port_first") return FieldOrder::kPortFirst;
  if (t == "starboard_first") return FieldOrder::kStarboardFirst;
  return std::nullopt;
}

const char* to_string(FieldOrder o) {
  return o == FieldOrder::kPortFirst ? "port_first" : "starboard_first";
}

const char* to_string(LineFault f) {
  constexpr std::array kNames{
      "none",         "empty",     "too_long", "binary_noise", "wrong_field_count",
      "not_a_number", "unexpected"};
  static_assert(support::covers<LineFault::kUnexpected>(kNames));
  return support::lookup(kNames, f, "unknown");
}

std::string format_reference(const WireReference& r, FieldOrder order) {
  const bool port_first = order == FieldOrder::kPortFirst;
  char buf[128];
  std::snprintf(buf, sizeof buf, "r%.1f;%.1f;%.3f;%d;%d\n",
                port_first ? r.port_rpm : r.starboard_rpm,
                port_first ? r.starboard_rpm : r.port_rpm, r.bow,
                port_first ? r.port_angle_deg : r.starboard_angle_deg,
                port_first ? r.starboard_angle_deg : r.port_angle_deg);
  return buf;
}

std::optional<WireReference> parse_reference(std::string_view line, FieldOrder order,
                                             std::string& error) {
  if (!line.empty() && line.back() == '\n') line.remove_suffix(1);
  line = text::strip_cr(line);
  if (line.size() > kMaxLineBytes) {
    error = "line too long";
    return std::nullopt;
  }
  if (line.empty() || line.front() != 'r') {
    error = "not a reference";
    return std::nullopt;
  }
  const auto f = text::split(line.substr(1), ';');
  if (f.size() != 5) {
    error = "reference needs exactly 4 ';' (got " + std::to_string(f.size() - 1) + ")";
    return std::nullopt;
  }
  const auto a = text::number(f[0]), b = text::number(f[1]), bow = text::number(f[2]);
  const auto angle_a = text::integer(f[3]), angle_b = text::integer(f[4]);
  if (!a || !b || !bow || !angle_a || !angle_b) {
    error = "reference field is not a number (angles whole degrees)";
    return std::nullopt;
  }
  const bool port_first = order == FieldOrder::kPortFirst;
  WireReference r;
  r.port_rpm = port_first ? *a : *b;
  r.starboard_rpm = port_first ? *b : *a;
  r.bow = *bow;
  r.port_angle_deg = port_first ? *angle_a : *angle_b;
  r.starboard_angle_deg = port_first ? *angle_b : *angle_a;
  return r;
}

bool Telemetry::imu_present() const {
  auto all_minus_one = [](const std::array<double, 3>& v) {
    return std::all_of(v.begin(), v.end(), [](double x) { return x == -1.0; });
  };
  return !(all_minus_one(accelerometer_mps2) && all_minus_one(gyro_radps) &&
           all_minus_one(magnetometer_ut));
}

std::array<double, kTelemetryFields> telemetry_fields(const Telemetry& t) {
  return {t.reference_rpm_port,
          t.reference_rpm_starboard,
          t.bow_output,
          t.reference_angle_port_deg,
          t.reference_angle_starboard_deg,
          t.measured_rpm_port,
          t.measured_rpm_starboard,
          t.motor_output_port,
          t.motor_output_starboard,
          t.arduino_clock_ms,
          t.accelerometer_mps2[0],
          t.accelerometer_mps2[1],
          t.accelerometer_mps2[2],
          t.gyro_radps[0],
          t.gyro_radps[1],
          t.gyro_radps[2],
          t.magnetometer_ut[0],
          t.magnetometer_ut[1],
          t.magnetometer_ut[2],
          t.esc_signal_port,
          t.esc_signal_starboard};
}

Telemetry telemetry_from_fields(const std::array<double, kTelemetryFields>& f) {
  Telemetry t;
  t.reference_rpm_port = f[0];
  t.reference_rpm_starboard = f[1];
  t.bow_output = f[2];
  t.reference_angle_port_deg = f[3];
  t.reference_angle_starboard_deg = f[4];
  t.measured_rpm_port = f[5];
  t.measured_rpm_starboard = f[6];
  t.motor_output_port = f[7];
  t.motor_output_starboard = f[8];
  t.arduino_clock_ms = f[9];
  t.accelerometer_mps2 = {f[10], f[11], f[12]};
  t.gyro_radps = {f[13], f[14], f[15]};
  t.magnetometer_ut = {f[16], f[17], f[18]};
  t.esc_signal_port = f[19];
  t.esc_signal_starboard = f[20];
  return t;
}

namespace {

BoatLine bad(LineFault f) {
  BoatLine b;
  b.fault = f;
  return b;
}

BoatLine diagnostic(std::string_view line) {
  BoatLine b;
  const auto close = line.find(']');
  const std::string_view tag = close == std::string_view::npos ? line : line.substr(0, close + 1);
  if (tag == "[Error]") {
    b.kind = LineKind::kFirmwareError;
  } else if (tag == "[Warn]") {
    b.kind = LineKind::kWarning;
  } else {
    b.kind = LineKind::kInfo;  // [Info] and any other bracketed tag
  }
  std::string_view rest = close == std::string_view::npos ? "" : line.substr(close + 1);
  while (!rest.empty() && rest.front() == ' ') rest.remove_prefix(1);
  b.text = std::string(rest);
  return b;
}

BoatLine telemetry(std::string_view line) {
  const auto f = text::split(line.substr(2), ';');
  if (f.size() != kTelemetryFields) return bad(LineFault::kWrongFieldCount);
  std::array<double, kTelemetryFields> v{};
  for (std::size_t i = 0; i < kTelemetryFields; ++i) {
    const auto n = text::number(f[i]);
    if (!n) return bad(LineFault::kNotANumber);
    v[i] = *n;
  }
  BoatLine b;
  b.kind = LineKind::kTelemetry;
  b.telemetry = telemetry_from_fields(v);
  return b;
}

}  // namespace

std::string format_telemetry(const Telemetry& t) {
  std::string out = "t";
  char buf[32];
  for (double v : telemetry_fields(t)) {
    std::snprintf(buf, sizeof buf, ";%.3f", v);
    out += buf;
  }
  out += '\n';
  return out;
}

BoatLine parse_boat_line(std::string_view line) {
  line = text::strip_cr(line);
  if (line.empty()) return bad(LineFault::kEmpty);
  if (line.size() > kMaxLineBytes) return bad(LineFault::kTooLong);
  if (!text::printable(line)) return bad(LineFault::kBinaryNoise);
  if (line.front() == '[') return diagnostic(line);
  if (line.size() >= 2 && line[0] == 't' && line[1] == ';') return telemetry(line);
  return bad(LineFault::kUnexpected);
}

std::vector<std::string> LineAssembler::feed(std::string_view bytes) {
  std::vector<std::string> lines;
  for (const char c : bytes) {
    if (c == '\n') {
      if (!skipping_) lines.push_back(partial_);
      partial_.clear();
      skipping_ = false;
      continue;
    }
    if (skipping_) continue;
    partial_ += c;
    if (partial_.size() > kMaxLineBytes) {  // hand the cut line on, skip to the next '\n'
      lines.push_back(partial_);
      partial_.clear();
      skipping_ = true;
    }
  }
  return lines;
}

void LineAssembler::reset() {
  partial_.clear();
  skipping_ = false;
}

double rps_to_rpm(double rps) { return rps * 60.0; }
double rpm_to_rps(double rpm) { return rpm / 60.0; }
int rad_to_whole_degrees(double rad) {
  return static_cast<int>(std::lround(rad * 180.0 / std::numbers::pi));
}
double degrees_to_rad(double deg) { return deg * std::numbers::pi / 180.0; }

bool ActuatorSetpoint::finite() const {
  return std::isfinite(starboard_rps) && std::isfinite(starboard_angle_rad) &&
         std::isfinite(port_rps) && std::isfinite(port_angle_rad) && std::isfinite(bow);
}

namespace {

double clamp_counted(double v, double limit, int& clamped) {
  if (std::abs(v) <= limit) return v;
  ++clamped;
  return std::clamp(v, -limit, limit);
}

int angle_counted(double rad, int limit_deg, int& clamped) {
  // Clamp in radians first: a huge angle must not overflow the int conversion.
  const double limit_rad = degrees_to_rad(limit_deg);
  return std::clamp(
      rad_to_whole_degrees(clamp_counted(rad, limit_rad + 0.5 * std::numbers::pi / 180.0, clamped)),
      -limit_deg, limit_deg);
}

}  // namespace

EncodedReference encode(const ActuatorSetpoint& s, const ReferenceLimits& l, const DeadBands& d) {
  EncodedReference e;
  auto& w = e.wire;
  w.port_rpm = clamp_counted(rps_to_rpm(s.port_rps), l.max_rpm, e.clamped);
  w.starboard_rpm = clamp_counted(rps_to_rpm(s.starboard_rps), l.max_rpm, e.clamped);
  w.bow = clamp_counted(s.bow, l.max_bow, e.clamped);
  w.port_angle_deg = angle_counted(s.port_angle_rad, l.max_angle_deg, e.clamped);
  w.starboard_angle_deg = angle_counted(s.starboard_angle_rad, l.max_angle_deg, e.clamped);
  auto dead = [](double v, double band) { return v != 0.0 && std::abs(v) <= band; };
  e.in_dead_band = (dead(w.port_rpm, d.propeller_rpm) ? 1 : 0) +
                   (dead(w.starboard_rpm, d.propeller_rpm) ? 1 : 0) + (dead(w.bow, d.bow) ? 1 : 0);
  return e;
}

}  // namespace helmsman::vessel_io
