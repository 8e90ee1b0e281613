#include "world.hpp"

#include <cmath>
#include <limits>

namespace helmsman::lockstep {
namespace {

control::Polygon to_polygon(const planner::ConvexPolygon& p) {
  control::Polygon out;
  for (const auto& v : p.vertices) out.push_back({v.x, v.y});
  return out;
}

// Hull outline: corners and edge midpoints, NED.
control::Polygon hull_outline(const vessel::VesselState& x, double length_m, double beam_m) {
  const double c = std::cos(x.psi_rad), s = std::sin(x.psi_rad);
  const double hl = 0.5 * length_m, hb = 0.5 * beam_m;
  control::Polygon out;
  for (const auto& [bx, by] : {std::pair{hl, hb},
                               {hl, 0.0},
                               {hl, -hb},
                               {0.0, -hb},
                               {-hl, -hb},
                               {-hl, 0.0},
                               {-hl, hb},
                               {0.0, hb}}) {
    out.push_back({x.x_m + c * bx - s * by, x.y_m + s * bx + c * by});
  }
  return out;
}

}  // namespace

ScenarioWorld::ScenarioWorld(const scenario::Scenario& s, double margin_growth_mps)
    : scenario_(s), margin_growth_mps_(margin_growth_mps) {
  for (const auto& o : s.obstacles) {
    control::Polygon p;
    for (const auto& v : o.vertices) p.push_back({v.x_m, v.y_m});
    static_.push_back(std::move(p));
  }
}

std::vector<planner::Obstacle> ScenarioWorld::obstacles_at(double t_s) const {
  std::vector<planner::Obstacle> out;
  int id = 1;
  for (const auto& o : scenario_.obstacles) {
    planner::Obstacle ob;
    ob.id = id++;
    for (const auto& v : o.vertices) ob.shape.vertices.push_back({v.x_m, v.y_m});
    out.push_back(std::move(ob));
  }
  for (const auto& v : scenario_.traffic) {
    const scenario::TrafficState st = scenario::traffic_state_at(v, t_s);
    const auto& dims = scenario_.classes.at(v.vessel_class);
    out.push_back(planner::Obstacle::rectangle(id++, {st.pose.x_m, st.pose.y_m}, st.pose.psi_rad,
                                               dims.length_m, dims.beam_m,
                                               {st.velocity_north_mps, st.velocity_east_mps}));
    out.back().margin_growth_mps = margin_growth_mps_;
  }
  return out;
}

std::vector<control::Polygon> ScenarioWorld::footprints_at(double t_s) const {
  std::vector<control::Polygon> out;
  for (const auto& o : obstacles_at(t_s)) out.push_back(to_polygon(o.shape));
  return out;
}

double clearance_m(const std::vector<control::Polygon>& footprints, double x_m, double y_m) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : footprints) best = std::min(best, control::signed_distance(p, x_m, y_m));
  return best;
}

bool hull_overlaps(const std::vector<control::Polygon>& footprints, const vessel::VesselState& x,
                   double length_m, double beam_m) {
  const control::Polygon hull = hull_outline(x, length_m, beam_m);
  for (const auto& p : footprints) {
    if (control::signed_distance(p, x.x_m, x.y_m) < 0.0) return true;
    for (const auto& q : hull) {
      if (control::signed_distance(p, q[0], q[1]) < 0.0) return true;
    }
    for (const auto& v : p) {
      if (control::signed_distance(hull, v[0], v[1]) < 0.0) return true;
    }
  }
  return false;
}

}  // namespace helmsman::lockstep
