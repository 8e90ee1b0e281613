// helmsman-ddscheck: independent DDS conformance checks on Cyclone DDS.
#include <atomic>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <string>

#include "checks.hpp"
#include "helmsman/config/reader.hpp"

namespace helmsman::ddscheck {
namespace {
std::atomic<bool> g_stop{false};  // set by SIGINT/SIGTERM only
void on_signal(int) { g_stop = true; }
}  // namespace
bool stop_requested() { return g_stop; }
}  // namespace helmsman::ddscheck

namespace {

constexpr const char* kUsage = R"(usage: helmsman-ddscheck COMMAND [options]
Independent checks of Helmsman DDS traffic with Cyclone DDS and its own generated types.

commands:
  echo --from D1 --to D2 [--duration S]
        read every contract topic in domain D1, write each sample unchanged in domain D2
  endpoints --domain D --service NAME [--duration S] [--min-endpoints N]
        discover the endpoints in domain D (run one service there) and check topic, type
        and QoS against the contract entry of NAME; exit 1 on any mismatch
options:
  --file PATH   contract file (default: the one embedded at build time)
  --json        one JSON object on stdout
)";

struct Args {
  std::string command, service, file;
  int from = -1, to = -1, domain = -1, min_endpoints = 1;
  double duration = 3.0;
  bool json = false;
};

bool parse_int(const char* s, int& out) {
  char* end = nullptr;
  long v = std::strtol(s, &end, 10);
  if (end == s || *end != '\0' || v < 0 || v > 232) return false;
  out = static_cast<int>(v);
  return true;
}

bool parse(int argc, char** argv, Args& a) {
  for (int i = 1; i < argc; ++i) {
    std::string k = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
    bool ok = true;
    if (k == "--json") {
      a.json = true;
      continue;
    }
    if (a.command.empty() && k[0] != '-') {
      a.command = k;
      continue;
    }
    if (v == nullptr) return false;
    ++i;
    if (k == "--from")
      ok = parse_int(v, a.from);
    else if (k == "--to")
      ok = parse_int(v, a.to);
    else if (k == "--domain")
      ok = parse_int(v, a.domain);
    else if (k == "--min-endpoints")
      ok = parse_int(v, a.min_endpoints);
    else if (k == "--service")
      a.service = v;
    else if (k == "--file")
      a.file = v;
    else if (k == "--duration")
      a.duration = std::atof(v), ok = a.duration >= 0;
    else
      ok = false;
    if (!ok) return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  if (argc > 1 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::cout << kUsage;
    return 0;
  }
  if (!parse(argc, argv, a)) {
    std::cerr << "helmsman-ddscheck: bad arguments\n" << kUsage;
    return 2;
  }
  std::signal(SIGINT, helmsman::ddscheck::on_signal);
  std::signal(SIGTERM, helmsman::ddscheck::on_signal);
  try {
    const auto contract =
        a.file.empty() ? helmsman::contract::embedded() : helmsman::contract::load_file(a.file);
    if (a.command == "echo" && a.from >= 0 && a.to >= 0 && a.from != a.to) {
      return helmsman::ddscheck::run_echo(contract, a.from, a.to, a.duration, a.json);
    }
    if (a.command == "endpoints" && a.domain >= 0 && !a.service.empty()) {
      return helmsman::ddscheck::run_endpoints(contract, a.domain, a.service, a.duration,
                                               a.min_endpoints, a.json);
    }
  } catch (const helmsman::config::ConfigError& e) {
    std::cerr << "helmsman-ddscheck: " << e.what() << "\n";
    return 2;
  }
  std::cerr << "helmsman-ddscheck: missing or invalid command\n" << kUsage;
  return 2;
}
