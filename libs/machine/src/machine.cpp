#include "helmsman/machine/machine.hpp"

#include <fstream>
#include <thread>

namespace helmsman::machine {

Machine describe_machine() {
  Machine m{"unknown", static_cast<int>(std::thread::hardware_concurrency())};
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    if (line.rfind("model name", 0) != 0) continue;
    const auto colon = line.find(':');
    if (colon != std::string::npos)
      m.cpu_model = line.substr(line.find_first_not_of(" \t", colon + 1));
    break;
  }
  std::ifstream loadavg("/proc/loadavg");
  if (double load = 0.0; loadavg >> load) m.load_1min = load;
  return m;
}

}  // namespace helmsman::machine
