#pragma once
// Subcommands of helmsman-simtool. Each returns a JSON object (for --json) and writes its
// human-readable report to the given stream. Failures are reported in the JSON ("ok").

#include <nlohmann/json.hpp>
#include <ostream>

#include "helmsman/vessel/manoeuvres.hpp"
#include "helmsman/vessel/nomoto.hpp"

namespace helmsman::simtool {

nlohmann::json identify(const vessel::VesselParams& p, const vessel::IdentificationSettings& s,
                        std::ostream& text);
nlohmann::json turning(const vessel::VesselParams& p, const vessel::TurningCircleSettings& s,
                       std::ostream& text);
nlohmann::json zigzag(const vessel::VesselParams& p, const vessel::ZigZagSettings& s,
                      std::ostream& text);
nlohmann::json bench(const vessel::VesselParams& p, double seconds, std::ostream& text);

}  // namespace helmsman::simtool
