#include "helmsman/vessel_fit/fit.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>

#include "helmsman/vessel/actuators.hpp"
#include "helmsman/vessel/fossen_model.hpp"
#include "helmsman/vessel/simulator.hpp"

namespace helmsman::vessel_fit {
namespace {

using vessel::VesselParams;
using vessel::VesselState;
using Vector3 = vessel::Vector3;

// A fitted value: its key, where it sits in VesselParams, and its scale (the optimiser
// works on value / scale, so every variable starts near 1 and shares one step size).
struct Parameter {
  std::string key;
  std::function<double&(VesselParams&)> ref;
  double scale = 1.0;
  bool may_be_zero = false;  // quadratic damping and added mass; the rest must stay > 0
};

Parameter param(std::string key, std::function<double&(VesselParams&)> ref, double fallback,
                bool may_be_zero, const VesselParams& start) {
  VesselParams copy = start;
  const double v = ref(copy);
  return {std::move(key), std::move(ref), v > 0.0 ? v : fallback, may_be_zero};
}

std::vector<Parameter> hull_parameters(const VesselParams& p, bool added_mass) {
  const double d66 = p.hull.damping.d66_nms;
  std::vector<Parameter> out = {
      param(
          "d11_ns_per_m", [](VesselParams& v) -> double& { return v.hull.damping.d11_ns_per_m; },
          1.0, false, p),
      param(
          "d22_ns_per_m", [](VesselParams& v) -> double& { return v.hull.damping.d22_ns_per_m; },
          1.0, false, p),
      param(
          "d66_nms", [](VesselParams& v) -> double& { return v.hull.damping.d66_nms; }, 1.0, false,
          p),
      // From zero: as much quadratic as linear yaw damping at 1 rad/s.
      param(
          "n_rr_nms2", [](VesselParams& v) -> double& { return v.hull.damping.n_rr_nms2; }, d66,
          true, p)};
  if (added_mass) {
    const double m = p.hull.mass.m_kg, iz = p.hull.mass.iz_kgm2;
    out.push_back(param(
        "x_udot_kg", [](VesselParams& v) -> double& { return v.hull.added_mass.x_udot_kg; },
        0.1 * m, true, p));
    out.push_back(param(
        "y_vdot_kg", [](VesselParams& v) -> double& { return v.hull.added_mass.y_vdot_kg; },
        0.1 * m, true, p));
    out.push_back(param(
        "n_rdot_kgm2", [](VesselParams& v) -> double& { return v.hull.added_mass.n_rdot_kgm2; },
        0.1 * iz, true, p));
  }
  return out;
}

// Thrust coefficients of the thrusters the run drove; the others are held.
std::vector<Parameter> thrust_parameters(const VesselParams& p, const ManoeuvreRecord& r,
                                         std::vector<std::string>& held) {
  std::vector<Parameter> out;
  for (std::size_t a = 0; a < p.azimuths.size(); ++a) {
    const std::string key = p.azimuths[a].id + ".thrust_coefficient_ns2";
    if (!r.azimuth_driven[a]) {
      held.push_back(key);
      continue;
    }
    out.push_back(param(
        key, [a](VesselParams& v) -> double& { return v.azimuths[a].thrust_coefficient_ns2; }, 1.0,
        false, p));
  }
  if (p.bow_thruster.present && r.bow_driven) {
    out.push_back(param(
        "thrust_per_pwm_n",
        [](VesselParams& v) -> double& { return v.bow_thruster.thrust_per_pwm_n; }, 1.0, false, p));
  } else if (p.bow_thruster.present) {
    held.push_back("thrust_per_pwm_n");
  }
  return out;
}

// The sample nearest to time t_s.
std::size_t nearest(const std::vector<PoseSample>& poses, double t_s) {
  const auto it = std::lower_bound(poses.begin(), poses.end(), t_s,
                                   [](const PoseSample& p, double t) { return p.t_s < t; });
  if (it == poses.end()) return poses.size() - 1;
  if (it != poses.begin() && t_s - std::prev(it)->t_s < it->t_s - t_s)
    return static_cast<std::size_t>(it - poses.begin()) - 1;
  return static_cast<std::size_t>(it - poses.begin());
}

// d/dt at t0 of the parabola through (t0, 0), (ta, fa), (tb, fb): second order, so a
// turn's curvature does not bias the start velocity of a window.
double slope(double t0, double ta, double fa, double tb, double fb) {
  const double a = ta - t0, b = tb - t0;
  return (fa * b * b - fb * a * a) / (a * b * (b - a));
}

// The recorded state at sample i. Velocities the trace does not have are the slopes of
// the poses around it (about 0.25 s either side, or ahead at the start of the record).
VesselState initial_state(const std::vector<PoseSample>& poses, std::size_t i) {
  const PoseSample& s = poses[i];
  if (s.u_mps && s.v_mps && s.r_radps) {
    return {s.x_m, s.y_m, s.psi_rad, *s.u_mps, *s.v_mps, *s.r_radps};
  }
  constexpr double kHalfSpanS = 0.25;
  std::size_t ia = nearest(poses, s.t_s - kHalfSpanS), ib = nearest(poses, s.t_s + kHalfSpanS);
  if (ia == i) ia = ib, ib = nearest(poses, s.t_s + 2.0 * kHalfSpanS);  // no sample before
  if (ia == i || ib == i || ia == ib) return {s.x_m, s.y_m, s.psi_rad, 0.0, 0.0, 0.0};
  const PoseSample &pa = poses[ia], &pb = poses[ib];
  auto d = [&](double fa, double fb) { return slope(s.t_s, pa.t_s, fa, pb.t_s, fb); };
  const double vn = d(pa.x_m - s.x_m, pb.x_m - s.x_m), ve = d(pa.y_m - s.y_m, pb.y_m - s.y_m);
  const double r =
      d(vessel::wrap_angle(pa.psi_rad - s.psi_rad), vessel::wrap_angle(pb.psi_rad - s.psi_rad));
  const double c = std::cos(s.psi_rad), sn = std::sin(s.psi_rad);
  return {s.x_m, s.y_m, s.psi_rad, c * vn + sn * ve, -sn * vn + c * ve, r};
}

// The record on the simulator's integration grid, everything that does not depend on the
// fitted values computed once: each thruster's force per unit coefficient at every step
// (the actuators' rate limits are known, so their states follow from the set-points
// alone), the grid step of every sample and the windows.
class Problem {
 public:
  Problem(const ManoeuvreRecord& r, const VesselParams& start, const FitSettings& s)
      : record_(r),
        settings_(s),
        fine_dt_(1.0 / start.integration_rate_hz),
        substeps_(
            std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(s.step_s / fine_dt_)))),
        dt_(fine_dt_ * static_cast<double>(substeps_)) {
    t0_ = r.poses.front().t_s;
    for (const auto& pose : r.poses) {
      sample_step_.push_back(static_cast<std::size_t>(std::llround((pose.t_s - t0_) / dt_)));
    }
    unit_forces(start);
    make_windows();
  }

