#pragma once

#include <cstdint>
#include <string>

namespace helmsman::plantool {

struct BenchArgs {
  int runs = 5;
  int threads = 1;
  int replans = 1000;      // receding: per target count
  std::uint64_t seed = 1;  // receding: the encounters' variation
  std::string config;      // receding: planner config; empty as for `plan`
  bool scaling = false, colregs = false, receding_only = false, json = false;
  int layouts = 0;               // > 0: the layout benchmark on seeds 1..layouts, alone
  bool recompute = false;        // layouts: prove every optimum again (else the cache's)
  double proof_limit_s = 120.0;  // layouts: limit of a proof [s]
  int proof_jobs = 2;            // layouts: proofs run side by side
  double layout_limit_s = 0.25;  // layouts: the limit of the plan judged [s]
  bool cpu_clock = false;        // layouts: the 0.25 s on the thread's CPU time, not wall
  std::string layouts_cache;     // layouts: empty = config/bench/planner_layouts.json
};

struct PlanArgs {
  std::string scenario;
  std::string mode = "global";  // global | receding
  std::string formulation;      // empty (the config's) | ours | paper
  int steps = 60;
  std::string config;  // empty: config/planner.yaml from the working directory up, if any
  std::string csv;
  bool json = false;
};

int run_bench(const BenchArgs& args);
int run_plan(const PlanArgs& args);

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;

}  // namespace helmsman::plantool
