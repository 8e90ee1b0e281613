#pragma once
// The service skeleton every Helmsman executable uses: CLI flags, strict YAML config,
// spdlog logging, a lifecycle reported on helmsman/service_status, periodic stepping,
// and a clean shutdown on SIGINT/SIGTERM. A service implements only its own part.

#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "helmsman/bus/participant.hpp"
#include "helmsman/config/reader.hpp"
#include "helmsman/support/clock.hpp"

namespace helmsman::node {

enum class Level { kOk, kWarn, kError };

// Thread-safe counters that go out with every heartbeat (e.g. DDS events, rejected input).
class Diagnostics {
 public:
  struct Entry {
    Level level = Level::kOk;
    std::string message;
    std::uint64_t count = 0;
  };
  void report(const std::string& name, Level level, std::string message);
  std::map<std::string, Entry> snapshot() const;
  std::uint64_t count(const std::string& name) const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, Entry> entries_;
};

struct Context {
  bus::Participant& bus;
  Diagnostics& diagnostics;
  // The process clock: system time for message stamps, steady time for every timeout,
  // staleness check and watchdog (services read no clock themselves).
  const support::Clock& clock;
  // How `bus` was made (domain, peers, interfaces), for a service that needs a second
  // participant (the recorder's serialized endpoints).
  const bus::ParticipantConfig& bus_config;
};

// The host's clocks (std::chrono::system_clock and steady_clock).
const support::Clock& host_clock();

class Service {
 public:
  virtual ~Service() = default;
  // Contract service name ("guidance", ...): also the key of its heartbeat instance.
  virtual std::string_view name() const = 0;
  // Read the service's own keys; throw config::ConfigError on bad values. Unknown keys are
  // rejected by the node after this returns.
  virtual void configure(config::Reader& config) = 0;
  // Create DDS endpoints and start work. Throwing here is a start-up failure (exit 1).
  virtual void activate(Context& context) = 0;
  // Period of step() [s]; 0 = no periodic step.
  virtual double step_period_s() const { return 0.0; }
  // Periodic work; now_ns is Context::clock's system time [ns since epoch], for stamps
  // (timing uses Context::clock.steady_ns()). Exceptions are caught,
  // counted and logged; the service stays up and should have made its output safe.
  virtual void step(std::int64_t now_ns) { (void)now_ns; }
  // Stop work, leave outputs in a safe state (e.g. publish a hold), release endpoints.
  virtual void deactivate() = 0;
};

struct Options {
  std::string config_path;  // --config FILE (optional: all keys have defaults)
  int domain = -1;          // --domain N overrides dds.domain
  std::string log_level = "info";
  double run_for_s = 0.0;  // --run-for S: stop by itself after S seconds (0 = until signal)
  std::vector<std::string> overrides;  // --set KEY=VALUE, applied on top of the file
};

// Parses flags; on --help prints usage and returns exit code 0 through `exit_code`.
// Returns false when the process should exit with `exit_code` right away.
bool parse_options(int argc, char** argv, std::string_view service, std::string_view summary,
                   Options& options, int& exit_code);

// Runs the whole lifecycle. Exit codes: 0 clean shutdown, 1 runtime failure, 2 bad usage
// or bad configuration (message names file, key and reason).
int run(int argc, char** argv, Service& service, std::string_view summary);

// A service's whole main(): run() on a default-constructed ServiceT.
template <class ServiceT>
int run(int argc, char** argv, std::string_view summary) {
  ServiceT service;
  return run(argc, argv, service, summary);
}

}  // namespace helmsman::node