  std::size_t windows() const { return windows_.size(); }
  std::size_t samples() const { return residual_samples_; }

  // Mean weighted squared residual and the rms figures of the model p.
  FitErrors evaluate(const VesselParams& p) const {
    const vessel::FossenModel model(p.hull);
    const std::vector<double> k = coefficients(p);
    Sums sums;
    for (const auto& w : windows_) fly_window(model, k, w, sums);
    return sums.errors(settings_);
  }

 private:
  struct Window {
    std::size_t first, last;  // sample indices; the first gives the initial state
  };
  struct Sums {
    double cost = 0.0, pos2 = 0.0, psi2 = 0.0, speed2 = 0.0, r2 = 0.0;
    std::size_t n = 0, n_speed = 0, n_r = 0;
    bool diverged = false;
    FitErrors errors(const FitSettings&) const {
      if (diverged || n == 0) {
        const double inf = std::numeric_limits<double>::infinity();
        return {1e12, inf, inf, inf, inf};
      }
      auto rms = [](double sum, std::size_t count) {
        return count ? std::sqrt(sum / static_cast<double>(count)) : 0.0;
      };
      return {cost / static_cast<double>(n), rms(pos2, n), rms(psi2, n), rms(speed2, n_speed),
              rms(r2, n_r)};
    }
  };

  // The actuators at the simulator's own rate; their force averaged over each fit step.
  void unit_forces(const VesselParams& start) {
    VesselParams unit = start;
    for (auto& a : unit.azimuths) a.thrust_coefficient_ns2 = 1.0;
    unit.bow_thruster.thrust_per_pwm_n = 1.0;
    vessel::ThrusterSet thrusters(unit);  // at rest at the first sample
    const std::size_t steps = sample_step_.back();
    const std::size_t n_thrusters = start.azimuths.size() + (start.bow_thruster.present ? 1 : 0);
    unit_tau_.assign(n_thrusters, std::vector<Vector3>(steps, Vector3::Zero()));
    const double share = 1.0 / static_cast<double>(substeps_);
    std::size_t next = 0;
    const auto& cmds = record_.commands;
    for (std::size_t k = 0; k < steps * substeps_; ++k) {
      const double t = t0_ + static_cast<double>(k) * fine_dt_ + 1e-9;
      bool changed = false;
      while (next < cmds.size() && cmds[next].t_s <= t) ++next, changed = true;
      if (changed) thrusters.command(cmds[next - 1].command);
      thrusters.step(fine_dt_);
      const std::size_t step = k / substeps_;
      for (std::size_t a = 0; a < start.azimuths.size(); ++a) {
        unit_tau_[a][step] += share * thrusters.azimuths()[a].tau();
      }
      if (start.bow_thruster.present) unit_tau_.back()[step] += share * thrusters.bow().tau();
    }
  }

