// The gateway node's pure parts: settings validation, message conversion, and the two
// links against a pseudo-terminal and a loopback TCP server.
#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "convert.hpp"
#include "links.hpp"
#include "settings.hpp"

namespace helmsman::gateway_service {
namespace {

GatewaySettings read(const std::string& yaml) {
  auto r = config::Reader::from_string(yaml, "gateway.yaml");
  auto s = read_settings(r, 0.25);
  r.finish();
  return s;
}

std::string error_key(const std::string& yaml) {
  try {
    read(yaml);
  } catch (const config::ConfigError& e) {
    return e.key();
  }
  return "";
}

TEST(GatewaySettings, DefaultsAreTheBoatsAndTheContracts) {
  const auto s = read("{}");
  EXPECT_EQ(s.serial.baud, 115200);
  EXPECT_EQ(s.nmea.port, 9001);
  EXPECT_DOUBLE_EQ(s.loop.command_timeout_s, 0.25);  // the contract's deadline
  EXPECT_EQ(s.loop.field_order, vessel_io::FieldOrder::kPortFirst);
  EXPECT_DOUBLE_EQ(s.loop.datum.latitude_deg, 52.0);
  const auto b = read(
      "serial: {field_order: starboard_first, device: /dev/ttyUSB1}\n"
      "gnss: {min_fix: rtk_fixed}\nreference: {command_timeout_s: 0.5}\n");
  EXPECT_EQ(b.loop.field_order, vessel_io::FieldOrder::kStarboardFirst);
  EXPECT_EQ(b.serial.device, "/dev/ttyUSB1");
  EXPECT_EQ(b.loop.min_fix, vessel_io::FixRank::kRtkFixed);
  EXPECT_DOUBLE_EQ(b.loop.command_timeout_s, 0.5);
}

TEST(GatewaySettings, Ros2BackendVesselIdAndHeadingSource) {
  const auto s = read("backend: ros2\nheading: {source: yaw}\n");
  EXPECT_EQ(s.backend, "ros2");
  EXPECT_EQ(s.ros2.vessel_id, "RAS_TN_DB");  // the lab's VESSEL_ID (tito_neri_io.md)
  EXPECT_EQ(s.loop.heading_source, vessel_io::HeadingSource::kYaw);
  EXPECT_EQ(read("backend: ros2\nros2: {vessel_id: RAS_TN_OR}\n").ros2.vessel_id, "RAS_TN_OR");
  EXPECT_EQ(error_key("backend: ros2\nros2: {vessel_id: 'a/b'}\n"), "ros2.vessel_id");
  EXPECT_EQ(error_key("backend: ros2\nros2: {vessel_id: 9TN}\n"), "ros2.vessel_id");
  EXPECT_EQ(error_key("heading: {source: yaw}\n"), "heading.source");  // serial has no yaw
  EXPECT_EQ(error_key("backend: can\n"), "backend");
}

TEST(GatewayRos2Messages, JointStateCarriesTheReferenceAndTheStamp) {
  const vessel_io::WireReference w{900.0, 1800.0, -0.5, -10, 20};
  const auto m = to_joint_state(vessel_io::ros2::to_joint_reference(w), 1'797'000'000'123'456'789);
  EXPECT_EQ(m.header_().stamp_().sec_(), 1'797'000'000);
  EXPECT_EQ(m.header_().stamp_().nanosec_(), 123'456'789u);
  ASSERT_EQ(m.name_().size(), 5u);
  EXPECT_EQ(m.name_()[0], "SB_aft_thruster_propeller");
  EXPECT_DOUBLE_EQ(m.velocity_()[0], 1800.0);
  EXPECT_DOUBLE_EQ(m.velocity_()[1], 900.0);
  EXPECT_NEAR(m.position_()[3], 20.0 * M_PI / 180.0, 1e-12);
}

TEST(GatewayRos2Messages, NavSatFixStatusIsSignedAndImuNanIsRefused) {
  sensor_msgs::msg::dds_::NavSatFix_ m;
  m.status_().status_(static_cast<std::uint8_t>(-1));  // STATUS_NO_FIX on the wire: 0xff
  m.header_().stamp_().sec_(100);
  m.latitude_(52.0);
  const auto f = to_navsatfix(m);
  EXPECT_EQ(f.status, -1);
  EXPECT_EQ(f.stamp_ns, 100'000'000'000);
  EXPECT_FALSE(vessel_io::ros2::to_gga(f, 0.05).gga->has_position);
  sensor_msgs::msg::dds_::Imu_ imu;
  imu.angular_velocity_().z_(0.25);
  EXPECT_EQ(yaw_rate_radps(imu), 0.25);
  imu.angular_velocity_().z_(std::nan(""));
  EXPECT_FALSE(yaw_rate_radps(imu));
}

TEST(GatewaySettings, BadValuesNameTheirKey) {
  EXPECT_EQ(error_key("serial: {baud: 12345}\n"), "serial.baud");
  EXPECT_EQ(error_key("serial: {field_order: bow_first}\n"), "serial.field_order");
  EXPECT_EQ(error_key("serial: {devcie: /dev/x}\n"), "serial.devcie");
  EXPECT_EQ(error_key("nmea: {port: 70000}\n"), "nmea.port");
  EXPECT_EQ(error_key("datum: {latitude_deg: 95}\n"), "datum.latitude_deg");
  EXPECT_EQ(error_key("gnss: {min_fix: 4}\n"), "gnss.min_fix");
  EXPECT_EQ(error_key("reference: {command_timeout_s: 5}\n"), "reference.command_timeout_s");
  EXPECT_EQ(error_key("backend: ros3\n"), "backend");
  EXPECT_EQ(error_key("nmea: {reconnect_initial_s: 5, reconnect_max_s: 1}\n"),
            "nmea.reconnect_max_s");
  EXPECT_EQ(error_key("bogus: 1\n"), "bogus");
}

TEST(GatewayConvert, CommandAndStateMapFieldByField) {
  msg::ThrusterCommand c;
  c.starboard().propeller_speed(20.0);
  c.starboard().angle(0.1);
  c.port().propeller_speed(-10.0);
  c.port().angle(-0.2);
  c.bow_pwm(0.5);
  const auto s = to_setpoint(c);
  EXPECT_DOUBLE_EQ(s.starboard_rps, 20.0);
  EXPECT_DOUBLE_EQ(s.port_angle_rad, -0.2);
  EXPECT_DOUBLE_EQ(s.bow, 0.5);
  vessel_io::StateEstimate e;
  e.north_m = 1.5;
  e.psi_rad = 0.3;
  e.position_valid = true;
  e.heading_valid = false;
  e.quality = 0.5;
  const auto m = to_message(e, "own", 123, 7);
  EXPECT_EQ(m.vessel_id(), "own");
  EXPECT_EQ(m.header().stamp_ns(), 123);
  EXPECT_EQ(m.header().seq(), 7u);
  EXPECT_DOUBLE_EQ(m.pose().x(), 1.5);
  EXPECT_EQ(m.valid_mask(), msg::STATE_POSITION_VALID);
}

TEST(GatewayLinks, SerialOverAPseudoTerminalIsRawBothWays) {
  const int master = posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(master, 0);
  ASSERT_EQ(grantpt(master), 0);
  ASSERT_EQ(unlockpt(master), 0);
  std::string error;
  const int fd = open_serial(ptsname(master), 115200, error);
  ASSERT_GE(fd, 0) << error;
  ASSERT_TRUE(write_all(fd, "r0.0;0.0;0.000;0;0\n", 0.5));
  char buf[64] = {};
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const auto n = ::read(master, buf, sizeof buf);
  EXPECT_EQ(std::string(buf, static_cast<std::size_t>(std::max<ssize_t>(n, 0))),
            "r0.0;0.0;0.000;0;0\n");  // no CR added
  const std::string t = "t;1;2\r\n";
  ASSERT_EQ(::write(master, t.data(), t.size()), static_cast<ssize_t>(t.size()));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::string got;
  EXPECT_EQ(read_available(fd, got), ReadResult::kData);
  EXPECT_EQ(got, t);  // no CR/LF translation
  EXPECT_EQ(read_available(fd, got), ReadResult::kNothing);
  ::close(master);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(read_available(fd, got), ReadResult::kClosed);  // the boat side went away
  ::close(fd);
  EXPECT_LT(open_serial("/nonexistent/tty", 115200, error), 0);
  EXPECT_NE(error.find("/nonexistent/tty"), std::string::npos);
}

TEST(GatewayLinks, TcpClientConnectsAndSeesTheServerClose) {
  const int server = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(server, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  socklen_t len = sizeof a;
  getsockname(server, reinterpret_cast<sockaddr*>(&a), &len);
  ASSERT_EQ(::listen(server, 1), 0);
  std::string error;
  const int fd = connect_tcp("127.0.0.1", ntohs(a.sin_port), 1.0, error);
  ASSERT_GE(fd, 0) << error;
  const int peer = ::accept(server, nullptr, nullptr);
  ASSERT_GE(peer, 0);
  ASSERT_EQ(::write(peer, "$GPGGA\r\n", 8), 8);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::string got;
  EXPECT_EQ(read_available(fd, got), ReadResult::kData);
  EXPECT_EQ(got, "$GPGGA\r\n");
  ::close(peer);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(read_available(fd, got), ReadResult::kClosed);
  ::close(fd);
  ::close(server);
  EXPECT_LT(connect_tcp("127.0.0.1", 1, 0.5, error), 0);  // nothing listens on port 1
}

}  // namespace
}  // namespace helmsman::gateway_service
