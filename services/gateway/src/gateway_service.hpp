#pragma once
// helmsman-gateway, the contract's vessel_gateway: drives the real Tito Neri. Subscribes
// helmsman/thruster_command and publishes helmsman/vessel_state. Backend serial: writes the
// firmware's reference lines on the serial device, reads its telemetry and the GNSS
// receiver's NMEA over TCP. Backend ros2: the lab's ROS 2 interface over DDS (JointState
// reference out; telemetry, yaw, Imu, NavSatFix in; Ros2Link). All rules are
// vessel_io::GatewayLoop; this node owns the links (reconnect with backoff), the I/O
// thread, the clock and the DDS endpoints.
#include <atomic>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "helmsman/node/service.hpp"
#include "helmsman/vessel_io/gateway_loop.hpp"
#include "helmsman/vessel_io/reconnect_backoff.hpp"
#include "ros2_link.hpp"
#include "settings.hpp"

namespace helmsman::gateway_service {

class GatewayService final : public node::Service {
 public:
  GatewayService() = default;
  ~GatewayService() override;
  std::string_view name() const override { return "vessel_gateway"; }
  void configure(config::Reader& config) override;
  void activate(node::Context& context) override;
  void deactivate() override;

 private:
  // One byte link (serial device or TCP) with its reconnect state.
  struct Link {
    const char* name;  // "serial" | "nmea": diagnostics prefix
    LinkSettings settings;
    vessel_io::ReconnectBackoff backoff;
    vessel_io::LineAssembler lines;
    int fd = -1;
    std::int64_t last_byte_ns = 0;
    bool ever_connected = false;
  };
  void on_command(const msg::ThrusterCommand& c);
  void run();
  void step_once(std::int64_t now_ns);
  void guarded_step(std::int64_t now_ns);
  void keep_connected(Link& link, std::int64_t now_ns);
  void drop(Link& link, const std::string& why);
  void read_link(Link& link, std::int64_t now_ns, std::vector<vessel_io::TimedText>& out);
  void write_lines(const std::vector<std::string>& lines);
  void send(const vessel_io::GatewayStep& step);
  void send_zero();
  void wake();
  void report(const vessel_io::GatewayStep& step);
  int poll_timeout_ms(std::int64_t now_ns) const;

  GatewaySettings settings_;
  std::string realtime_;  // how the threads are scheduled, or why SCHED_FIFO was refused
  std::optional<vessel_io::GatewayLoop> loop_;
  node::Diagnostics* diagnostics_ = nullptr;
  // Timeouts and the command's age on its steady clock (a clock step cannot fake or hide a
  // timeout); its system clock only stamps messages and checks the fixes' UTC age.
  const support::Clock* clock_ = nullptr;
  std::optional<Link> serial_, nmea_;  // serial backend
  std::optional<Ros2Link> ros2_;       // ros2 backend
  std::set<vessel_io::GatewayEvent> logged_;
  std::uint64_t seq_ = 0;
  std::int64_t next_step_ns_ = 0;
  int wake_fd_ = -1;  // eventfd: stop
  // One step at a time: the I/O thread's (links, timeouts) or DDS's (a command arrived);
  // it guards the loop, the links and the writers' use.
  std::mutex step_mutex_;

  std::mutex command_mutex_;
  std::optional<vessel_io::ActuatorSetpoint> command_;
  std::int64_t command_received_ns_ = 0;
  bool command_new_ = false;

  std::atomic<bool> stop_{false};
  std::thread io_;
  std::optional<bus::Writer<msg::VesselState>> state_writer_;
  std::optional<bus::Reader<msg::ThrusterCommand>> command_reader_;  // last: stops first
};

}  // namespace helmsman::gateway_service
