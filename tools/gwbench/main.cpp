// helmsman-gwbench: the vessel gateway's latency on the boat's wire protocols
// (./helmsman bench gateway). helmsman-gateway runs as its own process against a boat this
// tool plays: the firmware's pseudo-terminal and the receiver's NMEA server, both served by
// one poll()-driven thread, so a line is timed when it can first be read, not at the next
// turn of a polling loop.
//  - command_to_wire: a thruster_command sample written (control's QoS) -> its reference
//    line readable on the pty's firmware end;
//  - fix_to_state: a GGA sentence sent on the NMEA link -> the vessel_state it causes
//    received (vessel_state's QoS); fix_to_state_dds is the DDS part of it (the sample's
//    source -> reception timestamps, one system clock);
//  - pty_hop: a line written on the pty's host end -> readable on the firmware end, the
//    kernel's share of command_to_wire, measured in the same run.
// The ros2 backend against the lab's ROS 2 bridge this tool plays (a bus participant in the
// contract's tito_neri role, topics rt/<VESSEL_ID>/...):
//  - command_to_wire: a thruster_command sample written -> the JointState with its rpm
//    received on rt/<VESSEL_ID>/reference/actuation;
//  - fix_to_state: a NavSatFix published (telemetry running, so heading is valid and every
//    telemetry sample publishes a state too) -> the vessel_state whose position is the fix's.
// Figures are per backend, keys "<backend>.<figure>"; a backend is one entry of kBackends
// (a new gateway backend adds its bench function there, the same figure names where they
// apply).
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sched.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "helmsman/bus/participant.hpp"
#include "helmsman/bus/ros2_header.hpp"
#include "helmsman/cli/cli.hpp"
#include "helmsman/contract/contract.hpp"
#include "helmsman/machine/machine.hpp"
#include "helmsman/support/child_process.hpp"
#include "helmsman/support/statistics.hpp"
#include "helmsman/vessel_io/firmware_protocol.hpp"
#include "helmsman/vessel_io/local_frame.hpp"
#include "helmsman/vessel_io/nmea.hpp"
#include "helmsman/vessel_io/ros2_interface.hpp"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using Figures = std::vector<std::pair<std::string, double>>;

double ms_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

std::int64_t utc_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// What the gateway produced, as text, with the time each became visible here; waited for by
// prefix (every sample's text distinct, so each is matched to what caused it).
class Arrivals {
 public:
  void add(Clock::time_point at, std::string what) {
    std::lock_guard lock(m_);
    seen_.emplace_back(at, std::move(what));
    cv_.notify_all();
  }
  // Waits for an arrival starting with `prefix` at or after `since`: its time.
  std::optional<Clock::time_point> wait(const std::string& prefix, Clock::time_point since,
                                        std::chrono::milliseconds timeout) {
    std::unique_lock lock(m_);
    std::optional<Clock::time_point> found;
    cv_.wait_for(lock, timeout, [&] {
      for (auto it = seen_.rbegin(); it != seen_.rend() && it->first >= since; ++it) {
        if (it->second.rfind(prefix, 0) == 0) found = it->first;
      }
      return found.has_value();
    });
    return found;
  }
  void clear() {
    std::lock_guard lock(m_);
    seen_.clear();
  }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  std::vector<std::pair<Clock::time_point, std::string>> seen_;
};

