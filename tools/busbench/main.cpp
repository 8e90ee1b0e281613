// helmsman-busbench: state-topic latency between two processes over the bus (Fast DDS),
// as a ping-pong of VesselState samples with the QoS of helmsman/vessel_state; with
// --security the same again with DDS Security, and each side's CPU per round trip.
// One-way latency = round trip / 2 (same host, so no clock offset enters).
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iostream>
#include <iterator>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>
#include <vector>

#include "helmsman/bus/participant.hpp"
#include "helmsman/cli/cli.hpp"
#include "helmsman/machine/machine.hpp"
#include "helmsman/support/child_process.hpp"
#include "helmsman/support/statistics.hpp"

namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

// Same QoS as helmsman/vessel_state, on bench-only topic names.
std::string bench_contract() {
  const auto& q = helmsman::contract::embedded().topic("helmsman/vessel_state").qos;
  auto rel = helmsman::contract::to_string(q.reliability);
  auto dur = helmsman::contract::to_string(q.durability);
  std::string qos = "{reliability: " + rel + ", durability: " + dur +
                    ", history_depth: " + std::to_string(q.history_depth) + "}";
  return "version: 1\nservices: [ping, pong]\ntopics:\n"
         "  - {name: bench/ping, type: helmsman::msg::VesselState, qos: " +
         qos +
         ", publishers: [ping], subscribers: [pong]}\n"
         "  - {name: bench/pong, type: helmsman::msg::VesselState, qos: " +
         qos + ", publishers: [pong], subscribers: [ping]}\n";
}

// security_dir empty: plain DDS; else DDS Security with the bench roles' credentials there
// (./helmsman security init DIR --contract FILE, FILE = `helmsman-busbench contract`).
helmsman::bus::ParticipantConfig config(int domain, const std::string& security_dir) {
  helmsman::bus::ParticipantConfig c;
  c.domain = domain;
  c.security.enabled = !security_dir.empty();
  c.security.dir = security_dir;
  return c;
}

int run_pong(int domain, const std::string& security_dir, double seconds) {
  const auto contract = helmsman::contract::parse(bench_contract(), "busbench");
  helmsman::bus::Participant p(config(domain, security_dir), contract, "pong", nullptr);
  auto writer = p.writer<helmsman::msg::VesselState>("bench/pong");
  auto reader = p.reader<helmsman::msg::VesselState>(
      "bench/ping", [&](const auto& s, const auto&) { writer.write(s); });
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  return 0;
}

// Cyclone DDS's own ddsperf ping/pong on the same machine in the same run, as the reference:
// returns its one-way p50/p99 (RTT/2) from the last report line, or nothing.
struct Reference {
  double p50_us = 0, p99_us = 0;
  bool ok = false;
};

Reference ddsperf_reference(double seconds) {
  const char* uri =
      "<CycloneDDS><Domain><General><Interfaces><NetworkInterface address=\"127.0.0.1\"/>"
      "</Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery>"
      "<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>31"
      "</MaxAutoParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery>"
      "</Domain></CycloneDDS>";
  setenv("CYCLONEDDS_URI", uri, 1);
  const std::string d = std::to_string(seconds);
  const std::string cmd = "(ddsperf -D " + std::to_string(seconds + 1) +
                          " -i 77 pong >/dev/null 2>&1 &) ; ddsperf -D " + d +
                          " -i 77 ping 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return {};
  Reference r;
  char line[512];
  while (fgets(line, sizeof line, p) != nullptr) {
    const char* p50 = std::strstr(line, " 50% ");
    const char* p99 = std::strstr(line, " 99% ");
    if (p50 && p99) {
      r.p50_us = std::atof(p50 + 5) / 2.0;
      r.p99_us = std::atof(p99 + 5) / 2.0;
      r.ok = true;
    }
  }
  pclose(p);
  return r;
}

using helmsman::support::quantile;

// CPU time of this process (every thread) [s].
double own_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

