#pragma once
// The fitted vessel as a vessel file: the start file with the fitted values put in, loadable
// by load_vessel_params (the simulator, the tools). Comments of the start file are not kept;
// the header comment says where the values came from.

#include <string>

#include "helmsman/vessel/params.hpp"

namespace helmsman::vessel_fit {

// Throws std::runtime_error when start_yaml is not a vessel file's YAML (a mapping with
// damping, added_mass and the vessel's azimuths).
std::string fitted_vessel_yaml(const std::string& start_yaml, const vessel::VesselParams& fitted,
                               const std::string& header_comment);

}  // namespace helmsman::vessel_fit
