#include <cstdlib>
#include <iostream>
#include <string>

#include "helmsman/node/service.hpp"

namespace helmsman::node {
namespace {

void usage(std::ostream& o, std::string_view service, std::string_view summary) {
  o << "usage: helmsman-" << service << " [--config FILE] [--domain N] [--log-level LEVEL]"
    << " [--run-for SECONDS] [--set KEY=VALUE ...]\n"
    << summary << "\n\n"
    << "options:\n"
    << "  --config FILE      YAML configuration (strict: unknown keys are errors)\n"
    << "  --domain N         DDS domain id, overrides dds.domain (0..232)\n"
    << "  --log-level LEVEL  trace, debug, info, warn, error (default info)\n"
    << "  --run-for SECONDS  stop by itself after this long (default: until SIGINT/SIGTERM)\n"
    << "  --set KEY=VALUE    override one config key (dotted path, YAML value), repeatable\n"
    << "exit codes: 0 clean shutdown, 1 runtime failure, 2 bad usage or configuration\n";
}

bool parse_number(const std::string& text, double& out) {
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0';
}

}  // namespace

bool parse_options(int argc, char** argv, std::string_view service, std::string_view summary,
                   Options& o, int& exit_code) {
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= argc) return false;
      out = argv[++i];
      return true;
    };
    std::string v;
    double n = 0;
    if (a == "--help" || a == "-h") {
      usage(std::cout, service, summary);
      exit_code = 0;
      return false;
    } else if (a == "--config" && value(o.config_path)) {
    } else if (a == "--log-level" && value(o.log_level)) {
    } else if (a == "--set" && value(v)) {
      o.overrides.push_back(v);
    } else if (a == "--domain" && value(v) && parse_number(v, n) && n >= 0 && n <= 232 &&
               n == static_cast<int>(n)) {
      o.domain = static_cast<int>(n);
    } else if (a == "--run-for" && value(v) && parse_number(v, n) && n > 0) {
      o.run_for_s = n;
    } else {
      std::cerr << "helmsman-" << service << ": bad argument '" << a << "'\n";
      usage(std::cerr, service, summary);
      exit_code = 2;
      return false;
    }
  }
  return true;
}

}  // namespace helmsman::node
