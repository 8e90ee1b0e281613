// helmsman-plantool: offline MILP planning and the planner benchmark.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>

#include "commands.hpp"

namespace helmsman::plantool {
namespace {

constexpr const char* kUsage = R"(usage:
  helmsman-plantool bench [--json] [--runs N] [--threads T] [--replans N] [--scaling] [--colregs]
      Paper scenario global plan (ours vs the paper's formulation, same run), receding
      horizon with 5 moving vessels (N = 30; --colregs: with the COLREGs mode), optional
      scaling table (steps x obstacles).
  helmsman-plantool plan --scenario FILE [--mode global|receding] [--formulation ours|paper]
                         [--steps N] [--config FILE] [--json] [--csv OUT]
      Plan a scenario; prints status, timing and the plan; --csv writes it.
Human-readable text goes to stderr; --json prints exactly one JSON object on stdout.
Exit status: 0 ok, 1 planning failed, 2 bad usage.
)";

bool is_help(const std::string& a) { return a == "--help" || a == "-h" || a == "help"; }

int dispatch(int argc, char** argv) {
  if (argc < 2 || is_help(argv[1])) {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? kExitUsage : kExitOk;
  }
  const std::string command = argv[1];
  for (int i = 2; i < argc; ++i) {
    if (is_help(argv[i])) {
      std::fputs(kUsage, stdout);
      return kExitOk;
    }
  }
  if (command == "bench") {
    auto args = Args::parse(argc, argv, 2, {"--json", "--scaling", "--colregs"},
                            {"--runs", "--threads", "--replans"});
    return args ? run_bench(*args) : kExitUsage;
  }
  if (command == "plan") {
    auto args =
        Args::parse(argc, argv, 2, {"--json"},
                    {"--scenario", "--mode", "--formulation", "--steps", "--config", "--csv"});
    return args ? run_plan(*args) : kExitUsage;
  }
  std::fprintf(stderr, "unknown command '%s'\n%s", command.c_str(), kUsage);
  return kExitUsage;
}

}  // namespace

std::optional<Args> Args::parse(int argc, char** argv, int first,
                                const std::vector<std::string>& switches,
                                const std::vector<std::string>& options) {
  Args args;
  for (int i = first; i < argc; ++i) {
    const std::string a = argv[i];
    const bool is_switch = std::find(switches.begin(), switches.end(), a) != switches.end();
    const bool is_option = std::find(options.begin(), options.end(), a) != options.end();
    if (is_switch) {
      args.values_[a] = "1";
    } else if (is_option && i + 1 < argc) {
      args.values_[a] = argv[++i];
    } else {
      std::fprintf(stderr, "bad argument '%s' (see --help)\n", a.c_str());
      return std::nullopt;
    }
  }
  return args;
}

std::string Args::get(const std::string& name, const std::string& fallback) const {
  const auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

int Args::integer(const std::string& name, int fallback) const {
  return has(name) ? std::stoi(get(name, "")) : fallback;
}

}  // namespace helmsman::plantool

int main(int argc, char** argv) {
  try {
    return helmsman::plantool::dispatch(argc, argv);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "bad number: %s\n", e.what());
    return helmsman::plantool::kExitUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return helmsman::plantool::kExitFailed;
  }
}
