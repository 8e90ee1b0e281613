// helmsman-status: the supervisor's view of helmsman/service_status. `wait` blocks until the
// named services report active (the launcher's readiness check); `wait-diagnostic` until
// one service reports a diagnostic with a given message (e.g. evaluation's mission end);
// `show` prints what runs.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "helmsman/bus/participant.hpp"
#include "helmsman/cli/cli.hpp"

namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

struct Seen {
  std::string state, host;
  int pid = 0;
  std::size_t warnings = 0;
  std::map<std::string, std::string> diagnostics;  // name -> latest message
};

class StatusBoard {
 public:
  StatusBoard(int domain, const std::string& security_dir)
      : participant_(config(domain, security_dir), helmsman::contract::embedded(), "supervisor",
                     nullptr),
        reader_(participant_.reader<helmsman::msg::ServiceStatus>(
            "helmsman/service_status",
            [this](const helmsman::msg::ServiceStatus& s, const auto&) { on_status(s); })) {}
  std::map<std::string, Seen> snapshot() {
    std::lock_guard lock(m_);
    return seen_;
  }

 private:
  static helmsman::bus::ParticipantConfig config(int domain, const std::string& security_dir) {
    helmsman::bus::ParticipantConfig c;
    c.domain = domain;
    c.security.enabled = !security_dir.empty();
    c.security.dir = security_dir;
    return c;
  }
  void on_status(const helmsman::msg::ServiceStatus& s) {
    std::size_t warnings = 0;
    std::map<std::string, std::string> diagnostics;
    for (const auto& d : s.diagnostics()) {
      warnings += d.level() != helmsman::msg::DIAG_OK;
      diagnostics[d.name()] = d.message();
    }
    std::lock_guard lock(m_);
    seen_[s.service_name()] = Seen{helmsman::bus::lifecycle_name(s.state()), s.host(), s.pid(),
                                   warnings, std::move(diagnostics)};
  }
  std::mutex m_;
  std::map<std::string, Seen> seen_;
  helmsman::bus::Participant participant_;
  helmsman::bus::Reader<helmsman::msg::ServiceStatus> reader_;
};

nlohmann::json to_json(const std::map<std::string, Seen>& seen) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, s] : seen) {
    j[name] = {{"state", s.state}, {"host", s.host}, {"pid", s.pid}, {"warnings", s.warnings}};
  }
  return j;
}

int wait_active(StatusBoard& board, const std::set<std::string>& wanted, double timeout_s,
                bool json) {
  const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
  std::map<std::string, Seen> seen;
  std::string failed;
  while (Clock::now() < end && failed.empty()) {
    seen = board.snapshot();
    std::size_t active = 0;
    for (const auto& w : wanted) {
      auto it = seen.find(w);
      if (it == seen.end()) continue;
      if (it->second.state == "error") failed = w;
      active += it->second.state == "active";
    }
    if (active == wanted.size()) break;
    std::this_thread::sleep_for(50ms);
  }
  std::vector<std::string> missing;
  for (const auto& w : wanted) {
    if (!seen.contains(w) || seen[w].state != "active") missing.push_back(w);
  }
  for (const auto& [name, s] : seen) {
    std::cerr << "  " << name << ": " << s.state << " (pid " << s.pid << " on " << s.host << ")\n";
  }
  if (!missing.empty()) {
    std::cerr << "helmsman-status: not active: ";
    for (const auto& m : missing) std::cerr << m << " ";
    std::cerr << "\n";
  }
  if (json) {
    std::cout << nlohmann::json{{"services", to_json(seen)},
                                {"not_active", missing},
                                {"ok", missing.empty()}}
                     .dump()
              << "\n";
  }
  return missing.empty() ? 0 : 1;
}

struct DiagnosticWait {
  std::string service, name;
  std::set<std::string> values;
};

bool starts_with_any(const std::string& message, const std::set<std::string>& values) {
  for (const auto& v : values) {
    if (message.rfind(v, 0) == 0) return true;
  }
  return false;
}