  // Windows of window_s, each starting inside the last by window_overlap of its length: more
  // windows, more recorded start states, so the noise of any one weighs less.
  void make_windows() {
    const auto& poses = record_.poses;
    const double stride = settings_.window_s * (1.0 - settings_.window_overlap);
    std::size_t first = 0;
    while (first + 2 < poses.size()) {
      std::size_t last = first, next = first;
      while (last + 1 < poses.size() &&
             poses[last + 1].t_s <= poses[first].t_s + settings_.window_s + 1e-9) {
        ++last;
      }
      while (next + 1 < poses.size() && poses[next].t_s < poses[first].t_s + stride - 1e-9) ++next;
      if (last >= first + 2) {
        windows_.push_back({first, last});
        initial_.push_back(initial_state(poses, first));
        residual_samples_ += last - first;
      }
      if (last + 1 >= poses.size()) break;
      first = std::max(next, first + 1);
    }
    if (windows_.empty()) throw FitInputError("the trace is too short for one fit window");
  }

  std::vector<double> coefficients(const VesselParams& p) const {
    std::vector<double> k;
    for (const auto& a : p.azimuths) k.push_back(a.thrust_coefficient_ns2);
    if (p.bow_thruster.present) k.push_back(p.bow_thruster.thrust_per_pwm_n);
    return k;
  }

  void add_residual(const VesselState& sim, const PoseSample& m, Sums& sums) const {
    const FitSettings& w = settings_;
    const double dx = sim.x_m - m.x_m, dy = sim.y_m - m.y_m;
    const double dpsi = vessel::wrap_angle(sim.psi_rad - m.psi_rad);
    double c = (dx * dx + dy * dy) / (w.position_scale_m * w.position_scale_m) +
               dpsi * dpsi / (w.heading_scale_rad * w.heading_scale_rad);
    sums.pos2 += dx * dx + dy * dy;
    sums.psi2 += dpsi * dpsi;
    if (m.u_mps && m.v_mps) {
      const double du = sim.u_mps - *m.u_mps, dv = sim.v_mps - *m.v_mps;
      if (w.use_velocities) c += (du * du + dv * dv) / (w.speed_scale_mps * w.speed_scale_mps);
      sums.speed2 += du * du + dv * dv;
      ++sums.n_speed;
    }
    if (m.r_radps) {
      const double dr = sim.r_radps - *m.r_radps;
      if (w.use_velocities) c += dr * dr / (w.yaw_rate_scale_radps * w.yaw_rate_scale_radps);
      sums.r2 += dr * dr;
      ++sums.n_r;
    }
    sums.cost += c;
    ++sums.n;
  }

  void fly_window(const vessel::FossenModel& model, const std::vector<double>& k, const Window& w,
                  Sums& sums) const {
    VesselState x = initial_[&w - windows_.data()];
    std::size_t next = w.first + 1;
    for (std::size_t step = sample_step_[w.first]; next <= w.last; ++step) {
      while (next <= w.last && sample_step_[next] == step) {
        add_residual(x, record_.poses[next], sums);
        ++next;
      }
      if (next > w.last) break;
      Vector3 tau = Vector3::Zero();
      for (std::size_t i = 0; i < k.size(); ++i) tau += k[i] * unit_tau_[i][step];
      x = model.step(x, tau, {}, dt_);
      if (!vessel::is_finite(x)) {
        sums.diverged = true;
        return;
      }
    }
  }

  const ManoeuvreRecord& record_;
  FitSettings settings_;
  double fine_dt_;        // the simulator's step
  std::size_t substeps_;  // simulator steps per fit step
  double dt_, t0_ = 0.0;  // the fit's step
  std::vector<std::size_t> sample_step_;
  std::vector<std::vector<Vector3>> unit_tau_;  // [thruster][grid step]
  std::vector<Window> windows_;
  std::vector<VesselState> initial_;  // per window
  std::size_t residual_samples_ = 0;
};

struct Objective {
  const Problem& problem;
  const std::vector<Parameter>& params;
  const VesselParams& start;
  const ProgressSink& progress;
  int evaluations = 0, improvements = 0;
  double best = std::numeric_limits<double>::infinity();

