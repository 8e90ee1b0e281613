#include "helmsman/perception/types.hpp"

#include <algorithm>
#include <cmath>

#include "helmsman/support/enum_table.hpp"

namespace helmsman::perception {

namespace {
constexpr std::array kClassNames{"unknown", "tugboat", "offshore_vessel"};
static_assert(support::covers<VesselClass::kOffshoreVessel>(kClassNames));
}  // namespace

const char* to_string(VesselClass c) { return support::lookup(kClassNames, c, "unknown"); }

std::optional<VesselClass> vessel_class_named(std::string_view name) {
  return support::find_name<VesselClass>(kClassNames, name);
}

double intersection_over_union(const ImageBox& a, const ImageBox& b) {
  const ImageBox overlap{std::max(a.u_min, b.u_min), std::max(a.v_min, b.v_min),
                         std::min(a.u_max, b.u_max), std::min(a.v_max, b.v_max)};
  const double inter = double(overlap.area());
  const double uni = double(a.area()) + double(b.area()) - inter;
  return uni > 0 ? inter / uni : 0.0;
}

double wrap_angle(double a_rad) {
  a_rad = std::remainder(a_rad, 2 * std::numbers::pi);
  return a_rad;
}

}  // namespace helmsman::perception
