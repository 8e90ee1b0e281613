#pragma once
// helmsman-simtool fit and excite: vessel model identification from a run folder
// (libs/vessel_fit) and the excitation trial that records one. Each returns the JSON
// object for --json and writes its progress and report to `text`. A missing or malformed
// run folder, or one the fit cannot use, throws cli::UsageError (exit 2).

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "helmsman/vessel_fit/excitation.hpp"
#include "helmsman/vessel_fit/fit.hpp"

namespace helmsman::simtool {

struct FitRequest {
  std::string run_dir;
  std::string vessel_path;  // the start model
  std::string out_path;     // fitted vessel file; empty: none
  vessel_fit::FitSettings settings;
};

nlohmann::json fit(const FitRequest& request, std::ostream& text);

nlohmann::json excite(const vessel::VesselParams& p, const vessel_fit::ExcitationSettings& s,
                      const std::string& run_dir, std::ostream& text);

}  // namespace helmsman::simtool