// The Tito Neri as the gateway hears it: a pty whose master end is the firmware and an NMEA
// server with one client. Every line the gateway writes is kept with the time it became
// readable.
class BenchBoat {
 public:
  BenchBoat() {
    master_ = posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (master_ < 0 || grantpt(master_) != 0 || unlockpt(master_) != 0) {
      throw std::runtime_error("cannot open a pseudo-terminal");
    }
    device_ = ptsname(master_);
    host_ = ::open(device_.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);  // keeps the pty up
    termios t{};
    tcgetattr(host_, &t);
    cfmakeraw(&t);
    tcsetattr(host_, TCSANOW, &t);
    fcntl(master_, F_SETFL, fcntl(master_, F_GETFL) | O_NONBLOCK);
    listen_ = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    if (::bind(listen_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
        ::listen(listen_, 2) != 0 ||
        getsockname(listen_, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
      throw std::runtime_error("cannot listen for the NMEA client");
    }
    port_ = ntohs(a.sin_port);
    thread_ = std::thread([this] { serve(); });
  }
  ~BenchBoat() {
    stop_ = true;
    thread_.join();
    for (int fd : {client_.load(), listen_, host_, master_}) {
      if (fd >= 0) ::close(fd);
    }
  }
  const std::string& device() const { return device_; }
  int port() const { return port_; }
  bool nmea_connected() const { return client_ >= 0; }

  Arrivals& lines() { return lines_; }  // the lines the gateway wrote, when readable
  // To the host (the gateway), as the firmware would send it.
  void to_host(const std::string& bytes) {
    std::lock_guard lock(write_m_);
    [[maybe_unused]] const auto n = ::write(master_, bytes.data(), bytes.size());
  }
  // On the host's end of the pty, as the gateway writes its references.
  void as_host(const std::string& bytes) {
    [[maybe_unused]] const auto n = ::write(host_, bytes.data(), bytes.size());
  }
  bool to_nmea_client(const std::string& bytes) {
    const int c = client_;
    return c >= 0 && ::send(c, bytes.data(), bytes.size(), MSG_NOSIGNAL) ==
                         static_cast<ssize_t>(bytes.size());
  }

 private:
  void serve() {
    while (!stop_) {
      pollfd fds[3] = {{master_, POLLIN, 0}, {listen_, POLLIN, 0}, {client_, POLLIN, 0}};
      if (::poll(fds, client_ >= 0 ? 3 : 2, 50) <= 0) continue;
      const auto at = Clock::now();
      if (fds[0].revents & POLLIN) read_firmware_end(at);
      if (fds[1].revents & POLLIN) accept_client();
      if (client_ >= 0 && (fds[2].revents & (POLLIN | POLLHUP))) drain_client();
    }
  }
  void read_firmware_end(Clock::time_point at) {
    char buf[4096];
    const ssize_t n = ::read(master_, buf, sizeof buf);
    if (n <= 0) return;
    for (auto& l : assembler_.feed(std::string_view(buf, static_cast<std::size_t>(n)))) {
      lines_.add(at, std::move(l));
    }
  }
  void accept_client() {
    const int c = ::accept4(listen_, nullptr, nullptr, SOCK_CLOEXEC);
    if (c < 0) return;
    const int old = client_.exchange(c);
    if (old >= 0) ::close(old);
  }
  void drain_client() {  // the gateway sends nothing; a read of 0 is a hang-up
    char buf[256];
    if (::recv(client_, buf, sizeof buf, MSG_DONTWAIT) == 0) ::close(client_.exchange(-1));
  }

  int master_ = -1, host_ = -1, listen_ = -1, port_ = 0;
  std::atomic<int> client_{-1};
  std::string device_;
  std::atomic<bool> stop_{false};
  std::mutex write_m_;
  helmsman::vessel_io::LineAssembler assembler_;
  Arrivals lines_;
  std::thread thread_;
};

// A vessel_state's position (to 0.1 mm, the fixes are whole centimetres) and whether its
// heading is valid, as text.
std::string state_text(double north_m, double east_m, bool heading_valid) {
  char text[64];
  std::snprintf(text, sizeof text, "%.4f %.4f%s", north_m, east_m, heading_valid ? " heading" : "");
  return text;
}

helmsman::bus::ParticipantConfig on_domain(int domain) {
  helmsman::bus::ParticipantConfig c;
  c.domain = domain;
  return c;
}

// Control's side of the bus: writes thruster_command, counts vessel_state samples and keeps
// each one's state_text (when it came).
class Control {
 public:
  explicit Control(int domain)
      : participant_(on_domain(domain), helmsman::contract::embedded(), "control", nullptr),
        commands_(participant_.writer<helmsman::msg::ThrusterCommand>("helmsman/thruster_command")),
        states_(participant_.reader<helmsman::msg::VesselState>(
            "helmsman/vessel_state", [this](const auto& s, const helmsman::bus::SampleMeta& m) {
              std::lock_guard lock(m_);
              ++count_;
              received_ = Clock::now();
              dds_ms_ =
                  static_cast<double>(m.reception_timestamp_ns - m.source_timestamp_ns) * 1e-6;
              cv_.notify_all();
              states_text_.add(received_, state_text(s.pose().x(), s.pose().y(),
                                                     (s.valid_mask() &
                                                      helmsman::msg::STATE_HEADING_VALID) != 0));
            })) {}
  void send(double rps, std::uint64_t seq) {
    helmsman::msg::ThrusterCommand c;
    c.vessel_id("own");
    c.header().seq(seq);
    c.header().stamp_ns(utc_ns());
    for (auto* a : {&c.port(), &c.starboard()}) a->propeller_speed(rps);
    commands_.write(c);
  }
  std::uint64_t count() {
    std::lock_guard lock(m_);
    return count_;
  }
  // Waits for a state after the `after`-th: when it came and its DDS part [ms].
  std::optional<std::pair<Clock::time_point, double>> wait_state(std::uint64_t after,
                                                                 std::chrono::milliseconds t) {
    std::unique_lock lock(m_);
    if (!cv_.wait_for(lock, t, [&] { return count_ > after; })) return std::nullopt;
    return std::make_pair(received_, dds_ms_);
  }
  bool matched() const { return commands_.matched() > 0 && states_.matched() > 0; }
  Arrivals& states() { return states_text_; }

 private:
  helmsman::bus::Participant participant_;
  helmsman::bus::Writer<helmsman::msg::ThrusterCommand> commands_;
  helmsman::bus::Reader<helmsman::msg::VesselState> states_;
  std::mutex m_;
  std::condition_variable cv_;
  std::uint64_t count_ = 0;
  Clock::time_point received_;
  double dds_ms_ = 0.0;
  Arrivals states_text_;
};

struct Options {
  int domain = 43;
  // SCHED_FIFO for this process's threads: the bench stands in for hardware (the firmware's
  // UART, the receiver), which does not wait for a core; 0 = the normal scheduler.
  int realtime_priority = 0;
  int samples = 300;
  double spacing_s = 0.05;  // between samples: control's 20 Hz
  std::string gateway = HELMSMAN_BINARY_DIR "/services/gateway/helmsman-gateway";
};

void add_quantiles(Figures& f, const std::string& name, const std::vector<double>& ms) {
  using helmsman::support::quantile;
  f.emplace_back(name + "_p50_ms", quantile(ms, 0.5));
  f.emplace_back(name + "_p99_ms", quantile(ms, 0.99));
  f.emplace_back(name + "_max_ms", quantile(ms, 1.0));
}

// An RTK fixed fix at (north, east) m from the default datum, stamped utc_ns.
helmsman::vessel_io::FixReport fix_at(double north_m, double east_m, std::int64_t utc) {
  const helmsman::vessel_io::LocalFrame frame{helmsman::vessel_io::Datum{}};
  const auto g = frame.to_geodetic({north_m, east_m, 0.0});
  helmsman::vessel_io::FixReport f;
  f.utc_s_of_day = std::fmod(static_cast<double>(utc) * 1e-9, 86400.0);
  f.latitude_deg = g.latitude_deg;
  f.longitude_deg = g.longitude_deg;
  return f;
}

std::string gga_now() { return helmsman::vessel_io::format_gga(fix_at(2.0, 3.0, utc_ns())); }

helmsman::vessel_io::Telemetry telemetry_at(double clock_ms) {
  helmsman::vessel_io::Telemetry t;
  t.arduino_clock_ms = clock_ms;
  t.accelerometer_mps2 = {0.0, 0.0, 9.81};  // the BNO055's axes (z up), at rest
  t.gyro_radps = {0.0, 0.0, 0.0};
  t.magnetometer_ut = {18.5, 0.0, -45.5};  // heading north
  return t;
}

// thruster_command -> what the backend writes for it (`wire`, matched by `expected(rpm)`),
// one distinct rpm per sample (never the one before).
std::vector<double> command_to_wire(Arrivals& wire,
                                    const std::function<std::string(int rpm)>& expected,
                                    Control& control, const Options& o, int& lost) {
  std::vector<double> ms;
  for (int i = 0; i < o.samples + 20; ++i) {   // the first 20 warm up
    const double rps = 10.0 + 0.5 * (i % 50);  // 600 .. 2070 rpm, outside the dead band
    const std::string prefix = expected(static_cast<int>(rps * 60.0));
    const auto sent = Clock::now();
    control.send(rps, static_cast<std::uint64_t>(i));
    const auto at = wire.wait(prefix, sent, 500ms);
    if (!at) ++lost;
    if (at && i >= 20) ms.push_back(ms_between(sent, *at));
    std::this_thread::sleep_until(sent + std::chrono::duration<double>(o.spacing_s));
  }
  return ms;
}

// GGA -> vessel_state, with the heading's telemetry stopped so that only fixes publish
// (the serial link is kept up with [Info] lines).
std::vector<double> fix_to_state(BenchBoat& boat, Control& control, const Options& o,
                                 std::vector<double>& dds_ms, int& lost) {
  std::vector<double> ms;
  for (int i = 0; i < o.samples + 20; ++i) {
    const std::string sentence = gga_now();
    boat.to_host("[Info] bench keeps the link up\n");
    std::this_thread::sleep_for(5ms);  // the [Info] line's step is over
    const auto before = control.count();
    const auto sent = Clock::now();
    if (!boat.to_nmea_client(sentence)) throw std::runtime_error("the NMEA client is gone");
    const auto state = control.wait_state(before, 500ms);
    if (!state) ++lost;
    if (state && i >= 20) {
      ms.push_back(ms_between(sent, state->first));
      dds_ms.push_back(state->second);
    }
    std::this_thread::sleep_until(sent + std::chrono::duration<double>(o.spacing_s));
  }
  return ms;
}

// The kernel's pty alone: host end -> firmware end.
std::vector<double> pty_hop(BenchBoat& boat, const Options& o) {
  std::vector<double> ms;
  for (int i = 0; i < o.samples; ++i) {
    const std::string prefix = "probe " + std::to_string(i) + ";";
    const auto sent = Clock::now();
    boat.as_host(prefix + "\n");
    if (const auto at = boat.lines().wait(prefix, sent, 500ms)) ms.push_back(ms_between(sent, *at));
    std::this_thread::sleep_until(sent + 10ms);
  }
  return ms;
}

bool wait_for(const std::function<bool()>& ready, std::chrono::seconds timeout) {
  const auto end = Clock::now() + timeout;
  while (!ready()) {
    if (Clock::now() > end) return false;
    std::this_thread::sleep_for(20ms);
  }
  return true;
}

// helmsman-gateway with `yaml` as its configuration file (removed with it), on o.domain.
class Gateway {
 public:
  Gateway(const Options& o, const std::string& yaml)
      : config_(fs::temp_directory_path() /
                ("helmsman-gwbench-" + std::to_string(getpid()) + ".yaml")),
        process_(start(o, config_, yaml)) {
    if (!process_.started()) throw std::runtime_error("cannot start " + o.gateway);
  }
  ~Gateway() { fs::remove(config_); }
  int stop() { return process_.stop(); }

 private:
  static helmsman::support::ChildProcess start(const Options& o, const fs::path& config,
                                               const std::string& yaml) {
    std::ofstream(config) << yaml;
    return helmsman::support::ChildProcess({o.gateway, "--config", config.string(), "--domain",
                                            std::to_string(o.domain), "--log-level", "warn"});
  }
  fs::path config_;
  helmsman::support::ChildProcess process_;
};

// `tick(n)` every 40 ms (the firmware's 25 Hz) on its own thread while on.
class Ticker {
 public:
  explicit Ticker(std::function<void(int)> tick)
      : thread_([this, tick = std::move(tick)] {
          int n = 0;
          for (auto next = Clock::now(); !stop_; next += 40ms) {
            if (on_) tick(n++);
            std::this_thread::sleep_until(next);
          }
        }) {}
  ~Ticker() {
    stop_ = true;
    thread_.join();
  }
  void pause() { on_ = false; }

 private:
  std::atomic<bool> on_{true}, stop_{false};
  std::thread thread_;
};

Figures finish(Figures f, const Options& o, int lost, int exit_code) {
  f.emplace_back("samples", static_cast<double>(o.samples));
  f.emplace_back("lost", lost);
  f.emplace_back("gateway_exit_code", exit_code);
  return f;
}

Figures bench_serial(const Options& o) {
  BenchBoat boat;
  Gateway gateway(o, "backend: serial\nserial: {device: " + boat.device() +
                         ", reconnect_initial_s: 0.1, reconnect_max_s: 0.5}\n"
                         "nmea: {host: 127.0.0.1, port: " +
                         std::to_string(boat.port()) +
                         ", reconnect_initial_s: 0.1, reconnect_max_s: 0.5}\n");
  Control control(o.domain);
  double clock_ms = 0.0;
  Ticker telemetry([&](int n) {  // the firmware's telemetry and the receiver's 5 Hz fixes
    boat.to_host(helmsman::vessel_io::format_telemetry(telemetry_at(clock_ms += 40.0)));
    if (n % 5 == 0) boat.to_nmea_client(gga_now());
  });
  const bool up = wait_for([&] { return control.matched() && boat.nmea_connected(); }, 20s) &&
                  boat.lines().wait("r", Clock::now(), 5s).has_value();
  if (!up)
    throw std::runtime_error("the gateway did not come up (DDS match, serial and NMEA links)");
  int lost_commands = 0, lost_fixes = 0;
  const auto wire = command_to_wire(
      boat.lines(), [](int rpm) { return "r" + std::to_string(rpm) + ".0;"; }, control, o,
      lost_commands);
  telemetry.pause();
  std::this_thread::sleep_for(1s);  // heading invalid: telemetry no longer publishes
  boat.lines().clear();
  std::vector<double> dds;
  const auto state = fix_to_state(boat, control, o, dds, lost_fixes);
  const auto pty = pty_hop(boat, o);
  if (wire.empty() || state.empty()) throw std::runtime_error("no sample measured");
  Figures f;
  add_quantiles(f, "command_to_wire", wire);
  add_quantiles(f, "fix_to_state", state);
  add_quantiles(f, "fix_to_state_dds", dds);
  add_quantiles(f, "pty_hop", pty);
  return finish(f, o, lost_commands + lost_fixes, gateway.stop());
}

// The lab's ROS 2 bridge as the gateway hears it: a participant in the contract's tito_neri
// role that publishes telemetry and fixes and keeps each actuation reference's starboard rpm.
class BenchBridge {
 public:
  using Float32MultiArray = std_msgs::msg::dds_::Float32MultiArray_;
  using JointState = sensor_msgs::msg::dds_::JointState_;
  using NavSatFix = sensor_msgs::msg::dds_::NavSatFix_;
  static constexpr const char* kVesselId = "RAS_TN_DB";

  explicit BenchBridge(int domain)
      : participant_(on_domain(domain), helmsman::contract::embedded(), "tito_neri", nullptr),
        telemetry_(participant_.writer<Float32MultiArray>(kTelemetry, name(kTelemetry))),
        fix_(participant_.writer<NavSatFix>(kFix, name(kFix))),
        actuation_(participant_.reader<JointState>(
            kActuation, name(kActuation),
            [this](const JointState& m, const helmsman::bus::SampleMeta&) { on_reference(m); })) {}
  void send_telemetry(double clock_ms) {
    Float32MultiArray m;
    m.data_(helmsman::vessel_io::ros2::encode_telemetry(telemetry_at(clock_ms)));
    telemetry_.write(m);
  }
  void send_fix(double north_m, double east_m) {
    const std::int64_t now = utc_ns();
    const auto f = helmsman::vessel_io::ros2::to_navsatfix(fix_at(north_m, east_m, now), now);
    NavSatFix m;
    m.header_(helmsman::bus::ros2_header(f.stamp_ns, "gnss"));
    m.status_().status_(static_cast<std::uint8_t>(static_cast<std::int8_t>(f.status)));
    m.status_().service_(1);  // GPS
    m.latitude_(f.latitude_deg);
    m.longitude_(f.longitude_deg);
    m.altitude_(f.altitude_m);
    m.position_covariance_(f.position_covariance);
    m.position_covariance_type_(static_cast<std::uint8_t>(f.position_covariance_type));
    fix_.write(m);
  }
  // "sb <rpm>" per JointState received: the starboard propeller's reference.
  Arrivals& references() { return references_; }
  bool matched() const {
    return telemetry_.matched() > 0 && fix_.matched() > 0 && actuation_.matched() > 0;
  }

 private:
  static constexpr const char* kActuation = "rt/{vessel_id}/reference/actuation";
  static constexpr const char* kTelemetry = "rt/{vessel_id}/telemetry";
  static constexpr const char* kFix = "rt/{vessel_id}/telemetry/gnss/fix";
  static std::string name(const char* topic) {
    return helmsman::contract::resolve_name(topic, kVesselId);
  }
  void on_reference(const JointState& m) {
    const auto at = Clock::now();
    const auto& names = m.name_();
    for (std::size_t i = 0; i < names.size() && i < m.velocity_().size(); ++i) {
      if (names[i] == helmsman::vessel_io::ros2::kStarboardPropeller) {
        references_.add(at, "sb " + std::to_string(m.velocity_()[i]));
      }
    }
  }
  helmsman::bus::Participant participant_;
  helmsman::bus::Writer<Float32MultiArray> telemetry_;
  helmsman::bus::Writer<NavSatFix> fix_;
  helmsman::bus::Reader<JointState> actuation_;
  Arrivals references_;
};

// NavSatFix -> the vessel_state at its position, with telemetry running (so states also come
// at 25 Hz, at the last fix's position): each fix 1 cm from the one before, 0.1 s apart.
std::vector<double> fix_to_state(BenchBridge& bridge, Control& control, const Options& o,
                                 int& lost) {
  std::vector<double> ms;
  for (int i = 0; i < o.samples + 20; ++i) {
    const double north_m = 2.01 + 0.01 * (i % 40);  // within the jump floor of the one before
    const auto sent = Clock::now();
    bridge.send_fix(north_m, 3.0);
    const auto at = control.states().wait(state_text(north_m, 3.0, true), sent, 500ms);
    if (!at) ++lost;
    if (at && i >= 20) ms.push_back(ms_between(sent, *at));
    std::this_thread::sleep_until(sent + 100ms);
  }
  return ms;
}

// The estimator restarts at every fix (restart_after_s below the fixes' 0.1 s spacing): a
// state's position is then its fix's own, so each state is matched to the fix it reflects;
// the path from NavSatFix to vessel_state is the one of any gain.
Figures bench_ros2(const Options& o) {
  Gateway gateway(o, std::string("backend: ros2\nros2: {vessel_id: ") + BenchBridge::kVesselId +
                         "}\nestimator: {restart_after_s: 0.05}\n");
  BenchBridge bridge(o.domain);
  Control control(o.domain);
  double clock_ms = 0.0;
  std::atomic<bool> receiver_on{true};
  Ticker telemetry([&](int n) {  // the bridge's telemetry and, until fix_to_state, 5 Hz fixes
    bridge.send_telemetry(clock_ms += 40.0);
    if (receiver_on && n % 5 == 0) bridge.send_fix(2.0, 3.0);
  });
  const bool up = wait_for([&] { return control.matched() && bridge.matched(); }, 20s) &&
                  bridge.references().wait("sb ", Clock::now(), 5s).has_value();
  if (!up) throw std::runtime_error("the gateway did not come up (DDS match with the bridge)");
  int lost_commands = 0, lost_fixes = 0;
  const auto wire = command_to_wire(
      bridge.references(), [](int rpm) { return "sb " + std::to_string(static_cast<double>(rpm)); },
      control, o, lost_commands);
  receiver_on = false;  // the heading's telemetry goes on
  const auto state = fix_to_state(bridge, control, o, lost_fixes);
  if (wire.empty() || state.empty()) throw std::runtime_error("no sample measured");
  Figures f;
  add_quantiles(f, "command_to_wire", wire);
  add_quantiles(f, "fix_to_state", state);
  return finish(f, o, lost_commands + lost_fixes, gateway.stop());
}

// One entry per gateway backend (config `backend`): its name, the key prefix.
struct Backend {
  const char* name;
  Figures (*run)(const Options&);
};
constexpr Backend kBackends[] = {{"serial", bench_serial}, {"ros2", bench_ros2}};

double load_average_1min() {
  double load = -1.0;
  if (FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &load) != 1) load = -1.0;
    std::fclose(f);
  }
  return load;
}

