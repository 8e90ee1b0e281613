#include <signal.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <iostream>

#include "helmsman/contract/contract.hpp"
#include "helmsman/node/service.hpp"

namespace helmsman::node {
namespace {

using Clock = std::chrono::steady_clock;

class HostClock final : public support::Clock {
 public:
  std::int64_t system_ns() const override {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::system_clock::now().time_since_epoch())
        .count();
  }
  std::int64_t steady_ns() const override {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
};

std::int64_t system_now_ns() { return host_clock().system_ns(); }

struct CommonConfig {
  bus::ParticipantConfig dds;
  double heartbeat_period_s = 0.5;  // [s]
};

// dds.security: enable, dir (made by ./helmsman security init), identity (a role; default
// the service's own). The files are checked when the participant is made.
bus::SecurityConfig read_security(config::Reader& r) {
  bus::SecurityConfig s;
  s.enabled = r.boolean_or("enable", false);
  s.dir = r.text_or("dir", "");
  s.identity = r.text_or("identity", "");
  if (s.enabled && s.dir.empty()) r.fail("dir", "is required when security is enabled");
  r.finish();
  return s;
}

CommonConfig read_common(config::Reader& r, const Options& o) {
  CommonConfig c;
  if (auto d = r.child_if("dds")) {
    c.dds.domain = static_cast<int>(d->integer_or("domain", 0, 0, 232));
    if (d->has("peers")) c.dds.peers = d->texts("peers");
    if (d->has("interfaces")) c.dds.interfaces = d->texts("interfaces");
    c.dds.shared_memory = d->boolean_or("shared_memory", true);
    c.dds.max_participants_per_host =
        static_cast<int>(d->integer_or("max_participants_per_host", 32, 1, 120));
    if (auto s = d->child_if("security")) c.dds.security = read_security(*s);
    d->finish();
  }
  c.heartbeat_period_s = r.number_or("heartbeat_period_s", 0.5, {0.05, 10.0});
  if (o.domain >= 0) c.dds.domain = o.domain;
  return c;
}

msg::LifecycleState to_msg(const char* state) {
  std::string_view s = state;
  if (s == "inactive") return msg::LIFECYCLE_INACTIVE;
  if (s == "active") return msg::LIFECYCLE_ACTIVE;
  if (s == "finalized") return msg::LIFECYCLE_FINALIZED;
  if (s == "error") return msg::LIFECYCLE_ERROR;
  return msg::LIFECYCLE_UNCONFIGURED;
}

msg::DiagnosticLevel to_msg(Level l) {
  return l == Level::kOk ? msg::DIAG_OK : l == Level::kWarn ? msg::DIAG_WARN : msg::DIAG_ERROR;
}

std::string hostname() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

class Heartbeat {
 public:
  Heartbeat(bus::Participant& p, std::string service, const Diagnostics& d)
      : writer_(p.writer<msg::ServiceStatus>("helmsman/service_status")),
        service_(std::move(service)),
        diagnostics_(d),
        host_(hostname()),
        started_(Clock::now()) {}

  void publish(const char* state) {
    msg::ServiceStatus s;
    s.service_name(service_);
    s.header().stamp_ns(system_now_ns());
    s.header().seq(seq_++);
    s.host(bus::fit_string(host_));
    s.pid(static_cast<std::int32_t>(getpid()));
    s.state(to_msg(state));
    s.uptime(std::chrono::duration<double>(Clock::now() - started_).count());
    add_diagnostics(s);
    writer_.write(s);
  }
  void flush() { writer_.flush(0.5); }

 private:
  // Within the message bounds: names and messages cut to MAX_STRING_LENGTH, and beyond
  // MAX_DIAGNOSTICS - 1 entries one "diagnostics_truncated" counting the rest, so a service
  // with many distinct events still sends its heartbeat.
  void add_diagnostics(msg::ServiceStatus& s) const {
    const auto all = diagnostics_.snapshot();
    const std::size_t room = msg::MAX_DIAGNOSTICS - 1;
    for (const auto& [name, e] : all) {
      if (s.diagnostics().size() == room && all.size() > msg::MAX_DIAGNOSTICS) break;
      msg::Diagnostic d;
      d.level(to_msg(e.level));
      d.name(bus::fit_string(name));
      d.message(bus::fit_string(e.message));
      d.count(e.count);
      s.diagnostics().push_back(d);
    }
    if (s.diagnostics().size() < all.size()) {
      msg::Diagnostic d;
      d.level(msg::DIAG_WARN);
      d.name("diagnostics_truncated");
      d.message("more diagnostics than MAX_DIAGNOSTICS");
      d.count(all.size() - s.diagnostics().size());
      s.diagnostics().push_back(d);
    }
  }

