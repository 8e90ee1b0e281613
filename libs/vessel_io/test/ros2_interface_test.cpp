// The lab's ROS 2 interface, pure: JointState <-> reference units and joint names, the
// bridge's handling of partial, NaN and malformed references, NavSatFix -> fix, telemetry
// arrays, and GatewayLoop fed the ros2 backend's decoded samples.
#include "helmsman/vessel_io/ros2_interface.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "helmsman/vessel_io/bridge_emulator.hpp"
#include "helmsman/vessel_io/gateway_loop.hpp"
#include "helmsman/vessel_io/local_frame.hpp"
#include "helmsman/vessel_io/nav_estimator.hpp"

namespace helmsman::vessel_io {
namespace {

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kStart = 1'797'000'000'000'000'000;  // a December 2026 instant [ns]
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

std::size_t index_of(const ros2::JointReference& j, std::string_view name) {
  for (std::size_t i = 0; i < j.name.size(); ++i) {
    if (j.name[i] == name) return i;
  }
  ADD_FAILURE() << "no joint " << name;
  return 0;
}

TEST(Ros2JointState, ThrusterCommandBecomesTheLabsJointsAndUnits) {
  // 20 rev/s starboard, 10 rev/s port: rpm on the propellers; angles rad of whole degrees.
  const ActuatorSetpoint c{20.0, 0.1, 10.0, -0.2, 0.5};
  const auto e = encode(c, ReferenceLimits{}, DeadBands{});
  const auto j = ros2::to_joint_reference(e.wire);
  ASSERT_EQ(j.name.size(), 5u);
  ASSERT_EQ(j.velocity.size(), 5u);
  ASSERT_EQ(j.position.size(), 5u);
  EXPECT_TRUE(j.effort.empty());
  EXPECT_DOUBLE_EQ(j.velocity[index_of(j, "SB_aft_thruster_propeller")], 1200.0);
  EXPECT_DOUBLE_EQ(j.velocity[index_of(j, "PS_aft_thruster_propeller")], 600.0);
  EXPECT_DOUBLE_EQ(j.velocity[index_of(j, "BOW_thruster_propeller")], 0.5);
  // 0.1 rad = 5.73 deg -> 6 deg; -0.2 rad = -11.46 deg -> -11 deg.
  EXPECT_NEAR(j.position[index_of(j, "SB_aft_thruster_joint")], 6.0 * std::numbers::pi / 180.0,
              1e-12);
  EXPECT_NEAR(j.position[index_of(j, "PS_aft_thruster_joint")], -11.0 * std::numbers::pi / 180.0,
              1e-12);
  // A propeller has no position, an azimuth joint no velocity: NaN, which the bridge skips.
  EXPECT_TRUE(std::isnan(j.position[index_of(j, "SB_aft_thruster_propeller")]));
  EXPECT_TRUE(std::isnan(j.velocity[index_of(j, "PS_aft_thruster_joint")]));
}

TEST(Ros2JointState, TheBridgeReadsBackWhatTheGatewayWrote) {
  const WireReference w{-900.0, 1500.0, -0.25, -30, 45};
  const auto applied = ros2::apply_joint_reference(ros2::to_joint_reference(w), WireReference{});
  EXPECT_TRUE(applied.accepted);
  EXPECT_EQ(applied.reference, w);
  EXPECT_EQ(applied.unknown_joints, 0);
  EXPECT_EQ(applied.non_finite_values, 0);
  // rev/s -> rpm -> rev/s and rad -> whole degrees -> rad.
  EXPECT_DOUBLE_EQ(rpm_to_rps(applied.reference.starboard_rpm), 25.0);
  EXPECT_NEAR(degrees_to_rad(applied.reference.starboard_angle_deg), std::numbers::pi / 4.0, 1e-12);
}

TEST(Ros2JointState, MissingNamesAndNanKeepTheLastValueUnknownNamesAreCounted) {
  const WireReference held{700.0, 800.0, 0.1, 10, 20};
  ros2::JointReference j;
  j.name = {"PS_aft_thruster_propeller", "SB_aft_thruster_joint", "rudder"};
  j.velocity = {1000.0, kNan, 5.0};
  j.position = {kNan, kNan, 0.0};  // the azimuth's own field is NaN: kept
  const auto a = ros2::apply_joint_reference(j, held);
  EXPECT_TRUE(a.accepted);
  EXPECT_DOUBLE_EQ(a.reference.port_rpm, 1000.0);
  EXPECT_DOUBLE_EQ(a.reference.starboard_rpm, 800.0);  // not named: unchanged
  EXPECT_EQ(a.reference.starboard_angle_deg, 20);      // NaN: unchanged
  EXPECT_EQ(a.unknown_joints, 1);
  EXPECT_EQ(a.non_finite_values, 1);
}

TEST(Ros2JointState, WrongArrayLengthIsIgnoredWhole) {
  const WireReference held{700.0, 800.0, 0.1, 10, 20};
  ros2::JointReference j;
  j.name = {"PS_aft_thruster_propeller", "SB_aft_thruster_propeller"};
  j.velocity = {3000.0};  // one value for two joints
  const auto a = ros2::apply_joint_reference(j, held);
  EXPECT_FALSE(a.accepted);
  EXPECT_EQ(a.reference, held);
  // A huge angle must not overflow the whole-degree conversion.
  j.name = {"PS_aft_thruster_joint"};
  j.velocity.clear();
  j.position = {1e300};
  const auto b = ros2::apply_joint_reference(j, held);
  EXPECT_TRUE(b.accepted);
  EXPECT_EQ(b.reference.port_angle_deg, rad_to_whole_degrees(4.0));
}

ros2::NavSatFix fix_at(const LocalFrame& frame, std::int64_t t_ns, double north, double east,
                       int quality = 4, double hdop = 0.6) {
  const auto g = frame.to_geodetic({north, east, 0.0});
  FixReport r;
  r.latitude_deg = g.latitude_deg;
  r.longitude_deg = g.longitude_deg;
  r.altitude_m = g.height_m;
  r.quality = quality;
  r.hdop = hdop;
  return ros2::to_navsatfix(r, t_ns);
}

TEST(Ros2NavSatFix, StatusAndCovarianceGiveTheFixRank) {
  const LocalFrame frame{Datum{}};
  const auto rtk = ros2::to_gga(fix_at(frame, kStart, 3.0, 4.0, 4, 0.6), 0.05);
  ASSERT_TRUE(rtk.gga);
  EXPECT_EQ(rtk.gga->quality, 4);  // GBAS, sigma 0.012 m: RTK fixed
  EXPECT_NEAR(rtk.gga->hdop, 0.6, 1e-9);
  const auto p = frame.to_ned({rtk.gga->latitude_deg, rtk.gga->longitude_deg, 0.0});
  EXPECT_NEAR(p.north_m, 3.0, 1e-6);
  EXPECT_NEAR(p.east_m, 4.0, 1e-6);
  EXPECT_NEAR(rtk.gga->utc_s_of_day, std::fmod(kStart * 1e-9, 86400.0), 1e-6);
  const auto flt = ros2::to_gga(fix_at(frame, kStart, 3.0, 4.0, 5, 0.6), 0.05);
  EXPECT_EQ(flt.gga->quality, 5);  // GBAS, sigma 0.18 m: RTK float
  EXPECT_EQ(ros2::to_gga(fix_at(frame, kStart, 0, 0, 1), 0.05).gga->quality, 1);
  auto none = fix_at(frame, kStart, 0, 0, 4);
  none.status = static_cast<int>(ros2::NavSatStatus::kNoFix);
  EXPECT_FALSE(ros2::to_gga(none, 0.05).gga->has_position);
}

TEST(Ros2NavSatFix, NanPositionIsAFaultNotAFix) {
  const LocalFrame frame{Datum{}};
  for (auto corrupt : {+[](ros2::NavSatFix& f) { f.latitude_deg = kNan; },
                       +[](ros2::NavSatFix& f) { f.longitude_deg = INFINITY; },
                       +[](ros2::NavSatFix& f) { f.altitude_m = kNan; },
                       +[](ros2::NavSatFix& f) { f.latitude_deg = 91.0; }}) {
    auto f = fix_at(frame, kStart, 1.0, 1.0);
    corrupt(f);
    const auto d = ros2::to_gga(f, 0.05);
    EXPECT_FALSE(d.gga);
    EXPECT_EQ(d.fault, ros2::FixFault::kNonFinite);
  }
}

TEST(Ros2Telemetry, TwentyOneNumbersRoundTripOthersAreRefused) {
  Telemetry t;
  t.arduino_clock_ms = 12345.0;
  t.magnetometer_ut = {18.5, -3.0, 45.5};
  t.measured_rpm_port = 1200.0;
  const auto d = ros2::decode_telemetry(ros2::encode_telemetry(t));
  ASSERT_TRUE(d.telemetry);
  EXPECT_DOUBLE_EQ(d.telemetry->arduino_clock_ms, 12345.0);
  EXPECT_DOUBLE_EQ(d.telemetry->magnetometer_ut[1], -3.0);
  EXPECT_DOUBLE_EQ(d.telemetry->measured_rpm_port, 1200.0);
  auto shorter = ros2::encode_telemetry(t);
  shorter.pop_back();
  EXPECT_EQ(ros2::decode_telemetry(shorter).fault, ros2::TelemetryFault::kWrongLength);
  EXPECT_EQ(ros2::decode_telemetry({}).fault, ros2::TelemetryFault::kWrongLength);
  auto nan = ros2::encode_telemetry(t);
  nan[16] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(ros2::decode_telemetry(nan).fault, ros2::TelemetryFault::kNonFinite);
}

TEST(Ros2YawAndRate, ImplausibleValuesAreRefusedAndTheEstimatorIgnoresAHugeGyro) {
  EXPECT_EQ(ros2::usable_yaw(-3.0), -3.0);
  EXPECT_EQ(ros2::usable_yaw(6.0), 6.0);  // [0, 2 pi) convention
  EXPECT_FALSE(ros2::usable_yaw(7.0));
  EXPECT_FALSE(ros2::usable_yaw(kNan));
  EXPECT_EQ(ros2::usable_yaw_rate(-1.5), -1.5);
  EXPECT_FALSE(ros2::usable_yaw_rate(1e308));
  EXPECT_FALSE(ros2::usable_yaw_rate(INFINITY));
  // Found by ros2_sample_fuzz: a 1e308 rad/s gyro drove the heading to inf. The estimator
  // now estimates the rate instead.
  NavEstimator e{NavEstimatorParams{}};
  e.on_heading(kStart, 0.3, 0.0);
  e.on_heading(kStart + 40 * kMs, 0.3, 1e308);
  e.on_heading(kStart + 80 * kMs, 0.3, kNan);
  EXPECT_TRUE(std::isfinite(e.psi_rad()));
  EXPECT_NEAR(e.psi_rad(), 0.3, 1e-9);
  EXPECT_NEAR(e.r_radps(), 0.0, 1e-9);
}

TEST(BridgeEmulator, ReferenceDrivesTheFirmwareWithItsWatchdogAndPriority) {
  BridgeEmulator bridge{BridgeParams{}, kStart};
  const auto j = ros2::to_joint_reference(WireReference{1200.0, 1500.0, 0.0, 10, -10});
  ASSERT_TRUE(bridge.on_reference(kStart, j, false));
  EXPECT_DOUBLE_EQ(bridge.output(kStart).starboard_rpm, 1500.0);
  EXPECT_EQ(bridge.output(kStart).port_angle_deg, 10);
  // The firmware's 4 s watchdog: no reference for 4 s -> everything 0.
  EXPECT_DOUBLE_EQ(bridge.output(kStart + 3900 * kMs).port_rpm, 1200.0);
  EXPECT_EQ(bridge.output(kStart + 4100 * kMs), WireReference{});
  // Dead band: 300 rpm does not turn the propeller.
  ASSERT_TRUE(bridge.on_reference(
      kStart + 5000 * kMs, ros2::to_joint_reference(WireReference{300.0, 300.0, 0, 0, 0}), false));
  EXPECT_DOUBLE_EQ(bridge.output(kStart + 5000 * kMs).port_rpm, 0.0);
  // A priority reference holds the normal channel off for 3 s.
  ASSERT_TRUE(bridge.on_reference(
      kStart + 6000 * kMs, ros2::to_joint_reference(WireReference{-800, -800, 0, 0, 0}), true));
  EXPECT_FALSE(bridge.on_reference(kStart + 8000 * kMs, j, false));
  EXPECT_DOUBLE_EQ(bridge.output(kStart + 8000 * kMs).port_rpm, -800.0);
  EXPECT_TRUE(bridge.on_reference(kStart + 9100 * kMs, j, false));
  EXPECT_EQ(bridge.overridden(), 1u);
}

TEST(BridgeEmulator, TelemetryCarriesTheMagnetometerYaw) {
  BridgeEmulator bridge{BridgeParams{}, kStart};
  FirmwareSensors s;
  // Heading 1 rad, in the BNO055's frame (z up) as the firmware sends it.
  s.magnetometer_ut = imu_from_body({18.5 * std::cos(1.0), -18.5 * std::sin(1.0), 45.5},
                                    ImuAxes::kZUp);
  const auto t = bridge.telemetry(kStart + 100 * kMs, s);
  EXPECT_DOUBLE_EQ(t.telemetry.arduino_clock_ms, 100.0);
  // The first reference does not restart the board (the gateway would count a reset).
  ASSERT_TRUE(bridge.on_reference(
      kStart + 200 * kMs, ros2::to_joint_reference(WireReference{900, 900, 0, 0, 0}), false));
  EXPECT_DOUBLE_EQ(bridge.telemetry(kStart + 300 * kMs, s).telemetry.arduino_clock_ms, 300.0);
  ASSERT_TRUE(t.yaw_rad);
  EXPECT_NEAR(*t.yaw_rad, 1.0, 1e-9);
  s.imu_enabled = false;
  EXPECT_FALSE(bridge.telemetry(kStart, s).yaw_rad);
}

// GatewayLoop on the ros2 backend's inputs.
GatewayParams ros2_params() {
  GatewayParams p;
  p.min_fix = FixRank::kRtkFixed;
  p.heading_source = HeadingSource::kYaw;
  return p;
}

TEST(GatewayLoopOnRos2, FixesAndYawGiveAValidStateAndTheReferenceAsValues) {
  GatewayLoop loop(ros2_params());
  const LocalFrame frame{Datum{}};
  std::optional<StateEstimate> last;
  for (int i = 0; i <= 20; ++i) {  // 2 s at 0.5 m/s north, yaw 0.3 rad
    const std::int64_t t = kStart + i * 100 * kMs;
    GatewayInputs in;
    in.command = ActuatorSetpoint{20.0, 0.0, 20.0, 0.0, 0.0};
    in.command_received_ns = t;
    in.command_is_new = true;
    in.yaw_rad.push_back({t, 0.3});
    in.yaw_rate_radps.push_back({t, 0.0});
    if (i % 2 == 0) {
      in.fixes.push_back({t, *ros2::to_gga(fix_at(frame, t, 0.05 * i, 1.0), 0.05).gga});
    }
    const auto out = loop.step(t, in);
    ASSERT_TRUE(out.reference);
    EXPECT_DOUBLE_EQ(out.reference->starboard_rpm, 1200.0);
    if (out.state) last = out.state;
  }
  const auto& s = loop.last_state();
  EXPECT_TRUE(s.position_valid && s.heading_valid && s.velocity_valid);
  EXPECT_NEAR(s.north_m, 1.0, 0.05);
  EXPECT_NEAR(s.east_m, 1.0, 0.02);
  EXPECT_NEAR(s.psi_rad, 0.3, 1e-3);
  EXPECT_NEAR(s.u_mps, 0.5 * std::cos(0.3), 0.08);
}

TEST(GatewayLoopOnRos2, NoYawInvalidatesTheHeadingRefusedSamplesAreCountedOnly) {
  GatewayLoop loop(ros2_params());
  GatewayInputs in;
  in.yaw_rad.push_back({kStart, 0.3});
  loop.step(kStart, in);
  EXPECT_TRUE(loop.last_state().heading_valid);
  // Only refused samples afterwards: counted, the heading times out, zero reference.
  GatewayInputs bad;
  bad.link_events = {GatewayEvent::kYawInvalid, GatewayEvent::kTelemetryWrongLength,
                 GatewayEvent::kNavSatFixNonFinite};
  const auto out = loop.step(kStart + 600 * kMs, bad);
  EXPECT_FALSE(loop.last_state().heading_valid);
  EXPECT_EQ(loop.count(GatewayEvent::kYawInvalid), 1u);
  EXPECT_EQ(loop.count(GatewayEvent::kTelemetryWrongLength), 1u);
  EXPECT_EQ(loop.count(GatewayEvent::kNavSatFixNonFinite), 1u);
  ASSERT_TRUE(out.reference);
  EXPECT_EQ(out.reference->port_rpm, 0.0);
  EXPECT_TRUE(out.zero_reference);
}

TEST(GatewayLoopOnRos2, TelemetryArduinoClockGoingBackResendsAtOnce) {
  GatewayLoop loop(ros2_params());
  GatewayInputs in = {};
  in.command = ActuatorSetpoint{20.0, 0.0, 20.0, 0.0, 0.0};
  in.command_received_ns = kStart;
  in.command_is_new = true;
  Telemetry t;
  t.arduino_clock_ms = 50'000.0;
  in.telemetry.push_back({kStart, t});
  ASSERT_TRUE(loop.step(kStart, in).reference);
  in.command_is_new = false;
  in.command_received_ns = kStart + 10 * kMs;
  t.arduino_clock_ms = 40.0;  // restarted
  in.telemetry = {{kStart + 10 * kMs, t}};
  const auto out = loop.step(kStart + 10 * kMs, in);
  EXPECT_TRUE(out.reference);  // inside the period, yet re-sent
  EXPECT_EQ(loop.count(GatewayEvent::kFirmwareReset), 1u);
}

}  // namespace
}  // namespace helmsman::vessel_io
