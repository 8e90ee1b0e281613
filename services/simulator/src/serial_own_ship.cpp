#include "serial_own_ship.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <spdlog/spdlog.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include "helmsman/vessel_io/nav_estimator.hpp"

namespace helmsman::simulator_service {
namespace {

std::runtime_error system_error(const std::string& what) {
  return std::runtime_error(what + ": " + std::strerror(errno));
}

void set_nonblocking(int fd) { fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK); }

// Raw mode on the slave side: no echo of the host's lines, no CR/LF translation.
void make_raw(int fd) {
  termios t{};
  if (tcgetattr(fd, &t) != 0) return;
  cfmakeraw(&t);
  cfsetispeed(&t, B115200);
  cfsetospeed(&t, B115200);
  tcsetattr(fd, TCSANOW, &t);
}

int listen_tcp(const std::string& host, int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) throw system_error("socket");
  const int yes = 1;
  setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  if (inet_pton(AF_INET, host.c_str(), &a.sin_addr) != 1) {
    ::close(fd);
    throw std::runtime_error("serial_own_ship.nmea_host '" + host + "' is not an IPv4 address");
  }
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(fd, 4) != 0) {
    const auto e = system_error("NMEA server on " + host + ":" + std::to_string(port));
    ::close(fd);
    throw e;
  }
  return fd;
}

// The IMU as the firmware reports it, from the truth (accelerations by differencing) and the
// heading unit of the sensor model (heading and yaw rate, with its noise). Computed in the
// body frame (x forward, y starboard, z down; the accelerometer measures specific force, at
// rest z = -g), sent in the BNO055's own axes as the firmware does (board flat, x forward:
// z up).
vessel_io::FirmwareSensors imu(const vessel::VesselState& now, const vessel::VesselState& before,
                               double dt_s, const vessel::MeasuredState& m,
                               const SerialOwnShipSettings& s) {
  constexpr auto kAxes = vessel_io::ImuAxes::kZUp;
  vessel_io::FirmwareSensors f;
  const double du = dt_s > 0.0 ? (now.u_mps - before.u_mps) / dt_s : 0.0;
  const double dv = dt_s > 0.0 ? (now.v_mps - before.v_mps) / dt_s : 0.0;
  f.accelerometer_mps2 = vessel_io::imu_from_body(
      {du - now.r_radps * now.v_mps, dv + now.r_radps * now.u_mps, -9.81}, kAxes);
  f.gyro_radps = vessel_io::imu_from_body({0.0, 0.0, m.r_radps}, kAxes);
  const double b = s.magnetic_field_horizontal_ut;
  f.magnetometer_ut = vessel_io::imu_from_body(
      {b * std::cos(m.psi_rad), -b * std::sin(m.psi_rad), s.magnetic_field_vertical_ut}, kAxes);
  return f;
}

}  // namespace