  bus::Writer<msg::ServiceStatus> writer_;
  std::string service_;
  const Diagnostics& diagnostics_;
  std::string host_;
  Clock::time_point started_;
  std::uint64_t seq_ = 0;
};

bus::EventHandler event_logger(Diagnostics& diagnostics) {
  return [&diagnostics](const bus::Event& e) {
    const std::string name = std::string(bus::to_string(e.kind)) + ":" + e.topic;
    if (bus::is_fault(e.kind)) {
      spdlog::warn("dds {} on {} ({} side{}{}), total {}", bus::to_string(e.kind), e.topic,
                   e.writer_side ? "writer" : "reader", e.detail.empty() ? "" : ", ", e.detail,
                   e.total_count);
      diagnostics.report(
          name, e.kind == bus::Event::Kind::kIncompatibleQos ? Level::kError : Level::kWarn,
          e.detail);
    } else {
      spdlog::debug("dds {} on {} ({}), now {}", bus::to_string(e.kind), e.topic, e.detail,
                    e.current_count);
    }
  };
}

bool set_log_level(const std::string& level) {
  auto l = spdlog::level::from_str(level);
  if (l == spdlog::level::off && level != "off") return false;
  spdlog::set_level(l);
  return true;
}

// Waits up to `timeout_s` for SIGINT/SIGTERM (blocked in every thread, taken here).
bool wait_for_signal(const sigset_t& signals, double timeout_s) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(timeout_s);
  ts.tv_nsec = static_cast<long>((timeout_s - std::floor(timeout_s)) * 1e9);
  return sigtimedwait(&signals, nullptr, &ts) > 0;
}

void step_safely(Service& service, Diagnostics& diagnostics) {
  try {
    service.step(system_now_ns());
  } catch (const std::exception& e) {
    spdlog::error("step failed: {}", e.what());
    diagnostics.report("step_error", Level::kError, e.what());
  }
}

// The main loop: periodic step and heartbeat until a signal or --run-for elapses.
void loop(Service& service, Heartbeat& heartbeat, Diagnostics& diagnostics, const sigset_t& signals,
          double heartbeat_s, double run_for_s) {
  const auto start = Clock::now();
  const double step_s = service.step_period_s();
  auto next_step = start;
  auto next_beat = start;
  auto seconds = [](Clock::duration d) { return std::chrono::duration<double>(d).count(); };
  while (true) {
    const auto now = Clock::now();
    if (run_for_s > 0.0 && seconds(now - start) >= run_for_s) return;
    if (step_s > 0.0 && now >= next_step) {
      step_safely(service, diagnostics);
      next_step +=
          std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(step_s));
      if (const auto after = Clock::now(); next_step < after) {
        // Overran its period: counted (the heartbeat shows it), no burst to catch up.
        diagnostics.report("step_overrun", Level::kWarn,
                           "step took longer than its period " + std::to_string(step_s) + " s");
        next_step = after;
      }
    }
    if (now >= next_beat) {
      heartbeat.publish("active");
      next_beat = now + std::chrono::duration_cast<Clock::duration>(
                            std::chrono::duration<double>(heartbeat_s));
    }
    auto next = step_s > 0.0 ? std::min(next_step, next_beat) : next_beat;
    double wait = std::max(0.0, seconds(next - Clock::now()));
    if (run_for_s > 0.0)
      wait = std::min(wait, std::max(0.0, run_for_s - seconds(Clock::now() - start)));
    if (wait_for_signal(signals, wait)) {
      spdlog::info("signal received, shutting down");
      return;
    }
  }
}

}  // namespace

const support::Clock& host_clock() {
  static const HostClock clock;
  return clock;
}

int run(int argc, char** argv, Service& service, std::string_view summary) {
  Options options;
  int exit_code = 0;
  if (!parse_options(argc, argv, service.name(), summary, options, exit_code)) return exit_code;
  auto logger = spdlog::stderr_color_mt(std::string(service.name()));
  spdlog::set_default_logger(logger);
  set_log_level(options.log_level);  // checked by parse_options
  // Block the stop signals before DDS starts its threads, so only sigtimedwait takes them.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  CommonConfig common;
  try {
    auto cfg = options.config_path.empty() ? config::Reader::from_string("{}", "<defaults>")
                                           : config::Reader::load_file(options.config_path);
    for (const auto& o : options.overrides) cfg.set(o);
    common = read_common(cfg, options);
    service.configure(cfg);
    cfg.finish();
  } catch (const config::ConfigError& e) {
    spdlog::error("configuration error: {}", e.what());
    return 2;
  }
  try {
    Diagnostics diagnostics;
    bus::Participant participant(common.dds, contract::embedded(), std::string(service.name()),
                                 event_logger(diagnostics));
    Heartbeat heartbeat(participant, std::string(service.name()), diagnostics);
    heartbeat.publish("inactive");
    Context context{participant, diagnostics, host_clock(), common.dds};
    service.activate(context);
    spdlog::info("active on DDS domain {}{}", common.dds.domain,
                 common.dds.security.enabled ? " with DDS Security" : "");
    loop(service, heartbeat, diagnostics, signals, common.heartbeat_period_s, options.run_for_s);
    service.deactivate();
    heartbeat.publish("finalized");
    heartbeat.flush();
    spdlog::info("shut down cleanly");
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("fatal: {}", e.what());
    return 1;
  }
}

}  // namespace helmsman::node
