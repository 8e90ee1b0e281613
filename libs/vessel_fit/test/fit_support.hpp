#pragma once
#include <string>

#include "helmsman/vessel/params.hpp"

namespace helmsman::vessel_fit::test {

inline vessel::VesselParams tito_neri() {
  return vessel::load_vessel_params(std::string(HELMSMAN_SOURCE_DIR) +
                                    "/config/vessels/tito_neri.yaml");
}

}  // namespace helmsman::vessel_fit::test
