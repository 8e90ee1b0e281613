// helmsman-gateway as a black box, on the boat's own wire protocols.
// - With the simulator (own_ship_io: serial) over a pseudo-terminal and NMEA on loopback
//   TCP: a thruster_command on DDS reaches the simulated firmware and moves the hull, and
//   the gateway's vessel_state tracks the simulator's truth within the GNSS noise.
// - Against a fake boat the test itself plays (its own pty and NMEA server): the command's
//   reference line is on the wire at once, a stale command gives a zero reference within
//   one period (not the firmware's 4 s), a fix without position makes vessel_state invalid,
//   a dropped NMEA link is reconnected, bad lines are counted; bad config exits 2.
// - Backend ros2: with the simulator as the lab's ROS 2 bridge (own_ship_io: ros2) the same
//   drive and track; against a fake bridge the test plays, bad samples (NaN fixes, wrong
//   telemetry length, NaN yaw/Imu) are counted and never move the state; the simulated
//   bridge refuses malformed JointStates (counted) and the hull stays.
#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "config_rejected.hpp"
#include "helmsman/bus/participant.hpp"
#include "helmsman/vessel_io/firmware_protocol.hpp"
#include "helmsman/vessel_io/local_frame.hpp"
#include "helmsman/vessel_io/nmea.hpp"
#include "helmsman/vessel_io/ros2_interface.hpp"
#include "process.hpp"
#include "support.hpp"

namespace helmsman::test {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

int test_port(int offset) { return 20000 + static_cast<int>(getpid() % 20000) + offset; }

std::int64_t utc_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// The services around the gateway: control's writer and reader, the evaluation's truth,
// the supervisor's heartbeats.
class Bus {
 public:
  explicit Bus(int domain)
      : control_(on_domain(domain), contract::embedded(), "control", nullptr),
        evaluation_(on_domain(domain), contract::embedded(), "evaluation", nullptr),
        supervisor_(on_domain(domain), contract::embedded(), "supervisor", nullptr),
        commands_(control_.writer<msg::ThrusterCommand>("helmsman/thruster_command")),
        states_(control_.reader<msg::VesselState>("helmsman/vessel_state",
                                                  [this](const msg::VesselState& s, const auto&) {
                                                    std::lock_guard lock(m_);
                                                    state_ = s;
                                                    ++state_count_;
                                                  })),
        truth_(evaluation_.reader<msg::VesselState>("helmsman/truth/vessels",
                                                    [this](const msg::VesselState& s, const auto&) {
                                                      if (s.vessel_id() != "own") return;
                                                      std::lock_guard lock(m_);
                                                      truth_samples_.push_back(s);
                                                    })),
        status_(supervisor_.reader<msg::ServiceStatus>(
            "helmsman/service_status", [this](const msg::ServiceStatus& s, const auto&) {
              std::lock_guard lock(m_);
              status_of_[s.service_name()] = s;
            })) {}

  void send(double rps, double angle = 0.0) {
    msg::ThrusterCommand c;
    c.vessel_id("own");
    c.header().seq(seq_++);
    c.header().stamp_ns(utc_ns());
    c.starboard().propeller_speed(rps);
    c.starboard().angle(angle);
    c.port().propeller_speed(rps);
    c.port().angle(angle);
    commands_.write(c);
  }
  std::optional<msg::VesselState> state() {
    std::lock_guard lock(m_);
    return state_;
  }
  std::uint64_t state_count() {
    std::lock_guard lock(m_);
    return state_count_;
  }
  // The truth sample nearest in time to `stamp_ns`.
  std::optional<msg::VesselState> truth_at(std::int64_t stamp_ns) {
    std::lock_guard lock(m_);
    std::optional<msg::VesselState> best;
    for (const auto& t : truth_samples_) {
      if (!best || std::llabs(t.header().stamp_ns() - stamp_ns) <
                       std::llabs(best->header().stamp_ns() - stamp_ns)) {
        best = t;
      }
    }
    return best;
  }
  std::uint64_t diagnostic(const std::string& name, const std::string& service = "vessel_gateway") {
    std::lock_guard lock(m_);
    const auto it = status_of_.find(service);
    if (it == status_of_.end()) return 0;
    for (const auto& d : it->second.diagnostics()) {
      if (d.name() == name) return d.count();
    }
    return 0;
  }
  int command_matched() const { return commands_.matched(); }

