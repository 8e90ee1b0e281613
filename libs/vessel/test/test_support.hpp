#pragma once
#include <string>

#include "helmsman/vessel/params.hpp"

namespace helmsman::vessel::test {

inline std::string repo_file(const std::string& rel) {
  return std::string(HELMSMAN_SOURCE_DIR) + "/" + rel;
}

inline VesselParams tito_neri() {
  return load_vessel_params(repo_file("config/vessels/tito_neri.yaml"));
}

}  // namespace helmsman::vessel::test
