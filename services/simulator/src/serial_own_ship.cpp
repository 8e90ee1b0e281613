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
#include <filesystem>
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

}  // namespace

SerialOwnShip::SerialOwnShip(const SerialOwnShipSettings& s, const AzimuthLayout& layout,
                             std::int64_t epoch_ns)
    : s_(s),
      layout_(layout),
      epoch_ns_(epoch_ns),
      firmware_(s.boat.firmware),
      frame_(s.boat.datum),
      telemetry_period_ns_(static_cast<std::int64_t>(std::llround(1e9 / s.boat.telemetry_rate_hz))),
      sensors_(s.boat, layout) {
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
  return thruster_command(firmware_.output(t_ns), layout_);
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
  write_host(firmware_.telemetry_line(t_ns, sensors_.sample(t_ns, v)));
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
  const auto f = fix_report(m, frame_, epoch_ns_ + m.position_stamp_ns, s_.boat);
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
