#include "geometric_seed.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace helmsman::planner::detail {

namespace {

std::optional<Vec2> line_intersection(const HalfPlane& a, const HalfPlane& b) {
  const double det = a.normal.x * b.normal.y - a.normal.y * b.normal.x;
  if (std::abs(det) < 1e-12) return std::nullopt;
  return Vec2{(a.offset * b.normal.y - a.normal.y * b.offset) / det,
              (a.normal.x * b.offset - a.offset * b.normal.x) / det};
}

bool visible(Vec2 a, Vec2 b, const std::vector<ConvexPolygon>& blocks) {
  for (const ConvexPolygon& block : blocks) {
    if (segment_crosses(block, a, b)) return false;
  }
  return true;
}

std::vector<int> shortest_path(const std::vector<Vec2>& nodes,
                               const std::vector<ConvexPolygon>& blocks) {
  const std::size_t n = nodes.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> prev(n, -1);
  std::vector<bool> done(n, false);
  dist[0] = 0.0;
  for (std::size_t iter = 0; iter < n; ++iter) {
    int u = -1;
    for (std::size_t i = 0; i < n; ++i) {
      if (!done[i] && (u < 0 || dist[i] < dist[u])) u = static_cast<int>(i);
    }
    if (u < 0 || !std::isfinite(dist[u])) break;
    done[u] = true;
    if (u == 1) break;
    for (std::size_t v = 0; v < n; ++v) {
      if (done[v]) continue;
      const double d = dist[u] + norm(nodes[v] - nodes[u]);
      if (d < dist[v] && visible(nodes[u], nodes[v], blocks)) dist[v] = d, prev[v] = u;
    }
  }
  std::vector<int> path;
  if (prev[1] < 0) return path;
  for (int v = 1; v >= 0; v = prev[v]) path.push_back(v);
  std::reverse(path.begin(), path.end());
  return path;
}

std::vector<Vec2> walk(const std::vector<Vec2>& polyline, double step_m, int steps) {
  std::vector<Vec2> out{polyline.front()};
  std::size_t seg = 0;
  double along = 0.0;  // distance travelled on polyline[seg] -> polyline[seg + 1]
  for (int k = 1; k <= steps; ++k) {
    double remaining = step_m;
    while (seg + 1 < polyline.size()) {
      const double length = norm(polyline[seg + 1] - polyline[seg]);
      if (along + remaining <= length) {
        along += remaining;
        break;
      }
      remaining -= length - along;
      ++seg, along = 0.0;
    }
    if (seg + 1 >= polyline.size()) {
      out.push_back(polyline.back());
      continue;
    }
    const Vec2 d = polyline[seg + 1] - polyline[seg];
    out.push_back(polyline[seg] + (along / norm(d)) * d);
  }
  return out;
}

}  // namespace

ConvexPolygon offset_polygon(const ConvexPolygon& polygon, double margin_m) {
  const std::vector<HalfPlane> faces = outward_faces(polygon, margin_m);
  ConvexPolygon out;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const auto corner = line_intersection(faces[i], faces[(i + 1) % faces.size()]);
    if (corner) out.vertices.push_back(*corner);
  }
  return out;
}

std::optional<std::vector<Vec2>> geometric_seed(const PlanningProblem& problem,
                                                double extra_margin_m) {
  std::vector<ConvexPolygon> blocks;
  std::vector<Vec2> nodes{problem.start_m, problem.goal_m};
  const double horizon = problem.dt_s * problem.steps;
  for (const Obstacle& o : problem.obstacles) {
    if (o.velocity_mps.x != 0.0 || o.velocity_mps.y != 0.0) continue;
    blocks.push_back(
        offset_polygon(o.shape, o.margin_at(problem.safety_margin_m, horizon) + extra_margin_m));
    for (const Vec2& v : blocks.back().vertices) nodes.push_back(v);
  }
  for (const ConvexPolygon& block : blocks) {
    if (contains(block, problem.start_m) || contains(block, problem.goal_m)) return std::nullopt;
  }
  const std::vector<int> route = shortest_path(nodes, blocks);
  if (route.empty()) return std::nullopt;
  std::vector<Vec2> polyline;
  for (int i : route) polyline.push_back(nodes[i]);
  const double speed = std::min(problem.nominal_speed_mps, 0.95 * problem.max_speed_mps);
  return walk(polyline, speed * problem.dt_s, problem.steps);
}

}  // namespace helmsman::planner::detail
