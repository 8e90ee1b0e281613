#pragma once
// The receding-horizon part of `plantool bench`: replan times through multi-target Imazu
// encounters, three targets and five (docs/benchmarks.md).
#include <nlohmann/json.hpp>

#include "commands.hpp"

namespace helmsman::plantool {

// {targets_3: {...}, targets_5: {...}, settings, load}; throws on a missing class table.
nlohmann::json bench_receding(const BenchArgs& args);

}  // namespace helmsman::plantool
