#include "helmsman/vessel_io/gateway_loop.hpp"

#include <cmath>

#include "helmsman/support/enum_table.hpp"

namespace helmsman::vessel_io {
namespace {

std::int64_t to_ns(double s) { return static_cast<std::int64_t>(std::llround(s * 1e9)); }

// Indexed by LineFault and NmeaFault; a fault without its own event is "unexpected" or
// "malformed".
constexpr std::array kLineEvents{GatewayEvent::kLineUnexpected,      GatewayEvent::kLineUnexpected,
                                 GatewayEvent::kLineTooLong,         GatewayEvent::kLineBinaryNoise,
                                 GatewayEvent::kLineWrongFieldCount, GatewayEvent::kLineNotANumber,
                                 GatewayEvent::kLineUnexpected};
static_assert(support::covers<LineFault::kUnexpected>(kLineEvents));
constexpr std::array kNmeaEvents{GatewayEvent::kNmeaMalformed,   GatewayEvent::kNmeaTooLong,
                                 GatewayEvent::kNmeaNoStart,     GatewayEvent::kNmeaMissingChecksum,
                                 GatewayEvent::kNmeaBadChecksum, GatewayEvent::kNmeaMalformed,
                                 GatewayEvent::kNmeaMalformed};
static_assert(support::covers<NmeaFault::kUnsupported>(kNmeaEvents));

GatewayEvent line_event(LineFault f) {
  return support::lookup(kLineEvents, f, GatewayEvent::kLineUnexpected);
}

GatewayEvent nmea_event(NmeaFault f) {
  return support::lookup(kNmeaEvents, f, GatewayEvent::kNmeaMalformed);
}

constexpr std::array<const char*, kGatewayEventCount> kEventNames = {
    "serial_line_too_long",
    "serial_line_binary_noise",
    "serial_line_wrong_field_count",
    "serial_line_not_a_number",
    "serial_line_unexpected",
    "firmware_error",
    "firmware_warning",
    "firmware_reset",
    "telemetry_lost",
    "telemetry_without_imu",
    "thruster_command_stale",
    "thruster_command_non_finite",
    "thruster_command_in_dead_band",
    "thruster_command_clamped",
    "nmea_too_long",
    "nmea_no_start",
    "nmea_missing_checksum",
    "nmea_bad_checksum",
    "nmea_malformed",
    "gnss_no_fix",
    "gnss_poor_fix",
    "gnss_stale_time",
    "gnss_position_jump",
    "gnss_fix_lost",
    "navsatfix_non_finite",
    "telemetry_wrong_length",
    "telemetry_non_finite",
    "yaw_invalid",
    "imu_invalid",
    "operator_override",
};

}  // namespace

std::optional<HeadingSource> parse_heading_source(std::string_view t) {
  if (t == "magnetometer") return HeadingSource::kMagnetometer;
  if (t == "yaw") return HeadingSource::kYaw;
  return std::nullopt;
}

const char* to_string(GatewayEvent e) {
  const auto i = static_cast<std::size_t>(e);
  return i < kEventNames.size() ? kEventNames[i] : "unknown";
}

bool is_fault(GatewayEvent e) { return e != GatewayEvent::kCommandInDeadBand; }

GatewayLoop::GatewayLoop(const GatewayParams& p)
    : p_(p), frame_(p.datum), estimator_(p.estimator) {}

void GatewayLoop::note(GatewayStep& out, GatewayEvent e) {
  ++counts_[static_cast<std::size_t>(e)];
  out.events.push_back(e);
}

GatewayStep GatewayLoop::step(std::int64_t now_ns, const GatewayInputs& in) {
  GatewayStep out;
  const auto heading_before = heading_seen_ ? heading_ns_ : -1;
  const auto fix_before = fix_seen_ ? fix_ns_ : -1;
  const std::int64_t utc_ns = in.utc_ns.value_or(now_ns);
  for (const auto e : in.link_events) note(out, e);
  for (const auto& line : in.serial_lines) on_serial_line(out, line);
  for (const auto& s : in.nmea_sentences) on_sentence(out, utc_ns, s);
  // The bridge's Imu carries the firmware's gyro in the IMU's axes: clockwise in the body.
  for (const auto& r : in.yaw_rate_radps) {
    yaw_rate_ = TimedValue{r.received_ns, body_from_imu({0.0, 0.0, r.value}, p_.imu_axes)[2]};
  }
  for (const auto& t : in.telemetry) on_telemetry(out, t.received_ns, t.telemetry);
  if (p_.heading_source == HeadingSource::kYaw) {
    for (const auto& y : in.yaw_rad) {
      const bool gyro =
          yaw_rate_ && y.received_ns - yaw_rate_->received_ns <= to_ns(p_.telemetry_timeout_s);
      on_heading(y.received_ns, wrap_pi(y.value + p_.heading_offset_rad),
                 gyro ? std::optional(yaw_rate_->value) : std::nullopt);
    }
  }
  for (const auto& f : in.fixes) on_gga(out, utc_ns, f.received_ns, f.fix);
  bool changed = (heading_seen_ ? heading_ns_ : -1) != heading_before ||
                 (fix_seen_ ? fix_ns_ : -1) != fix_before;
  const bool telemetry_fresh =
      telemetry_ns_ > 0 && now_ns - telemetry_ns_ <= to_ns(p_.telemetry_timeout_s);
  if (telemetry_fresh_ && !telemetry_fresh) note(out, GatewayEvent::kTelemetryLost);
  telemetry_fresh_ = telemetry_fresh;
  const bool fix_fresh = fix_seen_ && now_ns - fix_ns_ <= to_ns(p_.fix_timeout_s);
  if (fix_fresh_ && !fix_fresh) note(out, GatewayEvent::kFixLost);
  fix_fresh_ = fix_fresh;
  write_reference(out, now_ns, in);
  changed |= refresh_state(now_ns);
  if (changed) out.state = state_;
  return out;
}

void GatewayLoop::on_serial_line(GatewayStep& out, const TimedText& line) {
  const BoatLine b = parse_boat_line(line.text);
  switch (b.kind) {
    case LineKind::kTelemetry:
      on_telemetry(out, line.received_ns, b.telemetry);
      return;
    case LineKind::kFirmwareError:
      note(out, GatewayEvent::kFirmwareError);
      return;
    case LineKind::kWarning:
      note(out, GatewayEvent::kFirmwareWarning);
      return;
    case LineKind::kInfo:
      return;
    case LineKind::kBad:
      if (b.fault != LineFault::kEmpty) note(out, line_event(b.fault));
      return;
  }
}

void GatewayLoop::on_telemetry(GatewayStep& out, std::int64_t t_ns, const Telemetry& t) {
  // The Arduino clock going back is a restart: it has forgotten the reference.
  if (arduino_clock_ms_ && t.arduino_clock_ms < *arduino_clock_ms_) {
    note(out, GatewayEvent::kFirmwareReset);
    resend_ = true;
  }
  arduino_clock_ms_ = t.arduino_clock_ms;
  telemetry_ns_ = t_ns;
  if (!t.imu_present()) {
    note(out, GatewayEvent::kTelemetryWithoutImu);
    return;
  }
  if (p_.heading_source != HeadingSource::kMagnetometer) return;
  // In the body frame (z down): heading and yaw rate clockwise positive.
  const auto m = body_from_imu(t.magnetometer_ut, p_.imu_axes);
  const auto psi = magnetometer_heading(m[0], m[1], p_.heading_offset_rad);
  if (psi) on_heading(t_ns, *psi, body_from_imu(t.gyro_radps, p_.imu_axes)[2]);
}

void GatewayLoop::on_heading(std::int64_t t_ns, double psi_rad, std::optional<double> gyro_r) {
  estimator_.on_heading(t_ns, psi_rad, gyro_r);
  heading_ns_ = t_ns;
  heading_seen_ = true;
}

void GatewayLoop::on_sentence(GatewayStep& out, std::int64_t utc_ns, const TimedText& s) {
  const NmeaSentence n = parse_nmea(s.text);
  if (n.fault == NmeaFault::kUnsupported) return;  // GSA, GSV, ...: not needed
  if (n.fault != NmeaFault::kNone) {
    note(out, nmea_event(n.fault));
    return;
  }
  if (const auto* g = std::get_if<Gga>(&n.data)) on_gga(out, utc_ns, s.received_ns, *g);
  // RMC and VTG are checked (checksum, fields) but the velocity comes from the fixes:
  // course over ground is undefined at the low speeds of a model tug.
}

void GatewayLoop::on_gga(GatewayStep& out, std::int64_t utc_ns, std::int64_t t_ns, const Gga& g) {
  if (fix_rank(g.quality) == FixRank::kUnusable || !g.has_position) {
    note(out, GatewayEvent::kFixNone);
    return;
  }
  if (fix_rank(g.quality) < p_.min_fix || g.hdop > p_.max_hdop) {
    note(out, GatewayEvent::kFixPoor);
    return;
  }
  const double now_s_of_day = std::fmod(static_cast<double>(utc_ns) * 1e-9, 86400.0);
  const bool old = p_.max_fix_age_s > 0.0 && std::abs(time_of_day_difference_s(
                                                 now_s_of_day, g.utc_s_of_day)) > p_.max_fix_age_s;
  const bool repeated =
      last_fix_utc_s_ && time_of_day_difference_s(g.utc_s_of_day, *last_fix_utc_s_) <= 0.0;
  if (old || repeated) {
    note(out, GatewayEvent::kFixStaleTime);
    return;
  }
  // Measured when its UTC says, not when it arrived: the receiver and the link add ~0.1 s,
  // 6 cm at the tug's speed. Only with the UTC check on (a clock to compare with).
  const double age_s = time_of_day_difference_s(now_s_of_day, g.utc_s_of_day);
  if (p_.max_fix_age_s > 0.0 && age_s > 0.0) t_ns -= to_ns(age_s);
  const Ned p = frame_.to_ned({g.latitude_deg, g.longitude_deg, g.altitude_m});
  if (is_jump(t_ns, p)) {
    note(out, GatewayEvent::kFixJump);
    return;
  }
  last_fix_utc_s_ = g.utc_s_of_day;
  estimator_.on_fix(t_ns, p.north_m, p.east_m);
  last_fix_ = p;
  fix_ns_ = t_ns;
  fix_seen_ = true;
  hdop_ = g.hdop;
  quality_ = g.quality;
}

// A fix further from the last one than the vessel can go is held back as a candidate; the
// next fix that agrees with the candidate (not with the old track) restarts the track there,
// so a real relocation is accepted after one fix instead of being refused for ever.
bool GatewayLoop::is_jump(std::int64_t t_ns, const Ned& p) {
  auto implausible = [&](const Ned& from, std::int64_t from_ns) {
    const double dt = std::max(0.0, static_cast<double>(t_ns - from_ns) * 1e-9);
    const double d = std::hypot(p.north_m - from.north_m, p.east_m - from.east_m);
    return d > std::max(p_.jump_floor_m, p_.max_speed_mps * dt);
  };
  if (!fix_seen_ || !implausible(last_fix_, fix_ns_)) {
    jump_candidate_.reset();
    return false;
  }
  if (jump_candidate_ && !implausible(*jump_candidate_, jump_candidate_ns_)) {
    jump_candidate_.reset();
    estimator_.reset_position();
    return false;
  }
  jump_candidate_ = p;
  jump_candidate_ns_ = t_ns;
  return true;
}

void GatewayLoop::write_reference(GatewayStep& out, std::int64_t now_ns, const GatewayInputs& in) {
  const bool finite = in.command && in.command->finite();
  if (in.command && !finite && in.command_is_new) note(out, GatewayEvent::kCommandNonFinite);
  const bool fresh = in.command && now_ns - in.command_received_ns <= to_ns(p_.command_timeout_s);
  const bool usable = finite && fresh;
  if (in.command && finite && !fresh && !command_stale_) note(out, GatewayEvent::kCommandStale);
  command_stale_ = in.command && finite && !fresh;

  WireReference want = zero_reference();
  if (usable) {
    const EncodedReference e = encode(*in.command, p_.limits, p_.dead_bands);
    if (in.command_is_new && e.in_dead_band > 0) note(out, GatewayEvent::kCommandInDeadBand);
    if (in.command_is_new && e.clamped > 0) note(out, GatewayEvent::kCommandClamped);
    want = e.wire;
    held_ = e.wire;
  }
  const bool due = !written_ || now_ns - written_ns_ >= to_ns(p_.reference_period_s) ||
                   (in.command_is_new && usable) || want != *written_ || resend_;
  if (!due) return;
  out.lines.push_back(format_reference(want, p_.field_order));
  out.reference = want;
  out.zero_reference = !usable;
  written_ = want;
  written_ns_ = now_ns;
  resend_ = false;
}

// Validity from freshness; true when anything the subscribers see has changed validity.
bool GatewayLoop::refresh_state(std::int64_t now_ns) {
  StateEstimate s;
  s.stamp_ns = now_ns;
  const bool position = fix_fresh_ && estimator_.has_position();
  // A heading sample is fresh only while its source (telemetry with IMU, or yaw) is.
  const bool heading = heading_seen_ && now_ns - heading_ns_ <= to_ns(p_.telemetry_timeout_s);
  s.position_valid = position;
  s.heading_valid = heading;
  s.yaw_rate_valid = heading;
  s.velocity_valid = position && heading && estimator_.has_velocity();
  // The position at now: the last fix's estimate carried on with the estimated velocity.
  const double since_fix_s =
      estimator_.has_velocity() ? std::max(0.0, static_cast<double>(now_ns - fix_ns_) * 1e-9) : 0.0;
  s.north_m = estimator_.north_m() + estimator_.velocity_north_mps() * since_fix_s;
  s.east_m = estimator_.east_m() + estimator_.velocity_east_mps() * since_fix_s;
  s.psi_rad = estimator_.psi_rad();
  s.r_radps = estimator_.r_radps();
  const double c = std::cos(s.psi_rad), sn = std::sin(s.psi_rad);
  const double vn = estimator_.velocity_north_mps(), ve = estimator_.velocity_east_mps();
  s.u_mps = c * vn + sn * ve;
  s.v_mps = -sn * vn + c * ve;
  s.position_std_m = sigma_per_hdop_m(quality_) * hdop_;
  s.heading_std_rad = p_.heading_std_rad;
  s.quality = 0.5 * (position ? 1.0 : 0.0) + 0.5 * (heading ? 1.0 : 0.0);
  const bool validity_changed = s.position_valid != state_.position_valid ||
                                s.heading_valid != state_.heading_valid ||
                                s.velocity_valid != state_.velocity_valid;
  state_ = s;
  return validity_changed;
}

WireReference GatewayLoop::zero_reference() const {
  WireReference z = held_;
  z.port_rpm = z.starboard_rpm = z.bow = 0.0;
  return z;
}

}  // namespace helmsman::vessel_io
