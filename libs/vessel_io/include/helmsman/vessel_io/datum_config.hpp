#pragma once
// The WGS84 datum of a local NED frame as the configuration files spell it
// (`datum: {latitude_deg, longitude_deg, height_m}`), read by every service that converts.

#include <optional>

#include "helmsman/config/reader.hpp"
#include "helmsman/vessel_io/local_frame.hpp"

namespace helmsman::vessel_io {

// The map's keys over `fallback` (absent keys keep its values); out-of-range values and
// unknown keys are ConfigErrors. No map: the fallback.
Datum read_datum(std::optional<config::Reader> map, Datum fallback);

}  // namespace helmsman::vessel_io
