#include "helmsman/vessel_io/datum_config.hpp"

namespace helmsman::vessel_io {

Datum read_datum(std::optional<config::Reader> map, Datum d) {
  if (!map) return d;
  d.latitude_deg = map->number_or("latitude_deg", d.latitude_deg, {-90.0, 90.0});
  d.longitude_deg = map->number_or("longitude_deg", d.longitude_deg, {-180.0, 180.0});
  d.height_m = map->number_or("height_m", d.height_m, {-10000.0, 10000.0});
  map->finish();
  return d;
}

}  // namespace helmsman::vessel_io
