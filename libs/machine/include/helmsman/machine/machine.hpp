#pragma once
// What a benchmark ran on, so numbers from different machines are not compared blindly.

#include <string>

namespace helmsman::machine {

struct Machine {
  std::string cpu_model;  // "model name" from /proc/cpuinfo, or "unknown"
  int logical_cores = 0;  // processors the OS reports
};

Machine describe_machine();

}  // namespace helmsman::machine