SerialOwnShip::SerialOwnShip(const SerialOwnShipSettings& s, const AzimuthLayout& layout,
                             std::int64_t epoch_ns)
    : s_(s),
      layout_(layout),
      epoch_ns_(epoch_ns),
      firmware_(s.firmware),
      frame_(s.datum),
      telemetry_period_ns_(static_cast<std::int64_t>(std::llround(1e9 / s.telemetry_rate_hz))) {
  master_ = posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (master_ < 0 || grantpt(master_) != 0 || unlockpt(master_) != 0) {
    throw system_error("pseudo-terminal");
  }
  device_ = ptsname(master_);
  // Held open so the line settings stay and the master never sees a hang-up between hosts.
  slave_ = ::open(device_.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (slave_ < 0) throw system_error("open " + device_);
  make_raw(slave_);
  set_nonblocking(master_);
  if (!s.device_link.empty()) {
    std::error_code ec;
    std::filesystem::remove(s.device_link, ec);
    std::filesystem::create_symlink(device_, s.device_link, ec);
    if (ec) throw std::runtime_error("symlink " + s.device_link + ": " + ec.message());
  }
  listen_ = listen_tcp(s.nmea_host, s.nmea_port);
  firmware_.reset(0);
  spdlog::info("own ship on its wire protocols: firmware on {}{}, NMEA on {}:{}", device_,
               s.device_link.empty() ? "" : " (" + s.device_link + ")", s.nmea_host, s.nmea_port);
}

SerialOwnShip::~SerialOwnShip() {
  for (int c : clients_) ::close(c);
  if (listen_ >= 0) ::close(listen_);
  if (slave_ >= 0) ::close(slave_);
  if (master_ >= 0) ::close(master_);
  if (!s_.device_link.empty()) {
    std::error_code ec;
    std::filesystem::remove(s_.device_link, ec);
  }
}

vessel::ThrusterCommand SerialOwnShip::exchange(std::int64_t t_ns,
                                                const vessel::VesselSimulator& v) {
  read_host(t_ns);
  if (t_ns >= next_telemetry_ns_) {
    send_telemetry(t_ns, v);
    next_telemetry_ns_ = t_ns + telemetry_period_ns_;
  }
  serve_nmea(v);
  const vessel_io::WireReference o = firmware_.output(t_ns);
  vessel::ThrusterCommand c;
  c.azimuths.resize(layout_.count);
  c.azimuths[layout_.port] = {vessel_io::rpm_to_rps(o.port_rpm),
                              vessel_io::degrees_to_rad(o.port_angle_deg)};
  c.azimuths[layout_.starboard] = {vessel_io::rpm_to_rps(o.starboard_rpm),
                                   vessel_io::degrees_to_rad(o.starboard_angle_deg)};
  c.bow_pwm = o.bow;
  return c;
}

void SerialOwnShip::read_host(std::int64_t t_ns) {
  char buf[4096];
  while (true) {
    const ssize_t n = ::read(master_, buf, sizeof buf);
    if (n <= 0) break;  // EAGAIN: nothing more; EIO: no host has the device open
    for (const auto& line : lines_.feed(std::string_view(buf, static_cast<std::size_t>(n)))) {
      if (const auto answer = firmware_.on_host_line(t_ns, line)) write_host(*answer);
    }
  }
}

void SerialOwnShip::send_telemetry(std::int64_t t_ns, const vessel::VesselSimulator& v) {
  const auto& truth = v.truth();
  const double dt =
      previous_truth_ns_ < 0 ? 0.0 : static_cast<double>(t_ns - previous_truth_ns_) * 1e-9;
  auto sensors = imu(truth, previous_truth_ns_ < 0 ? truth : previous_truth_, dt, v.measured(), s_);
  previous_truth_ = truth;
  previous_truth_ns_ = t_ns;
  const auto& az = v.thrusters().azimuths();
  sensors.measured_rpm_port = vessel_io::rps_to_rpm(az[layout_.port].speed_rps());
  sensors.measured_rpm_starboard = vessel_io::rps_to_rpm(az[layout_.starboard].speed_rps());
  write_host(firmware_.telemetry_line(t_ns, sensors));
}

void SerialOwnShip::write_host(const std::string& bytes) {
  // Nobody reading (no gateway yet): the pty buffer fills and the write fails; dropped, as
  // a real serial line drops what no one listens to.
  [[maybe_unused]] const auto n = ::write(master_, bytes.data(), bytes.size());
}

void SerialOwnShip::serve_nmea(const vessel::VesselSimulator& v) {
  while (true) {
    const int c = ::accept4(listen_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (c < 0) break;
    clients_.push_back(c);
    ++clients_accepted_;
  }
  const auto& m = v.measured();
  if (m.position_seq == last_fix_seq_) return;
  last_fix_seq_ = m.position_seq;
  const std::int64_t utc_ns = epoch_ns_ + m.position_stamp_ns;
  const auto g = frame_.to_geodetic({m.x_m, m.y_m, 0.0});
  vessel_io::FixReport f;
  f.utc_s_of_day = std::fmod(static_cast<double>(utc_ns) * 1e-9, 86400.0);
  f.latitude_deg = g.latitude_deg;
  f.longitude_deg = g.longitude_deg;
  f.altitude_m = g.height_m;
  f.quality = s_.fix_quality;
  f.hdop = s_.hdop;
  f.speed_mps = std::hypot(m.velocity_north_mps, m.velocity_east_mps);
  const double course = std::atan2(m.velocity_east_mps, m.velocity_north_mps);
  f.course_rad = course < 0.0 ? course + 2.0 * std::numbers::pi : course;
  const std::time_t seconds = static_cast<std::time_t>(utc_ns / 1'000'000'000);
  std::tm tm{};
  gmtime_r(&seconds, &tm);
  f.day = tm.tm_mday;
  f.month = tm.tm_mon + 1;
  f.year = tm.tm_year + 1900;
  send_to_clients(vessel_io::format_gga(f) + vessel_io::format_rmc(f) + vessel_io::format_vtg(f));
}

void SerialOwnShip::send_to_clients(const std::string& bytes) {
  for (auto it = clients_.begin(); it != clients_.end();) {
    const ssize_t n = ::send(*it, bytes.data(), bytes.size(), MSG_NOSIGNAL);
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) {
      ::close(*it);
      it = clients_.erase(it);
    } else {
      ++it;
    }
  }
}

}  // namespace helmsman::simulator_service