// CPU time (user + system) of another process so far [s]; NaN when unreadable.
double process_cpu_s(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto close = text.rfind(')');  // the command name may hold spaces
  if (close == std::string::npos) return std::nan("");
  std::istringstream fields(text.substr(close + 2));
  std::string skip;
  for (int i = 3; i < 14; ++i) fields >> skip;  // fields 3..13
  double utime = 0, stime = 0;
  fields >> utime >> stime;
  return (utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

struct Measurement {
  std::vector<double> one_way_us;
  int lost = 0;
  double p50_us = 0, p99_us = 0;
  double ping_cpu_us = 0, pong_cpu_us = 0;  // CPU per round trip, each process [us]
};

// Ping-pong against a pong process started here; false when it was not discovered.
bool measure(const std::string& self, int domain, int samples, const std::string& security_dir,
             Measurement& m) {
  std::vector<std::string> argv{self, "pong", "--domain", std::to_string(domain)};
  if (!security_dir.empty()) argv.insert(argv.end(), {"--security", security_dir});
  helmsman::support::ChildProcess pong(argv);
  if (!pong.started()) return false;
  const auto contract = helmsman::contract::parse(bench_contract(), "busbench");
  helmsman::bus::Participant p(config(domain, security_dir), contract, "ping", nullptr);
  auto writer = p.writer<helmsman::msg::VesselState>("bench/ping");
  std::mutex mu;
  std::condition_variable cv;
  std::uint64_t last_seq = 0;
  auto reader = p.reader<helmsman::msg::VesselState>("bench/pong", [&](const auto& s, const auto&) {
    std::lock_guard lock(mu);
    last_seq = s.header().seq();
    cv.notify_all();
  });
  const auto deadline = Clock::now() + 20s;
  while ((writer.matched() == 0 || reader.matched() == 0) && Clock::now() < deadline) {
    std::this_thread::sleep_for(10ms);
  }
  if (writer.matched() == 0 || reader.matched() == 0) return false;  // pong stopped by ~
  helmsman::msg::VesselState s;
  s.vessel_id("own");
  double ping_cpu0 = 0, pong_cpu0 = 0;
  for (int i = 1; i <= samples + 100; ++i) {  // the first 100 warm up
    if (i == 101) {
      ping_cpu0 = own_cpu_s();
      pong_cpu0 = process_cpu_s(pong.pid());
    }
    s.header().seq(static_cast<std::uint64_t>(i));
    const auto t0 = Clock::now();
    writer.write(s);
    std::unique_lock lock(mu);
    if (!cv.wait_for(lock, 100ms, [&] { return last_seq == static_cast<std::uint64_t>(i); })) {
      ++m.lost;
      continue;
    }
    const double rtt_us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
    if (i > 100) m.one_way_us.push_back(rtt_us / 2.0);
  }
  const double trips = static_cast<double>(std::max<std::size_t>(m.one_way_us.size(), 1));
  m.ping_cpu_us = (own_cpu_s() - ping_cpu0) * 1e6 / trips;
  m.pong_cpu_us = (process_cpu_s(pong.pid()) - pong_cpu0) * 1e6 / trips;
  pong.stop();
  if (m.one_way_us.size() < 10) return false;
  m.p50_us = quantile(m.one_way_us, 0.5);
  m.p99_us = quantile(m.one_way_us, 0.99);
  return true;
}

nlohmann::json to_json(const Measurement& m) {
  return {{"samples", m.one_way_us.size()},        {"lost", m.lost},
          {"state_latency_p50_us", m.p50_us},      {"state_latency_p99_us", m.p99_us},
          {"ping_cpu_us_per_trip", m.ping_cpu_us}, {"pong_cpu_us_per_trip", m.pong_cpu_us}};
}

void print(const char* what, const Measurement& m) {
  std::cerr << "state-topic latency, loopback, Fast DDS 2.9" << what << " (one way = RTT/2) over "
            << m.one_way_us.size() << " samples: p50 " << m.p50_us << " us, p99 " << m.p99_us
            << " us, lost " << m.lost << "; CPU per round trip: ping " << m.ping_cpu_us
            << " us, pong " << m.pong_cpu_us << " us\n";
}

// The plain measurement, and with security_dir the same with DDS Security right after (one
// run, same machine state), then Cyclone's ddsperf as the reference.
int run_ping(const std::string& self, int domain, int samples, const std::string& security_dir,
             bool json) {
  Measurement plain, secure;
  if (!measure(self, domain, samples, "", plain)) {
    std::cerr << "busbench: pong process not discovered, or too few round trips\n";
    return 1;
  }
  print("", plain);
  if (!security_dir.empty()) {
    if (!measure(self, (domain + 1) % 233, samples, security_dir, secure)) {
      std::cerr << "busbench: secured pong process not discovered, or too few round trips\n";
      return 1;
    }
    print(" with DDS Security (AES-GCM payload, GMAC-signed submessages)", secure);
  }
  const Reference ref = ddsperf_reference(5.0);
  if (ref.ok) {
    std::cerr << "reference, Cyclone ddsperf ping/pong (one way = RTT/2): p50 " << ref.p50_us
              << " us, p99 " << ref.p99_us << " us\n";
  } else {
    std::cerr << "reference: ddsperf did not run (cyclonedds-tools missing?)\n";
  }
  const auto machine = helmsman::machine::describe_machine();
  std::cerr << "machine: " << machine.cpu_model << ", " << std::thread::hardware_concurrency()
            << " cores\n";
  if (json) {
    nlohmann::json j = to_json(plain);
    if (!security_dir.empty()) j["secure"] = to_json(secure);
    j["ddsperf_p50_us"] = ref.ok ? nlohmann::json(ref.p50_us) : nullptr;
    j["ddsperf_p99_us"] = ref.ok ? nlohmann::json(ref.p99_us) : nullptr;
    j["cpu"] = machine.cpu_model;
    j["cores"] = std::thread::hardware_concurrency();
    std::cout << j.dump() << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  namespace cli = helmsman::cli;
  cli::App app("helmsman-busbench",
               "State-topic latency and CPU between two processes over Fast DDS (ping-pong), "
               "plain and with DDS Security.",
               "0 measured, 1 the pong process was not discovered or too few round trips, 2 bad "
               "usage");
  int domain = 42, samples = 2000;
  std::string security_dir;
  bool json = false;
  auto* run = app.add_subcommand("run", "measure: starts the pong process and pings it");
  auto* pong = app.add_subcommand("pong", "the echoing side (started by run)");
  pong->group("");  // internal
  auto* contract = app.add_subcommand(
      "contract", "print the bench's topic contract (roles ping, pong), for security init");
  app.require_subcommand(1);
  app.add_option("--samples", samples, "round trips measured (default 2000)")
      ->check(cli::integer(10, 10'000'000));
  app.add_option("--domain", domain, "DDS domain (default 42; secured run: the next one)")
      ->check(cli::integer(0, 232));
  app.add_option("--security", security_dir,
                 "also measure with DDS Security, the ping and pong credentials from DIR "
                 "(./helmsman security init DIR --contract FILE, FILE from `contract`)")
      ->type_name("DIR");
  cli::add_json(app, json);
  if (const auto code = app.parse_args(argc, argv)) return *code;
  return cli::run(app, [&] {
    if (contract->parsed()) {
      std::cout << bench_contract();
      return 0;
    }
    if (run->parsed()) return run_ping("/proc/self/exe", domain, samples, security_dir, json);
    return run_pong(domain, security_dir, 60.0);
  });
}
