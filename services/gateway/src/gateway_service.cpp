#include "gateway_service.hpp"

#include <poll.h>
#include <sched.h>
#include <spdlog/spdlog.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>

#include "convert.hpp"
#include "helmsman/contract/contract.hpp"
#include "links.hpp"

namespace helmsman::gateway_service {
namespace {

constexpr const char* kCommandTopic = "helmsman/thruster_command";

std::int64_t to_ns(double s) { return static_cast<std::int64_t>(std::llround(s * 1e9)); }

// SCHED_FIFO for the calling thread; every thread it starts later inherits it: DDS's (the
// participant comes after configure) and the I/O thread. Empty when granted or not asked
// for (priority 0), else why not.
std::string request_realtime(int priority) {
  if (priority == 0) return {};
  sched_param p{};
  p.sched_priority = priority;
  if (::sched_setscheduler(0, SCHED_FIFO, &p) != 0) {
    return std::string("SCHED_FIFO ") + std::to_string(priority) + " refused (" +
           std::strerror(errno) + "): normal scheduler";
  }
  return {};
}

}  // namespace

GatewayService::~GatewayService() { deactivate(); }

void GatewayService::configure(config::Reader& c) {
  const double deadline_s =
      contract::embedded().reader_qos(kCommandTopic, "vessel_gateway").deadline_s;
  settings_ = read_settings(c, deadline_s);
  loop_.emplace(settings_.loop);
  realtime_ = request_realtime(settings_.realtime_priority);
}

void GatewayService::activate(node::Context& ctx) {
  diagnostics_ = &ctx.diagnostics;
  clock_ = &ctx.clock;
  auto link = [](const char* name, const LinkSettings& s) {
    return Link{name, s,  vessel_io::ReconnectBackoff(s.reconnect_initial_s, s.reconnect_max_s),
                {},   -1, 0,
                false};
  };
  wake_fd_ = eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  if (wake_fd_ < 0) throw std::runtime_error("eventfd failed");
  if (settings_.backend == "ros2") {
    ros2_.emplace(ctx.bus, settings_.ros2, ctx.clock, [this] { wake(); });
  } else {
    serial_.emplace(link("serial", settings_.serial.link));
    nmea_.emplace(link("nmea", settings_.nmea.link));
  }
  state_writer_.emplace(ctx.bus.writer<msg::VesselState>("helmsman/vessel_state"));
  command_reader_.emplace(ctx.bus.reader<msg::ThrusterCommand>(
      kCommandTopic,
      [this](const msg::ThrusterCommand& c, const bus::SampleMeta&) { on_command(c); }));
  io_ = std::thread([this] { run(); });
  const bool granted = realtime_.empty();
  if (granted) {
    realtime_ = settings_.realtime_priority == 0
                    ? std::string("normal scheduler")
                    : "SCHED_FIFO " + std::to_string(settings_.realtime_priority);
  } else {
    spdlog::warn("gateway: {}", realtime_);
  }
  diagnostics_->report("scheduling", granted ? node::Level::kOk : node::Level::kWarn, realtime_);
  const auto& d = settings_.loop.datum;
  if (ros2_) {
    spdlog::info("gateway: ROS 2 interface of vessel {} (rt/{}/...), datum {:.6f} {:.6f}",
                 settings_.ros2.vessel_id, settings_.ros2.vessel_id, d.latitude_deg,
                 d.longitude_deg);
    return;
  }
  spdlog::info("gateway: serial {} ({} baud, {}), NMEA {}:{}, datum {:.6f} {:.6f}",
               settings_.serial.device, settings_.serial.baud,
               vessel_io::to_string(settings_.loop.field_order), settings_.nmea.host,
               settings_.nmea.port, d.latitude_deg, d.longitude_deg);
}

void GatewayService::wake() {
  const std::uint64_t one = 1;
  [[maybe_unused]] const auto n = ::write(wake_fd_, &one, sizeof one);
}

// DDS thread: the command's step runs here, so its line is written without waiting for the
// I/O thread to wake (one thread hand-over less between the sample and the wire).
void GatewayService::on_command(const msg::ThrusterCommand& c) {
  if (c.vessel_id() != settings_.vessel_id) return;
  {
    std::lock_guard lock(command_mutex_);
    command_ = to_setpoint(c);
    command_received_ns_ = clock_->steady_ns();
    command_new_ = true;
  }
  std::lock_guard step(step_mutex_);
  guarded_step(clock_->steady_ns());
}

void GatewayService::run() {
  while (!stop_) {
    pollfd fds[3];
    int timeout_ms = 0;
    {
      std::lock_guard step(step_mutex_);
      const std::int64_t now = clock_->steady_ns();
      if (serial_) keep_connected(*serial_, now);
      if (nmea_) keep_connected(*nmea_, now);
      // A negative fd (a link that is down, or none with ros2) is skipped by poll.
      fds[0] = {wake_fd_, POLLIN, 0};
      fds[1] = {serial_ ? serial_->fd : -1, POLLIN, 0};
      fds[2] = {nmea_ ? nmea_->fd : -1, POLLIN, 0};
      timeout_ms = poll_timeout_ms(now);
    }
    ::poll(fds, 3, timeout_ms);
    if (fds[0].revents & POLLIN) {
      std::uint64_t count = 0;
      [[maybe_unused]] const auto n = ::read(wake_fd_, &count, sizeof count);
    }
    std::lock_guard step(step_mutex_);
    guarded_step(clock_->steady_ns());
  }
}

// Caller holds step_mutex_.
void GatewayService::guarded_step(std::int64_t now_ns) {
  try {
    step_once(now_ns);
  } catch (const std::exception& e) {
    // Never leave the boat on the last reference because of a bug here.
    diagnostics_->report("step_error", node::Level::kError, e.what());
    spdlog::error("gateway step failed: {}", e.what());
    send_zero();
  }
}

int GatewayService::poll_timeout_ms(std::int64_t now_ns) const {
  const std::int64_t wait = std::max<std::int64_t>(0, next_step_ns_ - now_ns);
  return static_cast<int>(std::min<std::int64_t>(wait / 1'000'000 + 1, 100));
}

void GatewayService::step_once(std::int64_t now_ns) {
  vessel_io::GatewayInputs in;
  if (serial_) read_link(*serial_, now_ns, in.serial_lines);
  if (nmea_) read_link(*nmea_, now_ns, in.nmea_sentences);
  if (ros2_) ros2_->take(in);
  {
    std::lock_guard lock(command_mutex_);
    in.command = command_;
    in.command_received_ns = command_received_ns_;
    in.command_is_new = command_new_;
    command_new_ = false;
  }
  in.utc_ns = clock_->system_ns();
  const auto step = loop_->step(now_ns, in);
  next_step_ns_ = now_ns + to_ns(settings_.loop.reference_period_s);
  send(step);
  if (step.state) {
    state_writer_->write(to_message(*step.state, settings_.vessel_id, *in.utc_ns, seq_++));
  }
  report(step);
}

void GatewayService::keep_connected(Link& link, std::int64_t now_ns) {
  if (link.fd >= 0) {
    if (now_ns - link.last_byte_ns > to_ns(link.settings.silence_timeout_s)) {
      drop(link, "silent for " + std::to_string(link.settings.silence_timeout_s) + " s");
    }
    return;
  }
  if (!link.backoff.due(now_ns)) return;
  std::string error;
  const bool serial = &link == &*serial_;
  link.fd = serial ? open_serial(settings_.serial.device, settings_.serial.baud, error)
                   : connect_tcp(settings_.nmea.host, settings_.nmea.port, 0.2, error);
  const std::string prefix = link.name;
  if (link.fd < 0) {
    link.backoff.failed(now_ns);
    diagnostics_->report(prefix + "_connect_failed", node::Level::kWarn, error);
    if (!link.ever_connected || link.backoff.wait_s() >= link.settings.reconnect_max_s) {
      spdlog::warn("gateway: {} (retry in {:.1f} s)", error, link.backoff.wait_s());
    }
    return;
  }
  link.backoff.succeeded();
  link.lines.reset();
  link.last_byte_ns = now_ns;
  diagnostics_->report(prefix + (link.ever_connected ? "_reconnected" : "_connected"),
                       node::Level::kOk, "link up");
  spdlog::info("gateway: {} link up", link.name);
  link.ever_connected = true;
}

void GatewayService::drop(Link& link, const std::string& why) {
  ::close(link.fd);
  link.fd = -1;
  link.backoff.failed(clock_->steady_ns());
  diagnostics_->report(std::string(link.name) + "_link_lost", node::Level::kWarn, why);
  spdlog::warn("gateway: {} link lost ({}), reconnecting", link.name, why);
}

void GatewayService::read_link(Link& link, std::int64_t now_ns,
                               std::vector<vessel_io::TimedText>& out) {
  if (link.fd < 0) return;
  std::string bytes;
  const auto r = read_available(link.fd, bytes);
  if (r == ReadResult::kClosed) {
    drop(link, "closed by the other end");
    return;
  }
  if (bytes.empty()) return;
  link.last_byte_ns = now_ns;
  for (auto& l : link.lines.feed(bytes)) out.push_back({now_ns, std::move(l)});
}

void GatewayService::send(const vessel_io::GatewayStep& step) {
  if (ros2_ && step.reference) ros2_->publish(*step.reference, clock_->system_ns());
  if (serial_) write_lines(step.lines);
}

void GatewayService::send_zero() {
  if (ros2_) ros2_->publish(loop_->zero_reference(), clock_->system_ns());
  if (serial_) write_lines({loop_->zero_reference_line()});
}

void GatewayService::write_lines(const std::vector<std::string>& lines) {
  if (serial_->fd < 0) return;
  for (const auto& l : lines) {
    if (!write_all(serial_->fd, l, 0.05)) {
      diagnostics_->report("serial_write_failed", node::Level::kWarn, "write failed");
      drop(*serial_, "write failed");
      return;
    }
  }
}

void GatewayService::report(const vessel_io::GatewayStep& step) {
  for (const auto e : step.events) {
    const bool fault = vessel_io::is_fault(e);
    diagnostics_->report(vessel_io::to_string(e), fault ? node::Level::kWarn : node::Level::kOk,
                         "counted by the gateway loop");
    if (logged_.insert(e).second) {  // once per kind
      spdlog::warn("gateway: first {} (further ones only counted)", vessel_io::to_string(e));
    }
  }
}

void GatewayService::deactivate() {
  command_reader_.reset();
  if (io_.joinable()) {
    stop_ = true;
    wake();
    io_.join();
  }
  // Leave the boat stopped, not on the last reference (the firmware would keep it 4 s).
  if (ros2_) {
    send_zero();
    ros2_->flush(0.5);
    ros2_.reset();
  }
  if (serial_ && serial_->fd >= 0) {
    write_lines({loop_->zero_reference_line()});
    ::close(serial_->fd);
    serial_->fd = -1;
  }
  if (nmea_ && nmea_->fd >= 0) {
    ::close(nmea_->fd);
    nmea_->fd = -1;
  }
  if (wake_fd_ >= 0) {
    ::close(wake_fd_);
    wake_fd_ = -1;
  }
  state_writer_.reset();
}

}  // namespace helmsman::gateway_service