// Empty when granted, else why not (the bench runs on, its own wake-ups then in the figures).
std::string request_realtime(int priority) {
  if (priority == 0) return "off";
  sched_param p{};
  p.sched_priority = priority;
  if (::sched_setscheduler(0, SCHED_FIFO, &p) != 0) return std::strerror(errno);
  return {};
}

int run(const Options& o, const std::string& only, bool json) {
  nlohmann::json out;
  // Before any thread starts: they all inherit it.
  const std::string refused = request_realtime(o.realtime_priority);
  out["bench_realtime_priority"] = refused.empty() ? o.realtime_priority : 0;
  if (!refused.empty()) std::cerr << "gateway bench: normal scheduler (" << refused << ")\n";
  const double load_before = load_average_1min();
  for (const auto& b : kBackends) {
    if (only != "all" && only != b.name) continue;
    std::cerr << "gateway bench: " << b.name << " backend, " << o.samples << " samples each\n";
    for (const auto& [key, value] : b.run(o)) {
      out[std::string(b.name) + "." + key] = value;
      std::cerr << "  " << b.name << "." << key << " = " << value << "\n";
    }
  }
  const auto machine = helmsman::machine::describe_machine();
  out["cpu"] = machine.cpu_model;
  out["cores"] = machine.logical_cores;
  out["load_average_1min"] = {load_before, load_average_1min()};
  std::cerr << "machine: " << machine.cpu_model << ", " << machine.logical_cores
            << " cores, load average " << load_before << " before, " << load_average_1min()
            << " after\n";
  if (json) std::cout << out.dump() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  namespace cli = helmsman::cli;
  cli::App app("helmsman-gwbench",
               "The vessel gateway's latency on the boat's wire protocols: thruster_command -> "
               "reference line on the serial device (serial) or JointState (ros2), NMEA fix or "
               "NavSatFix -> vessel_state (p50, p99, max).",
               "0 measured, 1 the gateway did not come up or nothing was measured, 2 bad usage");
  Options o;
  std::string backend = "all";
  bool json = false;
  auto* run_cmd =
      app.add_subcommand("run", "start helmsman-gateway against a bench boat or bridge, measure");
  app.require_subcommand(1);
  run_cmd->add_option("--samples", o.samples, "samples per figure (default 300)")
      ->check(cli::integer(10, 100000));
  run_cmd->add_option("--domain", o.domain, "DDS domain (default 43)")->check(cli::integer(0, 232));
  run_cmd->add_option("--gateway", o.gateway, "the helmsman-gateway executable");
  run_cmd
      ->add_option("--realtime-priority", o.realtime_priority,
                   "SCHED_FIFO priority of the bench's own threads (default 0: normal, as control)")
      ->check(cli::integer(0, 99));
  std::vector<std::string> choices{"all"};
  for (const auto& b : kBackends) choices.emplace_back(b.name);
  run_cmd->add_option("--backend", backend, "which backend (default all)")
      ->check(CLI::IsMember(choices));
  cli::add_json(*run_cmd, json);
  if (const auto code = app.parse_args(argc, argv)) return *code;
  return cli::run(app, [&] { return run(o, backend, json); });
}
