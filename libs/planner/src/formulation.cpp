#include "formulation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace helmsman::planner::detail {

namespace {

double time_of(const PlanningProblem& p, int k) { return p.dt_s * k; }

// Largest L1 deviation D at step k that an incumbent of cost C still allows: the deviation
// changes by at most `delta` per step, so a deviation D at k costs at least
// c_min * sum_j max(0, D - |j - k| * delta) over the horizon.
double deviation_budget(int k, int steps, double delta, double c_min, double cost) {
  auto least_cost = [&](double d) {
    double sum = 0.0;
    for (int j = 1; j <= steps; ++j) sum += std::max(0.0, d - std::abs(j - k) * delta);
    return c_min * sum;
  };
  double lo = 0.0, hi = cost / c_min + 1.0;
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (lo + hi);
    (least_cost(mid) <= cost ? lo : hi) = mid;
  }
  return hi;
}

std::vector<StepBox> step_boxes(const PlanningProblem& p, const PlannerParams& params,
                                const ModelOptions& o, std::optional<double> cost_bound) {
  std::vector<StepBox> boxes(p.steps + 1);
  const double ref_step = p.nominal_speed_mps * p.dt_s;
  const double own_step = (o.polygon_speed ? 1.0 : std::sqrt(2.0)) * p.max_speed_mps * p.dt_s;
  const double delta = std::sqrt(2.0) * (ref_step + own_step);
  const double c_min = std::min(params.cost_x, params.cost_y);
  for (int k = 0; k <= p.steps; ++k) {
    const double reach = p.max_speed_mps * p.dt_s * k;
    StepBox& b = boxes[k];
    b = {p.start_m.x - reach, p.start_m.x + reach, p.start_m.y - reach, p.start_m.y + reach};
    if (!cost_bound) continue;
    const Vec2 r = p.reference_at(k);
    const double d = deviation_budget(k, p.steps, delta, c_min, *cost_bound);
    const double dx = std::min(d, *cost_bound / params.cost_x);
    const double dy = std::min(d, *cost_bound / params.cost_y);
    b.x_lo = std::max(b.x_lo, r.x - dx), b.x_hi = std::min(b.x_hi, r.x + dx);
    b.y_lo = std::max(b.y_lo, r.y - dy), b.y_hi = std::min(b.y_hi, r.y + dy);
  }
  return boxes;
}

// Range of dot(n, p) over a box.
std::pair<double, double> dot_range(Vec2 n, const StepBox& b) {
  const double lo = (n.x > 0 ? n.x * b.x_lo : n.x * b.x_hi) + (n.y > 0 ? n.y * b.y_lo : n.y * b.y_hi);
  const double hi = (n.x > 0 ? n.x * b.x_hi : n.x * b.x_lo) + (n.y > 0 ? n.y * b.y_hi : n.y * b.y_lo);
  return {lo, hi};
}

std::vector<HalfPlane> faces_at(const PlanningProblem& p, const Obstacle& o, int k,
                                const ModelOptions& opt) {
  const double t = time_of(p, k);
  const ConvexPolygon shape = opt.boxes ? bounding_box(o.shape_at(t)) : o.shape_at(t);
  return outward_faces(shape, o.margin_at(p.safety_margin_m, t) + opt.buffer);
}

class Builder {
 public:
  Builder(const PlanningProblem& p, const PlannerParams& params, const ModelOptions& o,
          std::optional<double> bound)
      : p_(p), params_(params), o_(o), boxes_(step_boxes(p, params, o, bound)) {}

  Formulated build() {
    add_positions();
    add_speed_limit();
    if (o_.accel && p_.max_accel_mps2) add_accel_limit();
    for (int i = 0; i < static_cast<int>(p_.obstacles.size()); ++i) add_obstacle(i);
    return std::move(f_);
  }

 private:
  void add_positions() {
    LinearModel& m = f_.model;
    for (int k = 0; k <= p_.steps; ++k) {
      const StepBox b = o_.tight ? boxes_[k] : StepBox{};
      const bool first = k == 0;
      f_.x.push_back(m.add_column(first ? p_.start_m.x : b.x_lo, first ? p_.start_m.x : b.x_hi,
                                  0.0, false));
      f_.y.push_back(m.add_column(first ? p_.start_m.y : b.y_lo, first ? p_.start_m.y : b.y_hi,
                                  0.0, false));
      const Vec2 r = p_.reference_at(k);
      const int wx = m.add_column(0.0, kInf, params_.cost_x, false);
      const int wy = m.add_column(0.0, kInf, params_.cost_y, false);
      // w >= |position - reference| (the paper's L1 slacks).
      m.add_row({{f_.x[k], 1.0}, {wx, -1.0}}, -kInf, r.x);
      m.add_row({{f_.x[k], 1.0}, {wx, 1.0}}, r.x, kInf);
      m.add_row({{f_.y[k], 1.0}, {wy, -1.0}}, -kInf, r.y);
      m.add_row({{f_.y[k], 1.0}, {wy, 1.0}}, r.y, kInf);
    }
  }