int wait_diagnostic(StatusBoard& board, const DiagnosticWait& w, double timeout_s, bool json) {
  const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
  std::string message, state, why = "timed out";
  bool matched = false;
  while (Clock::now() < end) {
    const auto seen = board.snapshot();
    if (auto it = seen.find(w.service); it != seen.end()) {
      state = it->second.state;
      if (auto d = it->second.diagnostics.find(w.name); d != it->second.diagnostics.end()) {
        message = d->second;
      }
      matched = starts_with_any(message, w.values);
      if (matched) break;
      if (state == "finalized" || state == "error") {
        why = w.service + " is " + state;
        break;
      }
    }
    std::this_thread::sleep_for(100ms);
  }
  if (matched) {
    std::cerr << w.service << " " << w.name << ": " << message << "\n";
  } else {
    std::cerr << "helmsman-status: " << w.service << " " << w.name << " not in {" <<
        [&] {
          std::string s;
          for (const auto& v : w.values) s += (s.empty() ? "" : ",") + v;
          return s;
        }()
              << "}: " << why << " (last: '" << message << "', state '" << state << "')\n";
  }
  if (json) {
    std::cout << nlohmann::json{{"service", w.service},
                                {"name", w.name},
                                {"message", message},
                                {"state", state},
                                {"ok", matched}}
                     .dump()
              << "\n";
  }
  return matched ? 0 : 1;
}

std::set<std::string> split(const std::string& list) {
  std::set<std::string> out;
  std::stringstream s(list);
  for (std::string item; std::getline(s, item, ',');) {
    if (!item.empty()) out.insert(item);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  namespace cli = helmsman::cli;
  cli::App app("helmsman-status",
               "The supervisor's view of every service's heartbeat (helmsman/service_status).",
               "0 done, 1 timeout or a service in error (see each command), 2 bad usage");
  int domain = 0;
  double timeout = 30.0, duration = 2.0;
  std::string services, values;
  DiagnosticWait diag;
  bool json = false;
  auto* wait =
      app.add_subcommand("wait",
                         "exit 0 once every named service reports active, 1 on timeout or when one "
                         "reports error");
  wait->add_option("--services", services, "the services, comma-separated")
      ->type_name("a,b,c")
      ->required();
  auto* wait_diag = app.add_subcommand(
      "wait-diagnostic",
      "exit 0 once service S reports diagnostic N with a message starting with one of the "
      "values (printed; with --json also on stdout), 1 on timeout or when S finalizes or "
      "reports error first");
  wait_diag->add_option("--service", diag.service, "the service")->type_name("S")->required();
  wait_diag->add_option("--name", diag.name, "the diagnostic")->type_name("N")->required();
  wait_diag->add_option("--values", values, "message prefixes, comma-separated")
      ->type_name("a,b")
      ->required();
  auto* show = app.add_subcommand("show", "list the services heard within --duration");
  show->add_option("--duration", duration, "listening time [s] (default 2)")
      ->check(cli::number(std::nextafter(0.0, 1.0)));
  app.require_subcommand(1);
  for (auto* waiting : {wait, wait_diag}) {
    waiting->add_option("--timeout", timeout, "give up after [s] (default 30)")
        ->check(cli::number(std::nextafter(0.0, 1.0)));
  }
  app.add_option("--domain", domain, "DDS domain (default 0)")->check(cli::integer(0, 232));
  std::string security_dir;
  app.add_option("--security", security_dir,
                 "join with DDS Security as the supervisor, credentials from DIR (./helmsman "
                 "security init)")
      ->type_name("DIR");
  cli::add_json(app, json);
  if (const auto code = app.parse_args(argc, argv)) return *code;
  const std::string command = app.command();
  diag.values = split(values);
  if ((command == "wait" && split(services).empty()) ||
      (command == "wait-diagnostic" && diag.values.empty())) {
    std::cerr << "helmsman-status: " << (command == "wait" ? "--services" : "--values")
              << " needs at least one name\n";
    return cli::kExitUsage;
  }
  std::optional<StatusBoard> board_storage;
  try {
    board_storage.emplace(domain, security_dir);
  } catch (const std::exception& e) {
    std::cerr << "helmsman-status: " << e.what() << "\n";
    return 1;
  }
  StatusBoard& board = *board_storage;
  if (command == "wait") return wait_active(board, split(services), timeout, json);
  if (command == "wait-diagnostic") return wait_diagnostic(board, diag, timeout, json);
  std::this_thread::sleep_for(std::chrono::duration<double>(duration));
  const auto seen = board.snapshot();
  for (const auto& [name, s] : seen) {
    std::cerr << name << ": " << s.state << " (pid " << s.pid << " on " << s.host << ", "
              << s.warnings << " warnings)\n";
  }
  if (json) std::cout << nlohmann::json{{"services", to_json(seen)}}.dump() << "\n";
  return 0;
}
