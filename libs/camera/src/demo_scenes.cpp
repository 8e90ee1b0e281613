#include "helmsman/camera/demo_scenes.hpp"

namespace helmsman::camera {

Scene five_vessel_scene() {
  Scene scene;
  scene.bodies = {
      default_body(1, BodyClass::kTugboat, 3.0, -0.8, 1.2),
      default_body(2, BodyClass::kOffshoreVessel, 5.5, 1.3, -2.5),
      default_body(3, BodyClass::kTugboat, 7.5, -2.6, 0.3),
      default_body(4, BodyClass::kOffshoreVessel, 2.2, 1.0, 3.0),
      default_body(5, BodyClass::kTugboat, 9.0, 3.2, -1.0),
  };
  return scene;
}

Scene harbour_scene() {
  Scene scene = five_vessel_scene();
  Body quay = default_body(10, BodyClass::kStaticBox, 12.0, 0.0, 1.5707963267948966);
  quay.dimensions = {16.0, 1.0, 0.4};
  Body buoy = default_body(11, BodyClass::kStaticBox, 4.0, -1.8, 0.0);
  buoy.dimensions = {0.12, 0.12, 0.18};
  buoy.colour = Rgb8{236, 196, 24};
  scene.bodies.push_back(quay);
  scene.bodies.push_back(buoy);
  return scene;
}

}  // namespace helmsman::camera
