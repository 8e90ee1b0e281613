#pragma once
// KPI table (text, stderr) of lockstep results; their JSON is scoring::result_json.
#include <nlohmann/json.hpp>
#include <vector>

#include "helmsman/lockstep/runner.hpp"

namespace helmsman::scenariotool {

void print_kpi_table(const lockstep::ScenarioResult& r, const std::string& controller);
void print_suite_line(std::size_t index, std::size_t total, const lockstep::ScenarioResult& r);
void print_suite_header();
void write_trace_csv(const std::string& path, const lockstep::ScenarioResult& r);

}  // namespace helmsman::scenariotool
