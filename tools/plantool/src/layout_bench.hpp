#pragma once
// The layout part of `plantool bench`: the global plan within 0.25 s on seeded random
// layouts (planner/random_layouts.hpp) against their proven optima, which are cached in
// config/bench/planner_layouts.json (docs/benchmarks.md).
#include <nlohmann/json.hpp>

#include "commands.hpp"

namespace helmsman::plantool {

// {count, excess statistics of the planner and of its single-seed baseline, proof times,
// infeasible / failed / unproven counts, per-layout rows}. Throws on an unreadable cache.
nlohmann::json bench_layouts(const BenchArgs& args);

}  // namespace helmsman::plantool
