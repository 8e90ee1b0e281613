#include "helmsman/vessel_io/gateway_loop.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace helmsman::vessel_io {
namespace {

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kStart = 1'797'000'000'000'000'000;  // a December 2026 instant [ns]

std::string strip(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

double s_of_day(std::int64_t t_ns) { return std::fmod(static_cast<double>(t_ns) * 1e-9, 86400.0); }

// The boat and its receiver as the gateway hears them.
struct Boat {
  LocalFrame frame{Datum{}};
  double arduino_ms = 1000.0;
  std::string gga(std::int64_t t_ns, double north, double east, int quality = 4,
                  double hdop = 0.6) const {
    const auto g = frame.to_geodetic({north, east, 0.0});
    FixReport f;
    f.utc_s_of_day = s_of_day(t_ns);
    f.latitude_deg = g.latitude_deg;
    f.longitude_deg = g.longitude_deg;
    f.altitude_m = g.height_m;
    f.quality = quality;
    f.hdop = hdop;
    return strip(format_gga(f));
  }
  // The firmware's BNO055 frame (board flat, x forward: y port, z up): at heading psi
  // (clockwise from north) the field's horizontal part is B cos psi forward and B sin psi
  // to port, its vertical part down (-z); turning clockwise is a negative gyro z.
  std::string telemetry(double psi, double r = 0.0) {
    Telemetry t;
    arduino_ms += 40.0;
    t.arduino_clock_ms = arduino_ms;
    t.accelerometer_mps2 = {0.0, 0.0, 9.81};
    t.gyro_radps = {0.0, 0.0, -r};
    t.magnetometer_ut = {20.0 * std::cos(psi), 20.0 * std::sin(psi), -44.0};
    return strip(format_telemetry(t));
  }
};

GatewayParams params() {
  GatewayParams p;
  p.min_fix = FixRank::kRtkFixed;
  return p;
}

GatewayInputs with_command(const ActuatorSetpoint& c, std::int64_t received_ns, bool is_new) {
  GatewayInputs in;
  in.command = c;
  in.command_received_ns = received_ns;
  in.command_is_new = is_new;
  return in;
}

bool counted(const GatewayStep& s, GatewayEvent e) {
  return std::find(s.events.begin(), s.events.end(), e) != s.events.end();
}

TEST(GatewayLoop, NewCommandGoesOnTheWireAtOnceInTheConfiguredOrder) {
  auto p = params();
  p.field_order = FieldOrder::kStarboardFirst;
  GatewayLoop loop(p);
  const ActuatorSetpoint c{20.0, 0.1, 10.0, -0.1, 0.5};
  auto out = loop.step(kStart, with_command(c, kStart, true));
  ASSERT_EQ(out.lines.size(), 1u);
  EXPECT_EQ(out.lines[0], "r1200.0;600.0;0.500;6;-6\n");
  EXPECT_FALSE(out.zero_reference);
  // Same command, inside the period: nothing new to write.
  out = loop.step(kStart + 10 * kMs, with_command(c, kStart, false));
  EXPECT_TRUE(out.lines.empty());
  // The period elapsed: re-sent (the firmware's watchdog must never see silence).
  out = loop.step(kStart + 50 * kMs, with_command(c, kStart + 40 * kMs, false));
  ASSERT_EQ(out.lines.size(), 1u);
  EXPECT_EQ(out.lines[0], "r1200.0;600.0;0.500;6;-6\n");
}

TEST(GatewayLoop, StaleCommandGivesAnExplicitZeroWithinOnePeriod) {
  GatewayLoop loop(params());
  const ActuatorSetpoint c{20.0, 0.2, 20.0, 0.2, 0.5};
  loop.step(kStart, with_command(c, kStart, true));
  // The node steps every 50 ms; the command stops coming at kStart.
  std::int64_t zero_at = 0;
  int stale_counts = 0;
  for (std::int64_t t = kStart + 50 * kMs; t <= kStart + 600 * kMs; t += 50 * kMs) {
    const auto out = loop.step(t, with_command(c, kStart, false));
    stale_counts += counted(out, GatewayEvent::kCommandStale) ? 1 : 0;
    if (!out.lines.empty() && out.zero_reference && zero_at == 0) {
      zero_at = t;
      EXPECT_EQ(out.lines[0], "r0.0;0.0;0.000;11;11\n");  // thrust 0, angles held
    }
  }
  ASSERT_GT(zero_at, 0);
  EXPECT_LE(zero_at - kStart, 250 * kMs + 50 * kMs);  // timeout + one period
  EXPECT_GT(zero_at - kStart, 250 * kMs);
  EXPECT_EQ(stale_counts, 1);  // counted once per episode
  EXPECT_EQ(loop.count(GatewayEvent::kCommandStale), 1u);
  // Fresh commands again: thrust back at once.
  const auto out = loop.step(kStart + 700 * kMs, with_command(c, kStart + 700 * kMs, true));
  ASSERT_EQ(out.lines.size(), 1u);
  EXPECT_FALSE(out.zero_reference);
}

TEST(GatewayLoop, NoCommandAtAllKeepsWritingZero) {
  GatewayLoop loop(params());
  auto out = loop.step(kStart, {});
  ASSERT_EQ(out.lines.size(), 1u);
  EXPECT_TRUE(out.zero_reference);
  EXPECT_EQ(out.lines[0], "r0.0;0.0;0.000;0;0\n");
  EXPECT_EQ(loop.step(kStart + 60 * kMs, {}).lines.size(), 1u);
}

TEST(GatewayLoop, NonFiniteCommandIsZeroAndCounted) {
  GatewayLoop loop(params());
  loop.step(kStart, with_command({20.0, 0.0, 20.0, 0.0, 0.0}, kStart, true));
  ActuatorSetpoint bad{std::nan(""), 0.0, 20.0, 0.0, 0.0};
  const auto out = loop.step(kStart + 10 * kMs, with_command(bad, kStart + 10 * kMs, true));
  ASSERT_EQ(out.lines.size(), 1u);
  EXPECT_TRUE(out.zero_reference);
  EXPECT_TRUE(counted(out, GatewayEvent::kCommandNonFinite));
}

TEST(GatewayLoop, DeadBandAndClampAreReported) {
  GatewayLoop loop(params());
  auto out = loop.step(kStart, with_command({5.0, 0.0, 5.0, 0.0, 0.01}, kStart, true));
  EXPECT_TRUE(counted(out, GatewayEvent::kCommandInDeadBand));
  EXPECT_FALSE(is_fault(GatewayEvent::kCommandInDeadBand));
  out = loop.step(kStart + 10 * kMs, with_command({90.0, 0.0, 5.0, 0.0, 0.0}, kStart, true));
  EXPECT_TRUE(counted(out, GatewayEvent::kCommandClamped));
  EXPECT_EQ(out.lines.at(0), "r300.0;3600.0;0.000;0;0\n");
}

// Known headings through the firmware's IMU axes: the boat turns clockwise at 0.1 rad/s
// from -2.5 rad through +-pi; the state follows with the right sign of heading and rate. The
// same lines read as z_down axes give the mirror image (why imu_axes is a setting).
TEST(GatewayLoop, HeadingAndYawRateFromTheFirmwaresImuAxes) {
  const double psi0 = -2.5, r = 0.1;
  auto run = [&](ImuAxes axes) {
    auto p = params();
    p.imu_axes = axes;
    GatewayLoop loop(p);
    Boat boat;
    for (int i = 0; i <= 50; ++i) {  // 2 s at 25 Hz
      const std::int64_t t = kStart + i * 40 * kMs;
      GatewayInputs in;
      in.serial_lines.push_back({t, boat.telemetry(wrap_pi(psi0 + r * i * 0.04), r)});
      loop.step(t, in);
    }
    return loop.last_state();
  };
  const double psi_end = wrap_pi(psi0 + r * 2.0);  // 2.98 rad, past south
  const auto z_up = run(ImuAxes::kZUp);
  EXPECT_TRUE(z_up.heading_valid);
  EXPECT_NEAR(std::remainder(z_up.psi_rad - psi_end, 2.0 * M_PI), 0.0, 1e-3);
  EXPECT_NEAR(z_up.r_radps, r, 1e-9);
  const auto z_down = run(ImuAxes::kZDown);
  EXPECT_NEAR(std::remainder(z_down.psi_rad + psi_end, 2.0 * M_PI), 0.0, 1e-3);
  EXPECT_NEAR(z_down.r_radps, -r, 1e-9);
}

TEST(GatewayLoop, StateFromFixesAndMagnetometerTracksTheBoat) {
  GatewayLoop loop(params());
  Boat boat;
  const double psi = 0.6, speed = 0.4;
  std::optional<StateEstimate> last;
  for (int i = 0; i <= 125; ++i) {  // 5 s: telemetry at 25 Hz, a fix every 5th
    const std::int64_t t = kStart + i * 40 * kMs;
    GatewayInputs in;
    in.serial_lines.push_back({t, boat.telemetry(psi)});
    if (i % 5 == 0) {
      const double d = speed * i * 0.04;
      in.nmea_sentences.push_back(
          {t, boat.gga(t, 3.0 + d * std::cos(psi), -2.0 + d * std::sin(psi))});
    }
    auto out = loop.step(t, in);
    if (out.state) last = out.state;
  }
  ASSERT_TRUE(last);
  EXPECT_TRUE(last->position_valid);
  EXPECT_TRUE(last->heading_valid);
  EXPECT_TRUE(last->velocity_valid);
  const double d = speed * 5.0;
  EXPECT_NEAR(last->north_m, 3.0 + d * std::cos(psi), 0.01);
  EXPECT_NEAR(last->east_m, -2.0 + d * std::sin(psi), 0.01);
  EXPECT_NEAR(last->psi_rad, psi, 1e-3);
  EXPECT_NEAR(last->u_mps, speed, 0.01);
  EXPECT_NEAR(last->v_mps, 0.0, 0.01);
  EXPECT_NEAR(last->position_std_m, 0.02 * 0.6, 1e-9);
  EXPECT_DOUBLE_EQ(last->quality, 1.0);
}

// Fresh, valid state at 1 s after start (fixes and telemetry), for the fault tests.
struct Running {
  GatewayLoop loop{params()};
  Boat boat;
  std::int64_t t = kStart;
  GatewayStep tick(std::vector<std::string> nmea = {}, std::vector<std::string> serial = {}) {
    t += 40 * kMs;
    GatewayInputs in;
    if (serial.empty()) serial.push_back(boat.telemetry(0.0));
    for (auto& s : serial) in.serial_lines.push_back({t, s});
    for (auto& s : nmea) in.nmea_sentences.push_back({t, s});
    return loop.step(t, in);
  }
  void run(int ticks) {
    for (int i = 0; i < ticks; ++i)
      tick(i % 5 == 0 ? std::vector{boat.gga(t + 40 * kMs, 1.0, 1.0)} : std::vector<std::string>{});
  }
};

TEST(GatewayLoop, PoorOrMissingFixesInvalidateThePositionWithinTheTimeout) {
  Running r;
  r.run(25);
  ASSERT_TRUE(r.loop.last_state().position_valid);
  // From now on only bad fixes: no fix, RTK float (below min quality 4), high HDOP.
  bool invalid = false;
  std::int64_t invalid_at = 0;
  const std::int64_t from = r.t;
  for (int i = 0; i < 40 && !invalid; ++i) {
    const auto t = r.t + 40 * kMs;
    const auto out = r.tick(
        {strip(nmea_sentence("GNGGA," + std::string("120000.00") + ",,,,,0,00,99.9,,M,,M,,")),
         r.boat.gga(t, 1.0, 1.0, 5), r.boat.gga(t, 1.0, 1.0, 4, 9.0)});
    if (out.state && !out.state->position_valid) {
      invalid = true;
      invalid_at = r.t;
      EXPECT_FALSE(out.state->velocity_valid);
      EXPECT_TRUE(counted(out, GatewayEvent::kFixLost));
    }
  }
  ASSERT_TRUE(invalid);
  EXPECT_LE(invalid_at - from, 1000 * kMs + 80 * kMs);
  EXPECT_GT(r.loop.count(GatewayEvent::kFixNone), 0u);
  EXPECT_GT(r.loop.count(GatewayEvent::kFixPoor), 40u);  // RTK float and HDOP 9, each fix
}

TEST(GatewayLoop, StaleAndRepeatedFixTimesAreRefused) {
  Running r;
  r.run(25);
  const auto before = r.loop.last_state();
  // A fix stamped 10 s ago (a receiver replaying its buffer), then one repeating the last time.
  auto out = r.tick({r.boat.gga(r.t + 40 * kMs - 10'000 * kMs, 5.0, 5.0)});
  EXPECT_TRUE(counted(out, GatewayEvent::kFixStaleTime));
  const auto good = r.boat.gga(r.t + 40 * kMs, 1.0, 1.0);
  out = r.tick({good});
  EXPECT_FALSE(counted(out, GatewayEvent::kFixStaleTime));
  out = r.tick({good});
  EXPECT_TRUE(counted(out, GatewayEvent::kFixStaleTime));
  EXPECT_NEAR(r.loop.last_state().north_m, before.north_m, 0.01);
}

TEST(GatewayLoop, APositionJumpIsRefusedUntilConfirmed) {
  Running r;
  r.run(25);
  // 50 m away in 0.2 s: not a boat. Refused, the state stays where it was.
  auto out = r.tick({r.boat.gga(r.t + 40 * kMs, 51.0, 1.0)});
  EXPECT_TRUE(counted(out, GatewayEvent::kFixJump));
  EXPECT_NEAR(r.loop.last_state().north_m, 1.0, 0.01);
  // A single outlier, then back on the track: accepted, no second jump.
  out = r.tick({r.boat.gga(r.t + 40 * kMs, 1.0, 1.0)});
  EXPECT_FALSE(counted(out, GatewayEvent::kFixJump));
  // A real relocation: two agreeing fixes there; the track restarts at the second.
  out = r.tick({r.boat.gga(r.t + 40 * kMs, 30.0, 1.0)});
  EXPECT_TRUE(counted(out, GatewayEvent::kFixJump));
  out = r.tick({r.boat.gga(r.t + 40 * kMs, 30.0, 1.0)});
  EXPECT_FALSE(counted(out, GatewayEvent::kFixJump));
  EXPECT_NEAR(r.loop.last_state().north_m, 30.0, 0.01);
  EXPECT_EQ(r.loop.count(GatewayEvent::kFixJump), 2u);
}

TEST(GatewayLoop, BadNmeaIsCountedAndNeverMovesTheState) {
  Running r;
  r.run(25);
  std::string bad = r.boat.gga(r.t + 40 * kMs, 9.0, 9.0);
  bad[bad.size() - 1] = bad[bad.size() - 1] == '0' ? '1' : '0';
  auto out = r.tick({bad, "garbage", "$GPGGA,1,2*00", std::string(300, '$'),
                     strip(nmea_sentence("GPGGA,1,2")), strip(nmea_sentence("GPGSV,1,1,00"))});
  EXPECT_TRUE(counted(out, GatewayEvent::kNmeaBadChecksum));
  EXPECT_TRUE(counted(out, GatewayEvent::kNmeaNoStart));
  EXPECT_TRUE(counted(out, GatewayEvent::kNmeaTooLong));
  EXPECT_TRUE(counted(out, GatewayEvent::kNmeaMalformed));
  EXPECT_NEAR(r.loop.last_state().north_m, 1.0, 0.01);
}

TEST(GatewayLoop, BadSerialLinesAreCountedAndNeverMoveTheBoat) {
  Running r;
  r.run(10);
  const ActuatorSetpoint c{20.0, 0.0, 20.0, 0.0, 0.0};
  r.loop.step(r.t, with_command(c, r.t, true));
  const auto psi_before = r.loop.last_state().psi_rad;
  auto out = r.tick({}, {"t;1;2;3", "t;" + std::string(40, 'x') + std::string(20, ';'),
                         std::string(300, 't'), std::string("\x01\x02\xfe\xff", 4), "hello",
                         "[Error] wrong number of ';'", "[Warn] low battery", "[Info] hi"});
  EXPECT_TRUE(counted(out, GatewayEvent::kLineWrongFieldCount));
  EXPECT_TRUE(counted(out, GatewayEvent::kLineNotANumber));
  EXPECT_TRUE(counted(out, GatewayEvent::kLineTooLong));
  EXPECT_TRUE(counted(out, GatewayEvent::kLineBinaryNoise));
  EXPECT_TRUE(counted(out, GatewayEvent::kLineUnexpected));
  EXPECT_TRUE(counted(out, GatewayEvent::kFirmwareError));
  EXPECT_TRUE(counted(out, GatewayEvent::kFirmwareWarning));
  EXPECT_DOUBLE_EQ(r.loop.last_state().psi_rad, psi_before);
  for (const auto& l : out.lines) EXPECT_EQ(l.front(), 'r');  // only references go out
}

TEST(GatewayLoop, FirmwareResetResendsTheReferenceAtOnce) {
  Running r;
  r.run(10);
  const ActuatorSetpoint c{20.0, 0.0, 20.0, 0.0, 0.0};
  r.loop.step(r.t, with_command(c, r.t, true));
  r.boat.arduino_ms = 0.0;  // the board restarted
  GatewayInputs in = with_command(c, r.t, false);
  r.t += 5 * kMs;  // well inside the period: only the reset makes it write
  in.serial_lines.push_back({r.t, r.boat.telemetry(0.0)});
  const auto out = r.loop.step(r.t, in);
  EXPECT_TRUE(counted(out, GatewayEvent::kFirmwareReset));
  ASSERT_EQ(out.lines.size(), 1u);
  EXPECT_EQ(out.lines[0], "r1200.0;1200.0;0.000;0;0\n");
}

TEST(GatewayLoop, SilentOrImuLessTelemetryInvalidatesTheHeading) {
  Running r;
  r.run(10);
  ASSERT_TRUE(r.loop.last_state().heading_valid);
  Telemetry no_imu;
  no_imu.arduino_clock_ms = 99999;
  auto line = format_telemetry(no_imu);
  line.pop_back();
  std::optional<StateEstimate> s;
  for (int i = 0; i < 20; ++i) {
    auto out = r.tick({}, {line});
    if (out.state) s = out.state;
  }
  ASSERT_TRUE(s);
  EXPECT_FALSE(s->heading_valid);
  EXPECT_GT(r.loop.count(GatewayEvent::kTelemetryWithoutImu), 0u);
  // Then nothing at all: telemetry lost, counted once.
  for (int i = 0; i < 20; ++i) r.loop.step(r.t += 40 * kMs, {});
  EXPECT_EQ(r.loop.count(GatewayEvent::kTelemetryLost), 1u);
}

TEST(GatewayLoop, EventNamesAreUniqueAndComplete) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < kGatewayEventCount; ++i) {
    names.push_back(to_string(static_cast<GatewayEvent>(i)));
    EXPECT_NE(names.back(), "unknown");
  }
  std::sort(names.begin(), names.end());
  EXPECT_EQ(std::adjacent_find(names.begin(), names.end()), names.end());
}

}  // namespace
}  // namespace helmsman::vessel_io
