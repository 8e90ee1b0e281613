#pragma once
// What a benchmark ran on, so numbers from different machines are not compared blindly.

#include <string>

namespace helmsman::machine {

struct Machine {
  std::string cpu_model;    // "model name" from /proc/cpuinfo, or "unknown"
  int logical_cores = 0;    // processors the OS reports
  double load_1min = -1.0;  // 1-minute load average (/proc/loadavg); -1: unknown
};

Machine describe_machine();

}  // namespace helmsman::machine