  void add_speed_limit() {
    const double step = p_.max_speed_mps * p_.dt_s;
    for (int k = 0; k < p_.steps; ++k) {
      if (!o_.polygon_speed) {
        f_.model.add_row({{f_.x[k + 1], 1.0}, {f_.x[k], -1.0}}, -step, step);
        f_.model.add_row({{f_.y[k + 1], 1.0}, {f_.y[k], -1.0}}, -step, step);
        continue;
      }
      add_polygon_limit({{f_.x[k + 1], 1.0}, {f_.x[k], -1.0}},
                        {{f_.y[k + 1], 1.0}, {f_.y[k], -1.0}}, {0.0, 0.0}, step,
                        o_.speed_sides);
    }
  }

  void add_accel_limit() {
    const double dv = *p_.max_accel_mps2 * p_.dt_s * p_.dt_s;
    if (p_.start_velocity_mps) {
      const Vec2 v0 = p_.dt_s * *p_.start_velocity_mps;
      add_polygon_limit({{f_.x[1], 1.0}, {f_.x[0], -1.0}}, {{f_.y[1], 1.0}, {f_.y[0], -1.0}},
                        v0, dv, o_.accel_sides);
    }
    for (int k = 0; k + 1 < p_.steps; ++k) {
      add_polygon_limit({{f_.x[k + 2], 1.0}, {f_.x[k + 1], -2.0}, {f_.x[k], 1.0}},
                        {{f_.y[k + 2], 1.0}, {f_.y[k + 1], -2.0}, {f_.y[k], 1.0}}, {0.0, 0.0},
                        dv, o_.accel_sides);
    }
  }

  // |(ex, ey) - centre| <= radius through a polygon inscribed in that circle, so the limit
  // holds in every direction (per-axis limits would allow sqrt(2) x diagonally).
  void add_polygon_limit(const std::vector<Term>& ex, const std::vector<Term>& ey, Vec2 centre,
                         double radius, int sides) {
    const double apothem = radius * std::cos(std::numbers::pi / sides);
    for (int j = 0; j < sides; ++j) {
      const double a = 2.0 * std::numbers::pi * j / sides;
      const Vec2 n{std::cos(a), std::sin(a)};
      std::vector<Term> row;
      for (const Term& t : ex) row.push_back({t.column, n.x * t.coefficient});
      for (const Term& t : ey) row.push_back({t.column, n.y * t.coefficient});
      f_.model.add_row(row, -kInf, apothem + dot(n, centre));
    }
  }

  void add_obstacle(int index) {
    const Obstacle& obstacle = p_.obstacles[index];
    const int first = o_.segments ? 0 : 1;
    const int last = o_.segments ? p_.steps - 1 : p_.steps;
    for (int k = first; k <= last; ++k) {
      ObstacleUnit unit{index, o_.segments ? std::vector<int>{k, k + 1} : std::vector<int>{k},
                        {}, {}};
      std::vector<std::vector<HalfPlane>> per_endpoint;
      for (int e : unit.endpoints) per_endpoint.push_back(faces_at(p_, obstacle, e, o_));
      for (std::size_t face = 0; face < per_endpoint[0].size(); ++face) {
        std::vector<HalfPlane> across;
        for (const auto& faces : per_endpoint) across.push_back(faces[face]);
        unit.faces.push_back(across);
      }
      if (o_.tight) {
        add_tight_unit(std::move(unit));
      } else {
        add_paper_unit(std::move(unit));
      }
      if (f_.infeasible) return;
    }
  }

  // The paper: b_f = 1 relaxes face f by the uniform M; at most F - 1 relaxed.
  void add_paper_unit(ObstacleUnit unit) {
    std::vector<Term> count;
    for (const auto& face : unit.faces) {
      const int b = f_.model.add_column(0.0, 1.0, 0.0, true);
      for (std::size_t e = 0; e < unit.endpoints.size(); ++e) {
        const int k = unit.endpoints[e];
        const HalfPlane& h = face[e];
        f_.model.add_row({{f_.x[k], h.normal.x}, {f_.y[k], h.normal.y}, {b, o_.big_m}}, h.offset,
                         kInf);
      }
      unit.binaries.push_back(b);
      count.push_back({b, 1.0});
    }
    f_.model.add_row(count, -kInf, static_cast<double>(unit.faces.size()) - 1.0);
    f_.units.push_back(std::move(unit));
  }

