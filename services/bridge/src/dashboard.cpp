#include "dashboard.hpp"

#include <nlohmann/json.hpp>

#include "scene.hpp"

namespace helmsman::bridge_service {
namespace {

using nlohmann::json;

json point(geometry::Vec2 p) { return json::array({p.x, p.y}); }

json points(const std::vector<geometry::Vec2>& ps) {
  json out = json::array();
  for (const auto& p : ps) out.push_back(point(p));
  return out;
}

json own_ship(const LivePicture& picture) {
  const auto& o = picture.own_ship();
  if (!o) return nullptr;
  return {{"x", o->pose.x}, {"y", o->pose.y}, {"psi", o->pose.psi},  {"u", o->u},
          {"v", o->v},      {"r", o->r},      {"speed", o->speed()}, {"stamp_ns", o->stamp_ns}};
}

json obstacles(const LivePicture& picture) {
  const double margin = picture.mission() ? picture.mission()->margin_m : 0.0;
  json out = json::array();
  for (const auto& o : picture.obstacles()) {
    out.push_back(
        {{"id", o.id},
         {"kind", o.kind},
         {"outline", points(o.outline)},
         {"margin", margin > 0 ? points(margin_ring(o.outline, margin)) : json::array()}});
  }
  return out;
}

json plan(const LivePicture& picture) {
  json pts = json::array();
  for (const auto& p : picture.plan().points) pts.push_back(point(p.position));
  return {{"id", picture.plan().id}, {"mode", picture.plan().mode}, {"points", std::move(pts)}};
}

json services(const LivePicture& picture, std::int64_t steady_now_ns) {
  json out = json::array();
  for (const auto& [name, s] : picture.services()) {
    out.push_back({{"name", name},
                   {"state", s.state},
                   {"host", s.host},
                   {"pid", s.pid},
                   {"uptime", s.uptime_s},
                   {"warnings", s.warnings},
                   {"errors", s.errors},
                   {"age", static_cast<double>(steady_now_ns - s.received_steady_ns) * 1e-9}});
  }
  return out;
}

// [[t_s, heading_rad, speed_mps, cross_track_m | null], ...], t relative to the newest.
json plots(const LivePicture& picture) {
  json out = json::array();
  if (picture.plots().empty()) return out;
  const std::int64_t newest = picture.plots().back().stamp_ns;
  for (const auto& p : picture.plots()) {
    out.push_back({static_cast<double>(p.stamp_ns - newest) * 1e-9, p.heading_rad, p.speed_mps,
                   p.cross_track_m ? json(*p.cross_track_m) : json(nullptr)});
  }
  return out;
}

}  // namespace

std::string dashboard_state(const LivePicture& picture, std::int64_t stamp_ns,
                            std::int64_t steady_now_ns) {
  const std::vector<geometry::Vec2> track(picture.track().begin(), picture.track().end());
  json mission = nullptr;
  if (const auto& m = picture.mission()) {
    mission = {
        {"goal", point(m->goal)}, {"margin", m->margin_m}, {"goal_tolerance", m->goal_tolerance_m}};
  }
  json control = nullptr;
  if (const auto& c = picture.control()) {
    control = {{"mode", c->mode},
               {"controller", c->controller},
               {"cross_track", c->cross_track_m},
               {"heading_error", c->heading_error_rad},
               {"speed_error", c->speed_error_mps}};
  }
  const auto ref = picture.reference();
  return json{{"stamp_ns", stamp_ns},
              {"own", own_ship(picture)},
              {"track", points(track)},
              {"obstacles", obstacles(picture)},
              {"plan", plan(picture)},
              {"reference", ref ? point(*ref) : json(nullptr)},
              {"mission", std::move(mission)},
              {"control", std::move(control)},
              {"services", services(picture, steady_now_ns)},
              {"plots", plots(picture)},
              {"verdict", picture.verdict()}}
      .dump(-1, ' ', false, json::error_handler_t::replace);
}

}  // namespace helmsman::bridge_service