 private:
  bus::Participant control_, evaluation_, supervisor_;
  std::mutex m_;
  std::optional<msg::VesselState> state_;
  std::uint64_t state_count_ = 0;
  std::vector<msg::VesselState> truth_samples_;
  std::map<std::string, msg::ServiceStatus> status_of_;
  std::uint64_t seq_ = 0;
  bus::Writer<msg::ThrusterCommand> commands_;
  bus::Reader<msg::VesselState> states_;
  bus::Reader<msg::VesselState> truth_;
  bus::Reader<msg::ServiceStatus> status_;
};

bool valid(const msg::VesselState& s) {
  const std::uint32_t all =
      msg::STATE_POSITION_VALID | msg::STATE_HEADING_VALID | msg::STATE_VELOCITY_VALID;
  return (s.valid_mask() & all) == all;
}

// True once the gateway's vessel_state has every field valid, within `timeout`.
bool valid_state_within(Bus& bus, std::chrono::milliseconds timeout) {
  return eventually(
      [&] {
        auto s = bus.state();
        return s && valid(*s);
      },
      timeout);
}

std::string gateway_config(const std::string& device, int nmea_port) {
  return "serial: {device: " + device + ", reconnect_initial_s: 0.1, reconnect_max_s: 0.5}\n" +
         "nmea: {host: 127.0.0.1, port: " + std::to_string(nmea_port) +
         ", reconnect_initial_s: 0.1, reconnect_max_s: 0.5}\nheartbeat_period_s: 0.1\n";
}

// The gateway drives the simulated boat: at rest its state is the truth; 30 rev/s for 4 s
// moves the hull and the state tracks the truth within the GNSS noise.
void drive_and_track(Bus& bus, const std::function<std::string()>& log) {
  ASSERT_TRUE(valid_state_within(bus, 15s)) << log();
  ASSERT_TRUE(eventually([&] { return bus.command_matched() > 0; }, 5s)) << log();
  std::this_thread::sleep_for(1s);

  // At rest at the paper scenario's start (0.7, 0.4), heading 1.4834 rad.
  auto at_rest = *bus.state();
  auto truth = bus.truth_at(at_rest.header().stamp_ns());
  ASSERT_TRUE(truth) << log();
  EXPECT_NEAR(at_rest.pose().x(), truth->pose().x(), 0.08);
  EXPECT_NEAR(at_rest.pose().y(), truth->pose().y(), 0.08);
  EXPECT_NEAR(at_rest.pose().psi(), truth->pose().psi(), 0.05);

  // 30 rev/s (1800 rpm, outside the dead band) for 4 s at 20 Hz, through the firmware.
  double worst_m = 0.0, worst_rad = 0.0;
  int compared = 0;
  const auto end = Clock::now() + 4s;
  while (Clock::now() < end) {
    bus.send(30.0);
    std::this_thread::sleep_for(50ms);
    const auto s = bus.state();
    if (!s || !valid(*s)) continue;
    const auto t = bus.truth_at(s->header().stamp_ns());
    if (!t || std::llabs(t->header().stamp_ns() - s->header().stamp_ns()) > 30'000'000) continue;
    worst_m =
        std::max(worst_m, std::hypot(s->pose().x() - t->pose().x(), s->pose().y() - t->pose().y()));
    worst_rad = std::max(worst_rad,
                         std::abs(std::remainder(s->pose().psi() - t->pose().psi(), 2.0 * M_PI)));
    ++compared;
  }
  const auto under_way = *bus.state();
  const auto truth_now = bus.truth_at(under_way.header().stamp_ns());
  std::cout << "gateway vs truth under way: worst position error " << worst_m
            << " m, worst heading error " << worst_rad << " rad over " << compared
            << " samples; speed " << under_way.u() << " m/s (truth " << truth_now->u() << ")\n";
  const double moved = (truth_now->pose().x() - truth->pose().x()) * std::cos(truth->pose().psi()) +
                       (truth_now->pose().y() - truth->pose().y()) * std::sin(truth->pose().psi());
  EXPECT_GT(moved, 0.3) << "the command did not move the hull\n" << log();
  // About 40 at 10 Hz; a loaded machine delays samples (30 seen at load ~4 with a build).
  EXPECT_GE(compared, 15);
  // GNSS noise 2 cm, 0.1 s latency at up to ~0.6 m/s, alpha-beta lag: within 0.15 m.
  EXPECT_LT(worst_m, 0.15);
  EXPECT_LT(worst_rad, 0.06);
  EXPECT_NEAR(under_way.u(), truth_now->u(), 0.1);
  EXPECT_EQ(bus.diagnostic("firmware_error"), 0u) << log();
  EXPECT_EQ(bus.diagnostic("firmware_reset"), 0u) << log();  // the board never restarted
}

TEST(GatewayWithSimulator, CommandMovesTheHullAndStateTracksTheTruth) {
  const int domain = test_domain(0);
  const int port = test_port(0);
  const std::string device = temp_path("tito_neri.pty");
  Bus bus(domain);
  ChildProcess sim(
      {HELMSMAN_SIMULATOR, "--domain", std::to_string(domain), "--log-level", "warn", "--config",
       write_file("sim.yaml",
                  "camera: {enabled: false}\nown_ship_io: serial\n"
                  "serial_own_ship: {device_link: " +
                      device + ", nmea_port: " + std::to_string(port) + "}\n")},
      temp_path("sim_stderr.txt"));
  ASSERT_TRUE(eventually([&] { return access(device.c_str(), F_OK) == 0; }, 10s))
      << read_file(temp_path("sim_stderr.txt"));
  ChildProcess gateway({HELMSMAN_GATEWAY, "--domain", std::to_string(domain), "--config",
                        write_file("gw.yaml", gateway_config(device, port))},
                       temp_path("gw_stderr.txt"));
  auto log = [&] {
    return "gateway:\n" + read_file(temp_path("gw_stderr.txt")) + "simulator:\n" +
           read_file(temp_path("sim_stderr.txt"));
  };
  drive_and_track(bus, log);
  EXPECT_EQ(gateway.stop(), 0) << log();
  EXPECT_EQ(sim.stop(), 0) << log();
}

// The same through the lab's ROS 2 interface: the simulator as the bridge (own_ship_io
// ros2), the gateway's ros2 backend, JointState / NavSatFix / telemetry over DDS; heading
// from the telemetry's magnetometer or from the bridge's yaw and Imu.
void drive_through_ros2_bridge(int domain, const std::string& gateway_yaml) {
  Bus bus(domain);
  const std::string tag = std::to_string(domain);
  ChildProcess sim(
      {HELMSMAN_SIMULATOR, "--domain", tag, "--log-level", "warn", "--config",
       write_file("sim_ros2_" + tag + ".yaml", "camera: {enabled: false}\nown_ship_io: ros2\n")},
      temp_path("sim_ros2_stderr_" + tag + ".txt"));
  ChildProcess gateway({HELMSMAN_GATEWAY, "--domain", tag, "--config",
                        write_file("gw_ros2_" + tag + ".yaml",
                                   "backend: ros2\nheartbeat_period_s: 0.1\n" + gateway_yaml)},
                       temp_path("gw_ros2_stderr_" + tag + ".txt"));
  auto log = [&] {
    return "gateway:\n" + read_file(temp_path("gw_ros2_stderr_" + tag + ".txt")) + "simulator:\n" +
           read_file(temp_path("sim_ros2_stderr_" + tag + ".txt"));
  };
  drive_and_track(bus, log);
  EXPECT_EQ(bus.diagnostic("actuation_rejected", "simulator"), 0u) << log();
  EXPECT_EQ(bus.diagnostic("imu_invalid"), 0u) << log();
  EXPECT_EQ(gateway.stop(), 0) << log();
  EXPECT_EQ(sim.stop(), 0) << log();
}

TEST(GatewayWithSimulator, Ros2BridgeCommandMovesTheHullAndStateTracksTheTruth) {
  drive_through_ros2_bridge(test_domain(0), "");
}

TEST(GatewayWithSimulator, Ros2BridgeWithTheYawHeadingSource) {
  drive_through_ros2_bridge(test_domain(1), "heading: {source: yaw}\n");
}

// The test plays the boat: a pty whose master end is the firmware, and an NMEA server.
class FakeBoat {
 public:
  FakeBoat() : frame_(vessel_io::Datum{}) {
    master_ = posix_openpt(O_RDWR | O_NOCTTY);
    grantpt(master_);
    unlockpt(master_);
    device_ = ptsname(master_);
    slave_ = ::open(device_.c_str(), O_RDWR | O_NOCTTY);  // keeps the pty up between opens
    termios t{};
    tcgetattr(slave_, &t);
    cfmakeraw(&t);
    tcsetattr(slave_, TCSANOW, &t);
    fcntl(master_, F_SETFL, fcntl(master_, F_GETFL) | O_NONBLOCK);
    listen_ = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK, 0);
    const int yes = 1;
    setsockopt(listen_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(listen_, reinterpret_cast<sockaddr*>(&a), sizeof a);
    socklen_t len = sizeof a;
    getsockname(listen_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
    ::listen(listen_, 2);
    thread_ = std::thread([this] { run(); });
  }
  ~FakeBoat() {
    stop_ = true;
    thread_.join();
    if (client_ >= 0) ::close(client_);
    ::close(listen_);
    ::close(slave_);
    ::close(master_);
  }
  const std::string& device() const { return device_; }
  int port() const { return port_; }
  void set_fix_quality(int q) { quality_ = q; }
  void drop_nmea_client() { drop_ = true; }
  void send_raw(const std::string& bytes) {
    std::lock_guard lock(m_);
    pending_ += bytes;
  }
  std::uint64_t nmea_connections() const { return connections_; }
  // Reference lines the gateway wrote, with their arrival time.
  std::vector<std::pair<Clock::time_point, std::string>> references() {
    std::lock_guard lock(m_);
    return references_;
  }

 private:
  void run() {
    auto next_telemetry = Clock::now(), next_fix = Clock::now();
    double clock_ms = 0.0;
    while (!stop_) {
      read_host();
      const auto now = Clock::now();
      if (now >= next_telemetry) {
        vessel_io::Telemetry t;
        t.arduino_clock_ms = clock_ms += 40.0;
        // The firmware's BNO055 axes (z up): heading 0.5 rad, at rest.
        t.accelerometer_mps2 = {0.0, 0.0, 9.81};
        t.gyro_radps = {0.0, 0.0, 0.0};
        t.magnetometer_ut = {18.0 * std::cos(0.5), 18.0 * std::sin(0.5), -45.0};
        std::string bytes = vessel_io::format_telemetry(t);
        {
          std::lock_guard lock(m_);
          bytes += pending_;
          pending_.clear();
        }
        [[maybe_unused]] const auto n = ::write(master_, bytes.data(), bytes.size());
        next_telemetry += 40ms;
      }
      serve_nmea(now, next_fix);
      std::this_thread::sleep_for(1ms);
    }
  }
  void read_host() {
    char buf[1024];
    const ssize_t n = ::read(master_, buf, sizeof buf);
    if (n <= 0) return;
    const auto at = Clock::now();
    std::lock_guard lock(m_);
    for (auto& l : lines_.feed(std::string_view(buf, static_cast<std::size_t>(n)))) {
      references_.emplace_back(at, l);
    }
  }
  void serve_nmea(Clock::time_point now, Clock::time_point& next_fix) {
    const int c = ::accept(listen_, nullptr, nullptr);
    if (c >= 0) {
      if (client_ >= 0) ::close(client_);
      client_ = c;
      ++connections_;
    }
    if (drop_.exchange(false) && client_ >= 0) {
      ::close(client_);
      client_ = -1;
    }
    if (now < next_fix || client_ < 0) return;
    next_fix += 200ms;
    const auto g = frame_.to_geodetic({2.0, 3.0, 0.0});
    vessel_io::FixReport f;
    f.utc_s_of_day = std::fmod(static_cast<double>(utc_ns()) * 1e-9, 86400.0);
    f.latitude_deg = g.latitude_deg;
    f.longitude_deg = g.longitude_deg;
    f.quality = quality_;
    const std::string s = quality_ == 0
                              ? vessel_io::nmea_sentence("GNGGA,120000.00,,,,,0,00,99.9,,M,,M,,")
                              : vessel_io::format_gga(f) + vessel_io::format_rmc(f);
    ::send(client_, s.data(), s.size(), MSG_NOSIGNAL);
  }

  vessel_io::LocalFrame frame_;
  int master_ = -1, slave_ = -1, listen_ = -1, client_ = -1, port_ = 0;
  std::string device_;
  std::atomic<bool> stop_{false}, drop_{false};
  std::atomic<int> quality_{4};
  std::atomic<std::uint64_t> connections_{0};
  std::mutex m_;
  std::string pending_;
  vessel_io::LineAssembler lines_;
  std::vector<std::pair<Clock::time_point, std::string>> references_;
  std::thread thread_;
};

double quantile_ms(std::vector<double> v, double q) {
  if (v.empty()) return -1.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

// "gw_<test name>" + suffix: the fixture's own file names.
std::string test_file(const std::string& suffix) {
  return std::string("gw_") + ::testing::UnitTest::GetInstance()->current_test_info()->name() +
         suffix;
}

// The gateway on a fake boat.
class GatewayOnAFakeBoat : public ::testing::Test {
 protected:
  GatewayOnAFakeBoat()
      : bus(domain),
        stderr_path(temp_path(test_file("_stderr.txt"))),
        gateway({HELMSMAN_GATEWAY, "--domain", std::to_string(domain), "--config",
                 write_file(test_file(".yaml"), gateway_config(boat.device(), boat.port()))},
                stderr_path) {}
  std::string log() const { return read_file(stderr_path); }

  FakeBoat boat;
  const int domain = test_domain(1);
  Bus bus;
  const std::string stderr_path;
  ChildProcess gateway;
};

TEST_F(GatewayOnAFakeBoat, CommandsReachTheWireAndAStaleOneGivesZeroWithinOnePeriod) {
  ASSERT_TRUE(valid_state_within(bus, 15s)) << log();
  ASSERT_TRUE(eventually([&] { return bus.command_matched() > 0; }, 5s)) << log();
  const auto s = *bus.state();
  EXPECT_NEAR(s.pose().x(), 2.0, 0.01);
  EXPECT_NEAR(s.pose().y(), 3.0, 0.01);
  EXPECT_NEAR(s.pose().psi(), 0.5, 0.01);

  // The gateway's reader can match this writer later than the writer matched it (a loaded
  // machine): a first command, repeated until its line is on the wire, before timing any.
  ASSERT_TRUE(eventually(
      [&] {
        bus.send(9.0, 0.1);  // 540 rpm
        const auto refs = boat.references();
        return std::any_of(refs.begin(), refs.end(),
                           [](const auto& r) { return r.second.rfind("r540.0;", 0) == 0; });
      },
      10s))
      << log();

  // Each command with its own value: the line carrying it, and how long it took.
  std::vector<double> latency_ms;
  for (int i = 0; i < 40; ++i) {
    const double rps = 10.0 + 0.5 * i;  // 600 .. 1170 rpm
    const std::string want = "r" + std::to_string(static_cast<int>(rps * 60.0)) + ".0;";
    const auto sent = Clock::now();
    bus.send(rps, 0.1);
    const bool seen = eventually(
        [&] {
          for (const auto& [at, line] : boat.references()) {
            if (at >= sent && line.rfind(want, 0) == 0) {
              latency_ms.push_back(std::chrono::duration<double, std::milli>(at - sent).count());
              return true;
            }
          }
          return false;
        },
        3s);  // generous: a loaded build machine can stall a process that long
    ASSERT_TRUE(seen) << "no reference " << want << " on the wire\n" << log();
    std::this_thread::sleep_for(20ms);
  }
  std::cout << "thruster_command -> reference line on the pty: p50 " << quantile_ms(latency_ms, 0.5)
            << " ms, p99 " << quantile_ms(latency_ms, 0.99) << " ms (" << latency_ms.size()
            << " commands)\n";
  EXPECT_LT(quantile_ms(latency_ms, 0.5), 50.0);  // at once, not at the next 50 ms period

  // The commands stop: a zero reference within command_timeout_s (0.25) + one period (0.05).
  const auto last_sent = Clock::now();
  bus.send(20.0, 0.1);
  std::this_thread::sleep_for(1s);
  std::optional<double> zero_after_s;
  for (const auto& [at, line] : boat.references()) {
    if (at > last_sent && line.rfind("r0.0;0.0;0.000;", 0) == 0) {
      zero_after_s = std::chrono::duration<double>(at - last_sent).count();
      break;
    }
  }
  ASSERT_TRUE(zero_after_s) << log();
  std::cout << "stale command -> zero reference after " << *zero_after_s << " s\n";
  EXPECT_GT(*zero_after_s, 0.2);
  EXPECT_LT(*zero_after_s, 0.25 + 0.05 + 0.1);  // + scheduling slack on a loaded machine
  EXPECT_EQ(boat.references().back().second, "r0.0;0.0;0.000;6;6");  // still zero, angles held
  EXPECT_TRUE(eventually([&] { return bus.diagnostic("thruster_command_stale") >= 1; }, 2s));
  EXPECT_EQ(gateway.stop(), 0) << log();
}

TEST_F(GatewayOnAFakeBoat, BadInputIsCountedNoFixInvalidatesAndLinksReconnect) {
  ASSERT_TRUE(valid_state_within(bus, 15s)) << log();

  boat.send_raw("t;1;2;3\n[Error] wrong number of ';'\n" + std::string(400, 'x') + "\n" +
                std::string("\x01\x02\xfe\n", 4) + "t;a;b;c;d;e;f;g;h;i;j;k;l;m;n;o;p;q;r;s;t;u\n");
  EXPECT_TRUE(eventually(
      [&] {
        return bus.diagnostic("serial_line_wrong_field_count") >= 1 &&
               bus.diagnostic("firmware_error") >= 1 &&
               bus.diagnostic("serial_line_too_long") >= 1 &&
               bus.diagnostic("serial_line_binary_noise") >= 1 &&
               bus.diagnostic("serial_line_not_a_number") >= 1;
      },
      3s))
      << log();
  ASSERT_TRUE(bus.state() && valid(*bus.state())) << "bad lines must not invalidate the state";

  // The receiver loses its fix: vessel_state invalid within fix_timeout_s (1 s).
  boat.set_fix_quality(0);
  const auto lost = Clock::now();
  ASSERT_TRUE(eventually(
      [&] {
        auto s = bus.state();
        return s && (s->valid_mask() & msg::STATE_POSITION_VALID) == 0;
      },
      3s))
      << log();
  const double invalid_after_s = std::chrono::duration<double>(Clock::now() - lost).count();
  EXPECT_LT(invalid_after_s, 1.6);
  EXPECT_TRUE(eventually([&] { return bus.diagnostic("gnss_no_fix") >= 1; }, 2s));
  boat.set_fix_quality(4);
  ASSERT_TRUE(valid_state_within(bus, 3s)) << log();

  // The receiver drops the TCP connection: the gateway connects again by itself.
  const auto before = boat.nmea_connections();
  boat.drop_nmea_client();
  EXPECT_TRUE(eventually([&] { return boat.nmea_connections() > before; }, 5s)) << log();
  EXPECT_TRUE(eventually([&] { return bus.diagnostic("nmea_link_lost") >= 1; }, 2s)) << log();
  EXPECT_TRUE(eventually([&] { return bus.diagnostic("nmea_reconnected") >= 1; }, 2s)) << log();
  EXPECT_EQ(gateway.stop(), 0) << log();
}

// The test plays the lab's ROS 2 bridge (the contract's tito_neri role): good samples give
// a valid state; NaN fixes, telemetry of the wrong length or with NaN, NaN yaw and Imu are
// counted and never move or validate the state; without a command the reference is zero.
class FakeRos2Bridge {
  using Float32 = std_msgs::msg::dds_::Float32_;
  using Float32MultiArray = std_msgs::msg::dds_::Float32MultiArray_;
  using Imu = sensor_msgs::msg::dds_::Imu_;
  using JointState = sensor_msgs::msg::dds_::JointState_;
  using NavSatFix = sensor_msgs::msg::dds_::NavSatFix_;

 public:
  explicit FakeRos2Bridge(int domain)
      : p_(on_domain(domain), contract::embedded(), "tito_neri", nullptr),
        telemetry_(p_.writer<Float32MultiArray>(name("rt/{vessel_id}/telemetry"),
                                                resolved("rt/{vessel_id}/telemetry"))),
        yaw_(p_.writer<Float32>(name("rt/{vessel_id}/state/yaw"),
                                resolved("rt/{vessel_id}/state/yaw"))),
        imu_(p_.writer<Imu>(name("rt/{vessel_id}/telemetry/imu"),
                            resolved("rt/{vessel_id}/telemetry/imu"))),
        fix_(p_.writer<NavSatFix>(name("rt/{vessel_id}/telemetry/gnss/fix"),
                                  resolved("rt/{vessel_id}/telemetry/gnss/fix"))),
        actuation_(p_.reader<JointState>(name("rt/{vessel_id}/reference/actuation"),
                                         resolved("rt/{vessel_id}/reference/actuation"),
                                         [this](const JointState& j, const auto&) {
                                           std::lock_guard lock(m_);
                                           references_.push_back(j);
                                         })) {}

  void telemetry(double psi, std::size_t numbers = 21, bool nan = false) {
    vessel_io::Telemetry t;
    t.arduino_clock_ms = clock_ms_ += 40.0;
    // The firmware's BNO055 vectors (z up, as the gateway's default heading.imu_axes).
    t.accelerometer_mps2 = {0.0, 0.0, 9.81};
    t.gyro_radps = {0.0, 0.0, 0.0};
    t.magnetometer_ut = {18.0 * std::cos(psi), 18.0 * std::sin(psi), -45.0};
    Float32MultiArray m;
    auto data = vessel_io::ros2::encode_telemetry(t);
    data.resize(numbers, 1.0f);
    if (nan) data[16] = std::numeric_limits<float>::quiet_NaN();
    m.data_(data);
    telemetry_.write(m);
  }
  void fix(double north, double east, double latitude_override = 0.0) {
    const auto g = frame_.to_geodetic({north, east, 0.0});
    vessel_io::FixReport r;
    r.latitude_deg = latitude_override != 0.0 ? latitude_override : g.latitude_deg;
    r.longitude_deg = g.longitude_deg;
    const auto f = vessel_io::ros2::to_navsatfix(r, utc_ns());
    NavSatFix m;
    m.header_().stamp_().sec_(static_cast<std::int32_t>(f.stamp_ns / 1'000'000'000));
    m.header_().stamp_().nanosec_(static_cast<std::uint32_t>(f.stamp_ns % 1'000'000'000));
    m.status_().status_(static_cast<std::uint8_t>(f.status));
    m.latitude_(f.latitude_deg);
    m.longitude_(f.longitude_deg);
    m.position_covariance_(f.position_covariance);
    m.position_covariance_type_(static_cast<std::uint8_t>(f.position_covariance_type));
    fix_.write(m);
  }
  void bad_yaw_and_imu() {
    Float32 y;
    y.data_(std::numeric_limits<float>::quiet_NaN());
    yaw_.write(y);
    Imu i;
    i.angular_velocity_().z_(std::numeric_limits<double>::infinity());
    imu_.write(i);
  }
  std::vector<JointState> references() {
    std::lock_guard lock(m_);
    return references_;
  }
  int actuation_matched() const { return actuation_.matched(); }

 private:
  static std::string name(const char* topic) { return topic; }
  static std::string resolved(const char* topic) {
    return contract::resolve_name(topic, contract::kLabVesselId);
  }

  bus::Participant p_;
  vessel_io::LocalFrame frame_{vessel_io::Datum{}};
  double clock_ms_ = 0.0;
  bus::Writer<Float32MultiArray> telemetry_;
  bus::Writer<Float32> yaw_;
  bus::Writer<Imu> imu_;
  bus::Writer<NavSatFix> fix_;
  std::mutex m_;
  std::vector<JointState> references_;
  bus::Reader<JointState> actuation_;
};

TEST(GatewayOnAFakeRos2Bridge, BadSamplesAreCountedAndNeverMoveOrValidateTheState) {
  const int domain = test_domain(1);
  Bus bus(domain);
  FakeRos2Bridge bridge(domain);
  const std::string err = temp_path("gw_fake_ros2_stderr.txt");
  ChildProcess gateway(
      {HELMSMAN_GATEWAY, "--domain", std::to_string(domain), "--config",
       write_file("gw_fake_ros2.yaml", "backend: ros2\nheartbeat_period_s: 0.1\n")},
      err);
  ASSERT_TRUE(eventually(
      [&] {
        bridge.telemetry(0.5);
        bridge.fix(2.0, 3.0);
        std::this_thread::sleep_for(40ms);
        const auto s = bus.state();
        return s && valid(*s);
      },
      15s))
      << read_file(err);
  EXPECT_NEAR(bus.state()->pose().x(), 2.0, 0.01);
  EXPECT_NEAR(bus.state()->pose().y(), 3.0, 0.01);
  EXPECT_NEAR(bus.state()->pose().psi(), 0.5, 0.01);

  // Bad samples between good ones: 5 s at 25 Hz.
  double worst_m = 0.0;
  for (int i = 0; i < 125; ++i) {
    bridge.telemetry(0.5);
    if (i % 5 == 0) {
      bridge.fix(40.0, -30.0, std::nan(""));  // NaN latitude: a fix with no position
      bridge.telemetry(0.5, 20);              // one number short
      bridge.telemetry(0.5, 21, true);        // NaN magnetometer
      bridge.bad_yaw_and_imu();
      bridge.fix(2.0, 3.0);
    }
    std::this_thread::sleep_for(40ms);
    if (const auto s = bus.state(); s && valid(*s)) {
      worst_m = std::max(worst_m, std::hypot(s->pose().x() - 2.0, s->pose().y() - 3.0));
    }
  }
  EXPECT_LT(worst_m, 0.02) << "a bad sample moved the state";
  EXPECT_TRUE(eventually(
      [&] {
        return bus.diagnostic("navsatfix_non_finite") >= 20 &&
               bus.diagnostic("telemetry_wrong_length") >= 20 &&
               bus.diagnostic("telemetry_non_finite") >= 20 &&
               bus.diagnostic("yaw_invalid") >= 20 && bus.diagnostic("imu_invalid") >= 20;
      },
      3s))
      << read_file(err);

  // A lab node takes over on the priority channel: the heartbeat says so.
  bus::Participant operator_role(on_domain(domain), contract::embedded(), "ros2_operator", nullptr);
  const char* prio = "rt/{vessel_id}/reference/actuation_prio";
  auto takeover = operator_role.writer<sensor_msgs::msg::dds_::JointState_>(
      prio, contract::resolve_name(prio, contract::kLabVesselId));
  EXPECT_TRUE(eventually(
      [&] {
        takeover.write(sensor_msgs::msg::dds_::JointState_{});
        std::this_thread::sleep_for(40ms);
        return bus.diagnostic("operator_override") >= 1;
      },
      5s))
      << read_file(err);

  // No command ever: every reference the bridge got is zero; the fixes stop: invalid.
  const auto refs = bridge.references();
  ASSERT_FALSE(refs.empty()) << "the gateway sent no reference";
  for (const auto& j : refs) {
    for (std::size_t i = 0; i < 3; ++i) ASSERT_EQ(j.velocity_()[i], 0.0) << j.name_()[i];
  }
  const auto stopped = Clock::now();
  ASSERT_TRUE(eventually(
      [&] {
        bridge.telemetry(0.5);
        std::this_thread::sleep_for(40ms);
        const auto s = bus.state();
        return s && (s->valid_mask() & msg::STATE_POSITION_VALID) == 0;
      },
      3s));
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - stopped).count(), 1.6);
  // The heartbeat (every 0.1 s) may still carry the count from before.
  EXPECT_TRUE(eventually([&] { return bus.diagnostic("gnss_fix_lost") >= 1; }, 2s));
  EXPECT_EQ(gateway.stop(), 0) << read_file(err);
}

// References the lab's bridge must refuse (the simulator playing it): a JointState whose
// arrays do not match its names, NaN values, unknown joints. Counted in the simulator's
// heartbeat; the hull does not move.
TEST(GatewayWithSimulator, Ros2BridgeRefusesBadJointStatesAndTheHullStays) {
  const int domain = test_domain(0);
  Bus bus(domain);
  ChildProcess sim(
      {HELMSMAN_SIMULATOR, "--domain", std::to_string(domain), "--log-level", "warn", "--config",
       write_file("sim_ros2_bad.yaml",
                  "camera: {enabled: false}\nown_ship_io: ros2\n"
                  "heartbeat_period_s: 0.1\n")},
      temp_path("sim_ros2_bad_stderr.txt"));
  using JointState = sensor_msgs::msg::dds_::JointState_;
  bus::Participant gateway_role(on_domain(domain), contract::embedded(), "vessel_gateway", nullptr);
  const char* topic = "rt/{vessel_id}/reference/actuation";
  auto actuation =
      gateway_role.writer<JointState>(topic, contract::resolve_name(topic, contract::kLabVesselId));
  ASSERT_TRUE(eventually([&] { return actuation.matched() > 0; }, 15s))
      << read_file(temp_path("sim_ros2_bad_stderr.txt"));
  ASSERT_TRUE(eventually([&] { return bus.truth_at(0).has_value(); }, 5s));
  const auto start = *bus.truth_at(utc_ns());
  const auto until = Clock::now() + 3s;
  while (Clock::now() < until) {
    JointState wrong_count;  // five names, two velocities: ignored whole
    wrong_count.name_({"SB_aft_thruster_propeller", "PS_aft_thruster_propeller",
                       "BOW_thruster_propeller", "SB_aft_thruster_joint", "PS_aft_thruster_joint"});
    wrong_count.velocity_({3000.0, 3000.0});
    actuation.write(wrong_count);
    JointState nan_and_unknown;  // NaN speeds kept at 0, an unknown joint ignored
    nan_and_unknown.name_({"SB_aft_thruster_propeller", "PS_aft_thruster_propeller", "rudder"});
    nan_and_unknown.velocity_({std::nan(""), std::nan(""), 3000.0});
    actuation.write(nan_and_unknown);
    std::this_thread::sleep_for(50ms);
  }
  const auto end = *bus.truth_at(utc_ns());
  EXPECT_LT(std::hypot(end.pose().x() - start.pose().x(), end.pose().y() - start.pose().y()), 0.05)
      << "a refused reference moved the hull";
  EXPECT_TRUE(eventually(
      [&] {
        return bus.diagnostic("actuation_rejected", "simulator") >= 20 &&
               bus.diagnostic("actuation_non_finite", "simulator") >= 40 &&
               bus.diagnostic("actuation_unknown_joint", "simulator") >= 20;
      },
      3s))
      << read_file(temp_path("sim_ros2_bad_stderr.txt"));
  EXPECT_EQ(sim.stop(), 0);
}

TEST(Gateway, BadConfigurationExitsTwoNamingTheKey) {
  expect_config_rejected(HELMSMAN_GATEWAY, {"--set", "backend=ros2", "--set", "ros2.vessel_id=a/b"},
                         "ros2.vessel_id");
  expect_config_rejected(
      HELMSMAN_GATEWAY,
      {"--config", write_file("gw_typo.yaml", "serial: {baud: 115200, buad: 9600}\n")},
      "serial.buad");
  expect_config_rejected(HELMSMAN_GATEWAY, {"--set", "serial.field_order=bow_first"},
                         "serial.field_order");
}

}  // namespace
}  // namespace helmsman::test
