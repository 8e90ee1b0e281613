#include "helmsman/vessel/nomoto.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "trial.hpp"

namespace helmsman::vessel {
namespace {

using Vec3 = Eigen::Vector3d;

struct Residuals {
  Eigen::VectorXd r;
  Eigen::MatrixXd j;  // d r / d (K, T, psi0)
  double cost() const { return r.squaredNorm(); }
};

// psi(t) = psi0 + K*delta*(t - g), g = T*(1 - e^{-t/T});  dg/dT = (1 - e) - (t/T)*e.
Residuals evaluate(const Vec3& q, const std::vector<double>& t, const std::vector<double>& y,
                   double delta) {
  const auto n = static_cast<Eigen::Index>(t.size());
  Residuals out{Eigen::VectorXd(n), Eigen::MatrixXd(n, 3)};
  const double k = q(0), tc = q(1);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double ti = t[static_cast<std::size_t>(i)];
    const double e = std::exp(-ti / tc);
    const double g = tc * (1.0 - e);
    out.r(i) = q(2) + k * delta * (ti - g) - y[static_cast<std::size_t>(i)];
    out.j(i, 0) = delta * (ti - g);
    out.j(i, 1) = -k * delta * ((1.0 - e) - ti / tc * e);
    out.j(i, 2) = 1.0;
  }
  return out;
}

// Initial guess from the late, nearly linear part of the response: psi ~ psi0 + K*d*(t - T).
Vec3 initial_guess(const std::vector<double>& t, const std::vector<double>& y, double delta) {
  const std::size_t n = t.size(), a = n - std::max<std::size_t>(2, n / 5);
  const double slope = (y[n - 1] - y[a]) / std::max(1e-9, t[n - 1] - t[a]);
  const double k = slope / delta;
  const double tc = t[n - 1] - (y[n - 1] - y[0]) / (std::abs(slope) > 1e-12 ? slope : 1e-12);
  return {k, std::clamp(tc, 0.05, 100.0), y[0]};
}

}  // namespace

NomotoFitResult fit_nomoto(const std::vector<double>& t, const std::vector<double>& y,
                           double delta) {
  NomotoFitResult res;
  if (t.size() != y.size() || t.size() < 5 || !(std::abs(delta) > 0.0)) return res;
  Vec3 q = initial_guess(t, y, delta);
  Residuals cur = evaluate(q, t, y, delta);
  double lambda = 1e-3;
  for (res.iterations = 0; res.iterations < 200; ++res.iterations) {
    const Eigen::Matrix3d jtj = cur.j.transpose() * cur.j;
    Eigen::Matrix3d a = jtj;
    a.diagonal() += lambda * jtj.diagonal().cwiseMax(1e-12);
    const Vec3 dq = a.ldlt().solve(-cur.j.transpose() * cur.r);
    const Vec3 trial = q + dq;
    if (trial(1) > 1e-3 && trial.allFinite()) {
      Residuals next = evaluate(trial, t, y, delta);
      if (next.cost() < cur.cost()) {
        const double gain = cur.cost() - next.cost();
        q = trial;
        cur = std::move(next);
        lambda = std::max(lambda / 3.0, 1e-12);
        if (gain <= 1e-14 * (1.0 + cur.cost()) || dq.norm() < 1e-12 * (1.0 + q.norm())) {
          res.converged = true;
          break;
        }
        continue;
      }
    }
    lambda *= 4.0;
    if (lambda > 1e12) {
      res.converged = true;  // no further decrease possible: at a minimum
      break;
    }
  }
  res.k_per_s = q(0);
  res.t_s = q(1);
  res.psi0_rad = q(2);
  res.rms_error_rad = std::sqrt(cur.cost() / static_cast<double>(t.size()));
  // A T far beyond the record only fixes K/T (a parabola): the model is not identified.
  res.converged = res.converged && q.allFinite() && q(1) > 0.0 && q(1) < 5.0 * t.back();
  return res;
}

namespace {

struct Trace {
  std::vector<double> t_s, psi_rad;
  double speed_mps = 0.0, final_r = 0.0;
};

// One repetition: approach, step, record the heading sensor (stamps relative to the step).
Trace record_step(const VesselParams& p, const IdentificationSettings& s, std::uint64_t seed) {
  VesselSimulator sim = trial::approach(p, s.environment, s.surge_speed_rps, s.settle_s, seed);
  Trace tr;
  tr.speed_mps = trial::speed_over_ground(sim.truth());
  const std::int64_t t0 = sim.time_ns(), end = t0 + trial::seconds_to_ns(s.record_s);
  const double psi0 = sim.truth().psi_rad;
  trial::HeadingUnwrapper unwrap(psi0);
  sim.command(trial::steering_command(p, s.surge_speed_rps, s.step_rad));
  std::uint64_t seen = sim.measured().heading_seq;
  while (sim.time_ns() < end) {
    sim.step();
    const MeasuredState& m = sim.measured();
    if (m.heading_seq == seen || m.heading_stamp_ns < t0) continue;
    seen = m.heading_seq;
    tr.t_s.push_back(static_cast<double>(m.heading_stamp_ns - t0) * 1e-9);
    tr.psi_rad.push_back(unwrap(m.psi_rad) - psi0);
  }
  tr.final_r = sim.truth().r_radps;
  return tr;
}

}  // namespace

IdentificationResult identify_nomoto(const VesselParams& params, const IdentificationSettings& s) {
  VesselParams p = params;
  // Averaging needs the same sample instants in every repetition: no dropouts.
  p.sensors.heading.dropout_probability = 0.0;
  if (!s.sensor_noise) p.sensors.heading.heading_noise_rad = 0.0;
  IdentificationResult out;
  const int reps = std::max(1, s.repetitions);
  for (int i = 0; i < reps; ++i) {
    Trace tr = record_step(p, s, s.seed + static_cast<std::uint64_t>(i));
    if (i == 0) {
      out.t_s = tr.t_s;
      out.psi_rad.assign(tr.psi_rad.size(), 0.0);
      out.surge_speed_mps = tr.speed_mps;
      out.final_yaw_rate_radps = tr.final_r;
    }
    const std::size_t n = std::min(out.psi_rad.size(), tr.psi_rad.size());
    out.psi_rad.resize(n);
    out.t_s.resize(n);
    for (std::size_t k = 0; k < n; ++k) out.psi_rad[k] += tr.psi_rad[k] / reps;
  }
  out.repetitions = reps;
  out.fit = fit_nomoto(out.t_s, out.psi_rad, s.step_rad);
  return out;
}

}  // namespace helmsman::vessel