  VesselParams model(const double* x) const {
    VesselParams p = start;
    for (std::size_t i = 0; i < params.size(); ++i) params[i].ref(p) = x[i] * params[i].scale;
    return p;
  }
  double operator()(const double* x) {
    const double cost = problem.evaluate(model(x)).cost;
    ++evaluations;
    if (cost < best) best = cost, ++improvements;
    if (progress && evaluations % 100 == 0) progress({evaluations, best});
    return cost;
  }
};

double nlopt_objective(unsigned, const double* x, double*, void* data) {
  return (*static_cast<Objective*>(data))(x);
}

std::string stop_reason(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS:
      return "success";
    case NLOPT_STOPVAL_REACHED:
      return "stopval_reached";
    case NLOPT_FTOL_REACHED:
      return "ftol_reached";
    case NLOPT_XTOL_REACHED:
      return "xtol_reached";
    case NLOPT_MAXEVAL_REACHED:
      return "maxeval_reached";
    case NLOPT_MAXTIME_REACHED:
      return "maxtime_reached";
    case NLOPT_ROUNDOFF_LIMITED:
      return "roundoff_limited";
    case NLOPT_FORCED_STOP:
      return "forced_stop";
    case NLOPT_OUT_OF_MEMORY:
      return "out_of_memory";
    case NLOPT_INVALID_ARGS:
      return "invalid_args";
    default:
      return "failure";
  }
}

// Runs BOBYQA on x (scaled values) in place; returns NLopt's result.
nlopt_result minimise(Objective& f, std::vector<double>& x, const FitSettings& s) {
  const auto n = static_cast<unsigned>(x.size());
  nlopt_opt opt = nlopt_create(NLOPT_LN_BOBYQA, n);
  std::vector<double> lo(n), hi(n);
  for (unsigned i = 0; i < n; ++i) {
    lo[i] = f.params[i].may_be_zero ? 0.0 : s.lower_factor;
    hi[i] = s.upper_factor;
    x[i] = std::clamp(x[i], lo[i], hi[i]);
  }
  nlopt_set_lower_bounds(opt, lo.data());
  nlopt_set_upper_bounds(opt, hi.data());
  nlopt_set_min_objective(opt, nlopt_objective, &f);
  nlopt_set_xtol_rel(opt, s.xtol_rel);
  nlopt_set_maxeval(opt, s.max_evaluations);
  nlopt_set_initial_step1(opt, s.initial_step);
  double cost = 0.0;
  const nlopt_result r = nlopt_optimize(opt, x.data(), &cost);
  nlopt_destroy(opt);
  return r;
}

}  // namespace

FitErrors simulation_errors(const ManoeuvreRecord& record, const VesselParams& p,
                            const FitSettings& settings) {
  return Problem(record, p, settings).evaluate(p);
}

FitResult fit_vessel(const ManoeuvreRecord& record, const VesselParams& start,
                     const FitSettings& settings, const ProgressSink& progress) {
  FitResult out;
  std::vector<Parameter> params = hull_parameters(start, settings.fit_added_mass);
  for (auto& p : thrust_parameters(start, record, out.held)) params.push_back(std::move(p));
  std::vector<double> x;
  for (const auto& p : params) {
    VesselParams copy = start;
    x.push_back(p.ref(copy) / p.scale);
  }
  // Short windows first (they converge from far off), then longer ones from there (more of
  // the slow surge and yaw decay in each, less weight on each window's noisy start).
  FitSettings stage = settings;
  const Problem first(record, start, stage);
  Objective f{first, params, start, progress};
  nlopt_result r = minimise(f, x, stage);
  const Problem* last = &first;
  std::optional<Problem> refined;
  if (settings.refine_window_s > settings.window_s) {
    stage.window_s = settings.refine_window_s;
    stage.initial_step = 0.5 * settings.initial_step;
    last = &refined.emplace(record, start, stage);
    Objective g{*last, params, start, progress, f.evaluations, f.improvements};
    r = minimise(g, x, stage);
    f.evaluations = g.evaluations, f.improvements = g.improvements;
  }
  out.fitted = f.model(x.data());
  for (std::size_t i = 0; i < params.size(); ++i) {
    VesselParams copy = start;
    out.values.push_back({params[i].key, params[i].ref(copy), params[i].ref(out.fitted)});
  }
  out.start_errors = last->evaluate(start);
  out.errors = last->evaluate(out.fitted);
  out.evaluations = f.evaluations;
  out.improvements = f.improvements;
  out.stop_reason = stop_reason(r);
  out.converged = r == NLOPT_SUCCESS || r == NLOPT_FTOL_REACHED || r == NLOPT_XTOL_REACHED;
  out.windows = last->windows();
  out.samples = last->samples();
  return out;
}

}  // namespace helmsman::vessel_fit
