#pragma once
// The pieces of a scenario file, for other files that share its format (an operator's
// mission file, libs/mission): a point {x_m, y_m}; a static obstacle (id, box or polygon,
// height_m, class), checked as the scenario loader checks it.
#include "helmsman/config/reader.hpp"
#include "helmsman/scenario/scenario.hpp"

namespace helmsman::scenario {

geometry::Vec2 read_point(config::Reader r);
StaticObstacle read_obstacle(config::Reader r);

}  // namespace helmsman::scenario
