// The simulator's serial own-ship I/O without DDS: a host on the pseudo-terminal drives the
// simulated thrusters through the firmware's line protocol, gets `[Error]` for a bad line
// and 25 Hz telemetry; an NMEA client gets GGA/RMC/VTG at the datum; the settings are strict.
#include "serial_own_ship.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <numbers>
#include <string>

#include "helmsman/vessel/params.hpp"
#include "helmsman/vessel_io/firmware_protocol.hpp"
#include "helmsman/vessel_io/nav_estimator.hpp"
#include "helmsman/vessel_io/nmea.hpp"

namespace helmsman::simulator_service {
namespace {

constexpr std::int64_t kMs = 1'000'000;

std::string read_some(int fd) {
  std::string out;
  char buf[8192];
  for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;)
    out.append(buf, static_cast<std::size_t>(n));
  return out;
}

TEST(SerialOwnShip, HostDrivesTheThrustersThroughTheFirmwareProtocol) {
  SerialOwnShipSettings s;
  s.nmea_port = 30000 + static_cast<int>(getpid() % 20000);
  const auto params =
      vessel::load_vessel_params(HELMSMAN_SOURCE_DIR "/config/vessels/tito_neri.yaml");
  const auto layout = *azimuth_layout(params);
  vessel::VesselSimulator v(params, {}, vessel::VesselState{}, 1);
  SerialOwnShip boat(s, layout, 1'797'000'000'000'000'000);
  const int host = ::open(boat.device().c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  ASSERT_GE(host, 0);
  const int gnss = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(s.nmea_port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::connect(gnss, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  fcntl(gnss, F_SETFL, O_NONBLOCK);

  const std::string ref = "r1800;-600;0.5;10;-20\nr1;2\n";  // port first; then a bad line
  ASSERT_EQ(::write(host, ref.data(), ref.size()), static_cast<ssize_t>(ref.size()));
  usleep(20'000);
  vessel::ThrusterCommand c;
  std::string from_boat;  // read as it comes: the pty holds only 4 KiB
  for (std::int64_t t = 0; t <= 1000 * kMs; t += 10 * kMs) {
    c = boat.exchange(t, v);
    v.command(c);
    v.advance_to(t);
    if (t % (100 * kMs) == 0) from_boat += read_some(host);
  }
  from_boat += read_some(host);
  EXPECT_DOUBLE_EQ(c.azimuths[layout.port].speed_rps, 30.0);
  EXPECT_DOUBLE_EQ(c.azimuths[layout.starboard].speed_rps, -10.0);
  EXPECT_NEAR(c.azimuths[layout.starboard].angle_rad, -20.0 * std::numbers::pi / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(c.bow_pwm, 0.5);
  EXPECT_NE(from_boat.find("[Error]"), std::string::npos);
  std::size_t telemetry = 0;
  for (std::size_t at = 0; (at = from_boat.find("t;", at)) != std::string::npos; ++at) ++telemetry;
  EXPECT_NEAR(static_cast<double>(telemetry), 26.0, 2.0);  // 25 Hz over 1 s
  const std::string nmea = read_some(gnss);
  const auto first = nmea.substr(0, nmea.find('\n'));
  const auto gga = vessel_io::parse_nmea(first);
  ASSERT_EQ(gga.fault, vessel_io::NmeaFault::kNone) << first;
  const auto& g = std::get<vessel_io::Gga>(gga.data);
  EXPECT_EQ(g.quality, 4);
  EXPECT_NEAR(g.latitude_deg, 52.0, 1e-5);  // at the origin, the datum
  EXPECT_NEAR(g.longitude_deg, 4.37, 1e-5);
  EXPECT_NE(nmea.find("RMC,"), std::string::npos);
  EXPECT_NE(nmea.find("VTG,"), std::string::npos);
  // The firmware's watchdog: 4 s after the last reference, everything back to 0.
  for (std::int64_t t = 1010 * kMs; t <= 5100 * kMs; t += 10 * kMs) c = boat.exchange(t, v);
  EXPECT_DOUBLE_EQ(c.azimuths[layout.port].speed_rps, 0.0);
  EXPECT_DOUBLE_EQ(c.azimuths[layout.starboard].angle_rad, 0.0);
  ::close(gnss);
  ::close(host);
}

// The IMU in the telemetry is the BNO055's as the firmware sends it (z up): the gateway's
// conversion to the body frame gets the hull's heading back, and the accelerometer reads +g.
TEST(SerialOwnShip, TelemetryImuIsInTheFirmwaresAxesAndGivesTheHeading) {
  SerialOwnShipSettings s;
  s.nmea_port = 30000 + static_cast<int>(getpid() % 20000) + 1;
  const auto params =
      vessel::load_vessel_params(HELMSMAN_SOURCE_DIR "/config/vessels/tito_neri.yaml");
  for (const double psi : {2.0, -0.7}) {  // south-east, north-west: both signs of m_y
    vessel::VesselSimulator v(params, {}, vessel::VesselState{0.0, 0.0, psi}, 1);
    SerialOwnShip boat(s, *azimuth_layout(params), 1'797'000'000'000'000'000);
    const int host = ::open(boat.device().c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    ASSERT_GE(host, 0);
    std::string from_boat;
    for (std::int64_t t = 0; t <= 500 * kMs; t += 10 * kMs) {
      v.command(boat.exchange(t, v));
      v.advance_to(t);
    }
    from_boat += read_some(host);
    ::close(host);
    vessel_io::LineAssembler lines;
    int checked = 0;
    for (const auto& l : lines.feed(from_boat)) {
      const auto b = vessel_io::parse_boat_line(l);
      // From 0.1 s on: the sensor model's heading unit has sampled by then.
      if (b.kind != vessel_io::LineKind::kTelemetry || b.telemetry.arduino_clock_ms < 100.0) {
        continue;
      }
      EXPECT_NEAR(b.telemetry.accelerometer_mps2[2], 9.81, 0.01) << l;
      EXPECT_LT(b.telemetry.magnetometer_ut[2], 0.0) << "the field points down, z up: " << l;
      const auto m =
          vessel_io::body_from_imu(b.telemetry.magnetometer_ut, vessel_io::ImuAxes::kZUp);
      const auto h = vessel_io::magnetometer_heading(m[0], m[1], 0.0);
      ASSERT_TRUE(h) << l;
      EXPECT_NEAR(std::remainder(*h - psi, 2.0 * std::numbers::pi), 0.0, 0.05) << l;
      ++checked;
    }
    EXPECT_GE(checked, 10);
  }
}

TEST(SerialOwnShip, SettingsAreStrict) {
  auto ok = config::Reader::from_string(
      "own_ship_io: serial\nserial_own_ship: {nmea_port: 9100, field_order: starboard_first}\n",
      "sim.yaml");
  const auto io = read_own_ship_io(ok);
  EXPECT_EQ(io.mode, "serial");
  EXPECT_EQ(io.serial.nmea_port, 9100);
  EXPECT_EQ(io.serial.boat.firmware.field_order, vessel_io::FieldOrder::kStarboardFirst);
  auto bad = config::Reader::from_string("own_ship_io: ros3\n", "sim.yaml");
  EXPECT_THROW(read_own_ship_io(bad), config::ConfigError);
  auto typo = config::Reader::from_string("serial_own_ship: {nmea_prot: 1}\n", "sim.yaml");
  EXPECT_THROW(read_own_ship_io(typo), config::ConfigError);
}

TEST(Ros2OwnShip, SettingsShareTheBoatKeysAndCheckTheVesselId) {
  auto ok = config::Reader::from_string(
      "own_ship_io: ros2\nros2_own_ship: {vessel_id: RAS_TN_OR, watchdog_s: 2, fix_quality: 5}\n",
      "sim.yaml");
  const auto io = read_own_ship_io(ok);
  EXPECT_EQ(io.mode, "ros2");
  EXPECT_EQ(io.ros2.vessel_id, "RAS_TN_OR");
  EXPECT_DOUBLE_EQ(io.ros2.boat.firmware.watchdog_s, 2.0);
  EXPECT_EQ(io.ros2.boat.fix_quality, 5);
  EXPECT_DOUBLE_EQ(io.ros2.priority_hold_s, 3.0);
  auto bad_id = config::Reader::from_string("ros2_own_ship: {vessel_id: 'RAS TN'}\n", "sim.yaml");
  EXPECT_THROW(read_own_ship_io(bad_id), config::ConfigError);
  auto typo = config::Reader::from_string("ros2_own_ship: {devcie_link: x}\n", "sim.yaml");
  EXPECT_THROW(read_own_ship_io(typo), config::ConfigError);
}

}  // namespace
}  // namespace helmsman::simulator_service