  // Ours: a_f = 1 enforces face f; exactly one enforced (no symmetric duplicates); faces
  // unreachable within the step boxes are dropped, a unit already cleared is skipped, and
  // each row's M is the least that makes it redundant over the box.
  void add_tight_unit(ObstacleUnit unit) {
    std::vector<std::vector<HalfPlane>> usable;
    for (const auto& face : unit.faces) {
      bool always = true, possible = true;
      for (std::size_t e = 0; e < unit.endpoints.size(); ++e) {
        const auto [lo, hi] = dot_range(face[e].normal, boxes_[unit.endpoints[e]]);
        always = always && lo >= face[e].offset;
        possible = possible && hi >= face[e].offset;
      }
      if (always) return;
      if (possible) usable.push_back(face);
    }
    if (usable.empty()) {
      f_.infeasible = "obstacle " + std::to_string(p_.obstacles[unit.obstacle].id) +
                      " cannot be cleared at step " + std::to_string(unit.endpoints.back());
      return;
    }
    unit.faces = std::move(usable);
    std::vector<Term> count;
    for (const auto& face : unit.faces) {
      const int b = unit.faces.size() == 1 ? -1 : f_.model.add_column(0.0, 1.0, 0.0, true);
      for (std::size_t e = 0; e < unit.endpoints.size(); ++e) add_face_row(unit, face[e], e, b);
      unit.binaries.push_back(b);
      if (b >= 0) count.push_back({b, 1.0});
    }
    if (!count.empty()) f_.model.add_row(count, 1.0, 1.0);
    f_.units.push_back(std::move(unit));
  }

  void add_face_row(const ObstacleUnit& unit, const HalfPlane& h, std::size_t e, int binary) {
    const int k = unit.endpoints[e];
    const std::vector<Term> lhs{{f_.x[k], h.normal.x}, {f_.y[k], h.normal.y}};
    if (binary < 0) {
      f_.model.add_row(lhs, h.offset, kInf);
      return;
    }
    const double lo = dot_range(h.normal, boxes_[k]).first;
    const double m = h.offset - lo;
    if (m <= 0.0) return;
    std::vector<Term> row = lhs;
    row.push_back({binary, -m});
    f_.model.add_row(row, h.offset - m, kInf);
  }

  const PlanningProblem& p_;
  const PlannerParams& params_;
  const ModelOptions& o_;
  std::vector<StepBox> boxes_;
  Formulated f_;
};

}  // namespace

ModelOptions options_for(const PlannerParams& params) {
  ModelOptions o;
  o.big_m = params.paper_big_m_m;
  o.speed_sides = params.speed_polygon_sides;
  o.accel_sides = params.accel_polygon_sides;
  o.buffer = params.clearance_buffer_m;
  const bool paper_like = params.formulation == Formulation::paper || params.paper_semantics;
  if (paper_like) {
    o.segments = false, o.boxes = true, o.polygon_speed = false, o.accel = false;
    o.buffer = 0.0;
  }
  o.tight = params.formulation == Formulation::ours;
  return o;
}

Formulated formulate(const PlanningProblem& problem, const PlannerParams& params,
                     const ModelOptions& options, std::optional<double> cost_bound) {
  return Builder(problem, params, options, cost_bound).build();
}

std::vector<double> assignment_for(const Formulated& f, const std::vector<Vec2>& path) {
  std::vector<double> values(f.model.columns(), 0.0);
  for (const ObstacleUnit& unit : f.units) {
    std::size_t best = 0;
    double best_slack = -kInf;
    for (std::size_t face = 0; face < unit.faces.size(); ++face) {
      double slack = kInf;
      for (std::size_t e = 0; e < unit.endpoints.size(); ++e) {
        const HalfPlane& h = unit.faces[face][e];
        slack = std::min(slack, dot(h.normal, path[unit.endpoints[e]]) - h.offset);
      }
      if (slack > best_slack) best_slack = slack, best = face;
    }
    for (std::size_t face = 0; face < unit.faces.size(); ++face) {
      if (unit.binaries[face] < 0) continue;
      values[unit.binaries[face]] = face == best ? 1.0 : 0.0;
    }
  }
  return values;
}

void fix_binaries(Formulated& f, const std::vector<double>& values) {
  for (const ObstacleUnit& unit : f.units) {
    for (int b : unit.binaries) {
      if (b >= 0) f.model.fix_column(b, std::round(values[b]));
    }
  }
}

std::vector<Vec2> positions_of(const Formulated& f, const std::vector<double>& values) {
  std::vector<Vec2> out;
  out.reserve(f.x.size());
  for (std::size_t k = 0; k < f.x.size(); ++k) out.push_back({values[f.x[k]], values[f.y[k]]});
  return out;
}

}  // namespace helmsman::planner::detail
