#pragma once
// Rendering helpers shared by the perception tests.

#include "helmsman/camera/rgbd_renderer.hpp"

namespace helmsman::perception::test {

inline camera::Frame render_scene(const camera::Scene& scene, std::uint64_t seed = 3,
                                  std::int64_t stamp_ns = 0) {
  camera::RgbdRenderer renderer(camera::RgbdRendererParams{}, seed);
  return renderer.render(scene, stamp_ns);
}

inline camera::Scene one_body(camera::BodyClass c, double x, double y, double psi) {
  camera::Scene s;
  s.bodies.push_back(camera::default_body(1, c, x, y, psi));
  return s;
}

}  // namespace helmsman::perception::test
