#pragma once
// Fixed scenes for benchmarks, the camtool and tests: the own ship at the origin heading
// north, other bodies spread over the field of view at 2-9 m.

#include "helmsman/camera/scene.hpp"

namespace helmsman::camera {

// Five vessels (three tugboats, two offshore vessels) at assorted ranges and headings.
Scene five_vessel_scene();

// The five vessels plus a quay wall across the far side and a yellow buoy.
Scene harbour_scene();

}  // namespace helmsman::camera
