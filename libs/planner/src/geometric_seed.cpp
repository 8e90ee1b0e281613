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

// The block swept far away towards `away`: no path passes the obstacle on that side.
// (A separate wall would leave a seam along the shared face for the graph to slip through.)
ConvexPolygon swept(const ConvexPolygon& block, Vec2 away) {
  constexpr double kFar = 1e4;  // [m], beyond any planning area
  const auto& v = block.vertices;
  const int n = static_cast<int>(v.size());
  int a = 0;  // the edge a -> a+1 facing `away` most (its two vertices are extreme)
  for (int i = 1; i < n; ++i) {
    if (dot(v[i] + v[(i + 1) % n], away) > dot(v[a] + v[(a + 1) % n], away)) a = i;
  }
  ConvexPolygon out;
  for (int i = 0; i < n; ++i) {
    out.vertices.push_back(v[i]);
    if (i == a) {
      out.vertices.push_back(v[i] + kFar * away);
      out.vertices.push_back(v[(i + 1) % n] + kFar * away);
    }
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

std::vector<Vec2> route_corners(const PlanningProblem& problem, double extra_margin_m) {
  std::vector<ConvexPolygon> blocks;
  std::vector<Vec2> nodes{problem.start_m, problem.goal_m};
  for (const Obstacle& o : problem.obstacles) {
    if (o.velocity_mps.x != 0.0 || o.velocity_mps.y != 0.0) continue;
    // Inflated less where the start (drifted into the margin) or the goal is nearer.
    const double room =
        std::min(distance(problem.start_m, o.shape), distance(problem.goal_m, o.shape));
    const double inflation = std::min(problem.safety_margin_m + extra_margin_m, 0.95 * room);
    ConvexPolygon block = offset_polygon(o.shape, inflation);
    if (contains(block, problem.start_m) || contains(block, problem.goal_m)) continue;
    for (const Vec2& v : block.vertices) nodes.push_back(v);
    blocks.push_back(std::move(block));
  }
  const std::vector<int> route = shortest_path(nodes, blocks);
  std::vector<Vec2> corners;
  for (std::size_t i = 1; i + 1 < route.size(); ++i) corners.push_back(nodes[route[i]]);
  return corners;
}

std::optional<std::vector<Vec2>> geometric_seed(const PlanningProblem& problem,
                                                double extra_margin_m,
                                                const std::vector<PassSide>& sides) {
  std::vector<ConvexPolygon> blocks;
  std::vector<Vec2> nodes{problem.start_m, problem.goal_m};
  const double horizon = problem.dt_s * problem.steps;
  const Vec2 along = problem.goal_m - problem.start_m;
  const double length = norm(along);
  const Vec2 d = length > 1e-9 ? (1.0 / length) * along : Vec2{1.0, 0.0};
  const Vec2 left{-d.y, d.x};
  for (std::size_t i = 0; i < problem.obstacles.size(); ++i) {
    const Obstacle& o = problem.obstacles[i];
    if (o.velocity_mps.x != 0.0 || o.velocity_mps.y != 0.0) continue;
    blocks.push_back(
        offset_polygon(o.shape, o.margin_at(problem.safety_margin_m, horizon) + extra_margin_m));
    for (const Vec2& v : blocks.back().vertices) nodes.push_back(v);
    const PassSide side = i < sides.size() ? sides[i] : PassSide::any;
    if (side != PassSide::any) {
      blocks.back() = swept(blocks.back(), side == PassSide::left ? -1.0 * left : left);
    }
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
