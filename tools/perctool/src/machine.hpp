#pragma once
#include <string>

namespace helmsman::perctool {

struct Machine {
  std::string cpu_model;
  int logical_cores = 0;
};

// CPU model from /proc/cpuinfo and the number of hardware threads.
Machine describe_machine();

}  // namespace helmsman::perctool
