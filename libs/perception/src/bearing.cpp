#include "helmsman/perception/bearing.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <tuple>

namespace helmsman::perception {
namespace {

using Vec2 = Eigen::Vector2d;
constexpr double kPi = std::numbers::pi;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Rotation by psi in NED's horizontal plane (x north, y east, clockwise positive).
Vec2 rotate(const Vec2& v, double c, double s) {
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

double huber(double x, double k) {
  const double a = std::abs(x);
  return a <= k ? 0.5 * a * a : k * (a - 0.5 * k);
}

constexpr int kMaxOutline = 12;
struct Outline {
  std::array<Vec2, kMaxOutline> v{};
  int n = 0;
};

// Top view of the hull in the body frame (x forward, y starboard), convex, in order:
// square stern, straight sides, then a tapered bow (elliptical or parabolic).
Outline hull_outline(const VesselClassInfo& g) {
  Outline o;
  const double hl = g.length_m / 2, hb = g.beam_m / 2;
  const double bow = g.bow_taper_of_length * g.length_m;
  o.v[std::size_t(o.n++)] = {-hl, -hb};
  o.v[std::size_t(o.n++)] = {-hl, hb};
  constexpr int kSteps = 3;
  for (int side = 1; side >= -1; side -= 2) {
    for (int k = 0; k <= kSteps; ++k) {
      const int step = side > 0 ? k : kSteps - k;
      if (side < 0 && step == kSteps) continue;  // the stem is already in
      const double t = double(step) / kSteps;
      const double a = t * kPi / 2;
      const double x = g.rounded_bow ? hl - bow + bow * std::sin(a) : hl - bow + bow * t;
      const double y = g.rounded_bow ? hb * std::cos(a) : hb * (1 - t * t);
      o.v[std::size_t(o.n++)] = {x, side * y};
    }
  }
  return o;
}

Outline superstructure_outline(const VesselClassInfo& g) {
  const double cx = g.superstructure_centre_of_length * g.length_m;
  const double hl = g.superstructure_length_of_length * g.length_m / 2;
  const double hb = g.superstructure_beam_of_beam * g.beam_m / 2;
  Outline o;
  o.v = {Vec2{cx - hl, -hb}, Vec2{cx - hl, hb}, Vec2{cx + hl, hb}, Vec2{cx + hl, -hb}};
  o.n = 4;
  return o;
}

struct ProfileBin {
  Vec2 direction;  // unit ray from the camera, NED
  double range_m;  // median observed horizontal range of the hull side, m
  double sigma_m;  // its noise, m
};

// The object as the camera saw it, in polar coordinates about the camera (at the origin).
struct Observation {
  double reference_azimuth = 0.0;  // azimuths below are relative to this, rad
  double low = 0.0, high = 0.0;    // silhouette extent, rad
  std::vector<ProfileBin> bins;
  bool has_superstructure = false;
  double sup_low = 0.0, sup_high = 0.0;  // superstructure extent, rad
  double median_range_m = 0.0;
  bool low_truncated = false, high_truncated = false;
  double pixel_angle = 0.0;
};

double relative_azimuth(const Vec2& q, double reference) {
  return wrap_angle(std::atan2(q.y(), q.x()) - reference);
}

double median_in_place(std::vector<double>& v) {
  auto mid = v.begin() + std::ptrdiff_t(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

void build_profile(const std::vector<std::pair<double, double>>& side, const ProfileFitParams& p,
                   Observation& obs) {
  const double width = obs.high - obs.low;
  const double bin_width = std::max(obs.pixel_angle, width / p.max_bins);
  const int n_bins = std::max(1, int(std::ceil(width / bin_width)));
  std::vector<std::vector<double>> ranges{std::size_t(n_bins)};
  for (const auto& [a, r] : side) {
    const int b = std::clamp(int((a - obs.low) / bin_width), 0, n_bins - 1);
    ranges[std::size_t(b)].push_back(r);
  }
  for (int b = 0; b < n_bins; ++b) {
    auto& rs = ranges[std::size_t(b)];
    if (rs.size() < 2) continue;
    const double az = obs.reference_azimuth + obs.low + (b + 0.5) * bin_width;
    const double r = median_in_place(rs);
    const double sigma = p.range_sigma_floor_m + p.range_sigma_per_range2 * r * r;
    obs.bins.push_back({{std::cos(az), std::sin(az)}, r, sigma});
  }
}

Observation observe(const BearingInput& in, const ProfileFitParams& p) {
  Observation obs;
  obs.pixel_angle = in.pixel_angle_rad;
  obs.low_truncated = in.low_azimuth_truncated;
  obs.high_truncated = in.high_azimuth_truncated;
  const double freeboard = in.vessel->freeboard_m;
  std::vector<double> ranges;
  Vec2 mean = Vec2::Zero();
  for (const CloudPoint& pt : in.points) mean += pt.ned_m.head<2>() - in.camera_ne_m;
  mean /= double(in.points.size());
  obs.reference_azimuth = std::atan2(mean.y(), mean.x());
  obs.low = obs.sup_low = kInfinity;
  obs.high = obs.sup_high = -kInfinity;
  std::vector<std::pair<double, double>> side;
  int sup_count = 0;
  for (const CloudPoint& pt : in.points) {
    const Vec2 q = pt.ned_m.head<2>() - in.camera_ne_m;
    const double a = relative_azimuth(q, obs.reference_azimuth), r = q.norm();
    ranges.push_back(r);
    if (pt.height_m > p.superstructure_of_freeboard * freeboard) {
      obs.sup_low = std::min(obs.sup_low, a);
      obs.sup_high = std::max(obs.sup_high, a);
      ++sup_count;
      continue;
    }
    obs.low = std::min(obs.low, a);
    obs.high = std::max(obs.high, a);
    if (pt.height_m >= p.side_low_m && pt.height_m <= p.side_top_of_freeboard * freeboard) {
      side.emplace_back(a, r);
    }
  }
  obs.median_range_m = median_in_place(ranges);
  obs.has_superstructure = sup_count >= p.min_superstructure_points;
  // The silhouette is the hull's; half a pixel either side for the pixels' own width.
  obs.low -= 0.5 * obs.pixel_angle;
  obs.high += 0.5 * obs.pixel_angle;
  obs.sup_low -= 0.5 * obs.pixel_angle;
  obs.sup_high += 0.5 * obs.pixel_angle;
  if (obs.high > obs.low) build_profile(side, p, obs);
  return obs;
}

struct Placed {
  std::array<Vec2, kMaxOutline> v{};
  int n = 0;
};

Placed place(const Outline& o, const Vec2& centre, double c, double s) {
  Placed out;
  out.n = o.n;
  for (int i = 0; i < o.n; ++i) out.v[std::size_t(i)] = centre + rotate(o.v[std::size_t(i)], c, s);
  return out;
}

bool contains_origin(const Placed& p) {
  for (int i = 0; i < p.n; ++i) {
    const Vec2& a = p.v[std::size_t(i)];
    const Vec2& b = p.v[std::size_t((i + 1) % p.n)];
    if (cross(b - a, -a) > 0) return false;  // outlines run clockwise in NED's (x, y)
  }
  return true;
}

std::pair<double, double> extent(const Placed& p, double reference) {
  double lo = kInfinity, hi = -kInfinity;
  for (int i = 0; i < p.n; ++i) {
    const double a = relative_azimuth(p.v[std::size_t(i)], reference);
    lo = std::min(lo, a);
    hi = std::max(hi, a);
  }
  return {lo, hi};
}

// Range along the unit ray d from the origin to the nearest edge of p, or infinity.
double ray_range(const Vec2& d, const Placed& p) {
  double best = kInfinity;
  for (int i = 0; i < p.n; ++i) {
    const Vec2& a = p.v[std::size_t(i)];
    const Vec2 e = p.v[std::size_t((i + 1) % p.n)] - a;
    const double denom = cross(d, e);
    if (std::abs(denom) < 1e-12) continue;
    const double t = cross(a, e) / denom, s = cross(a, d) / denom;
    if (s >= 0.0 && s <= 1.0 && t > 0.0) best = std::min(best, t);
  }
  return best;
}

double lateral_correction(const Observation& obs, std::pair<double, double> pred) {
  if (obs.low_truncated && obs.high_truncated) return 0.0;
  if (obs.low_truncated) return obs.high - pred.second;
  if (obs.high_truncated) return obs.low - pred.first;
  return 0.5 * ((obs.low + obs.high) - (pred.first + pred.second));
}

class PoseFitter {
 public:
  PoseFitter(const Observation& obs, const VesselClassInfo& g, const ProfileFitParams& p)
      : obs_(obs), hull_(hull_outline(g)), sup_(superstructure_outline(g)), p_(p), beam_(g.beam_m) {
    residuals_.reserve(obs.bins.size());
  }

  // Best centre for the heading and the cost of that pose.
  std::pair<Vec2, double> fit(double psi) {
    const double c = std::cos(psi), s = std::sin(psi);
    const double az = obs_.reference_azimuth;
    Vec2 centre = (obs_.median_range_m + 0.5 * beam_) * Vec2(std::cos(az), std::sin(az));
    for (int it = 0; it < p_.pose_iterations; ++it) {
      const double da = lateral_correction(obs_, extent(place(hull_, centre, c, s), az));
      centre = rotate(centre, std::cos(da), std::sin(da));
      const Placed hull = place(hull_, centre, c, s);
      residuals_.clear();
      for (const ProfileBin& b : obs_.bins) {
        const double t = ray_range(b.direction, hull);
        if (t < kInfinity) residuals_.push_back(b.range_m - t);
      }
      if (!residuals_.empty()) centre += median_in_place(residuals_) * centre.normalized();
    }
    return {centre, cost(centre, c, s)};
  }

 private:
  double cost(const Vec2& centre, double c, double s) const {
    const Placed hull = place(hull_, centre, c, s);
    if (contains_origin(hull)) return kInfinity;
    const double k = p_.huber_k;
    double profile = 0.0;
    for (const ProfileBin& b : obs_.bins) {
      const double t = ray_range(b.direction, hull);
      profile += t < kInfinity ? huber((b.range_m - t) / b.sigma_m, k) : huber(3 * k, k);
    }
    double total = p_.profile_weight * profile / double(std::max<std::size_t>(1, obs_.bins.size()));
    const auto pred = extent(hull, obs_.reference_azimuth);
    double low_miss = (pred.first - obs_.low) / obs_.pixel_angle;
    double high_miss = (pred.second - obs_.high) / obs_.pixel_angle;
    if (obs_.low_truncated) low_miss = std::max(0.0, low_miss);  // may run past the edge
    if (obs_.high_truncated) high_miss = std::min(0.0, high_miss);
    total += huber(low_miss / p_.extent_sigma_px, k) + huber(high_miss / p_.extent_sigma_px, k);
    if (obs_.has_superstructure) {
      const auto sup = extent(place(sup_, centre, c, s), obs_.reference_azimuth);
      const double mid = 0.5 * ((sup.first + sup.second) - (obs_.sup_low + obs_.sup_high));
      const double width = (sup.second - sup.first) - (obs_.sup_high - obs_.sup_low);
      const double scale = obs_.pixel_angle * p_.extent_sigma_px;
      total += p_.superstructure_weight * (huber(mid / scale, k) + huber(width / scale, k));
    }
    return total;
  }

  const Observation& obs_;
  Outline hull_, sup_;
  const ProfileFitParams& p_;
  double beam_;
  std::vector<double> residuals_;
};

struct Candidate {
  double psi = 0.0;
  Vec2 centre = Vec2::Zero();
  double cost = kInfinity;
};

// Pattern search: halve the step around the best heading until the finest step.
Candidate refine(PoseFitter& fitter, Candidate best, double step, double finest) {
  while (step >= finest) {
    for (double psi : {best.psi - step, best.psi + step}) {
      const auto [centre, cost] = fitter.fit(psi);
      if (cost < best.cost) best = {psi, centre, cost};
    }
    step *= 0.5;
  }
  best.psi = wrap_angle(best.psi);
  return best;
}

}  // namespace

BearingEstimate PcaBearingEstimator::estimate(const BearingInput& in) {
  BearingEstimate out;
  if (in.points.size() < 3) return out;
  Vec2 mean = Vec2::Zero();
  for (const CloudPoint& p : in.points) mean += p.ned_m.head<2>();
  mean /= double(in.points.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const CloudPoint& p : in.points) {
    const Vec2 d = p.ned_m.head<2>() - mean;
    cov += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const Vec2 axis = eig.eigenvectors().col(1), across = eig.eigenvectors().col(0);
  const double freeboard = in.vessel ? in.vessel->freeboard_m : params_.generic_freeboard_m;
  double u_min = kInfinity, u_max = -kInfinity, w_min = kInfinity, w_max = -kInfinity;
  double sup_u = 0.0;
  int sup_n = 0;
  for (const CloudPoint& p : in.points) {
    const Vec2 d = p.ned_m.head<2>() - mean;
    const double u = d.dot(axis), w = d.dot(across);
    u_min = std::min(u_min, u);
    u_max = std::max(u_max, u);
    w_min = std::min(w_min, w);
    w_max = std::max(w_max, w);
    if (p.height_m > params_.superstructure_of_freeboard * freeboard) {
      sup_u += u;
      ++sup_n;
    }
  }
  const double u_mid = 0.5 * (u_min + u_max);
  double heading = std::atan2(axis.y(), axis.x());
  const double forward = in.vessel ? in.vessel->superstructure_centre_of_length : 0.0;
  if (sup_n > 0 && forward != 0.0 && (sup_u / sup_n - u_mid) * forward < 0) heading += kPi;
  out.valid = true;
  out.heading_rad = wrap_angle(heading);
  out.centre_ne_m = mean + u_mid * axis + 0.5 * (w_min + w_max) * across;
  out.length_m = u_max - u_min;
  out.beam_m = w_max - w_min;
  return out;
}

BearingEstimate ProfileFitBearingEstimator::estimate(const BearingInput& in) {
  if (in.vessel == nullptr || in.vessel_class == VesselClass::kUnknown || in.points.size() < 3) {
    return fallback_.estimate(in);
  }
  const Observation obs = observe(in, params_);
  if (obs.bins.empty() && !obs.has_superstructure) return fallback_.estimate(in);
  PoseFitter fitter(obs, *in.vessel, params_);
  const int steps = std::max(4, int(std::lround(2 * kPi / params_.coarse_step_rad)));
  const double step = 2 * kPi / steps;
  std::vector<Candidate> grid{std::size_t(steps)};
  for (int i = 0; i < steps; ++i) {
    const double psi = -kPi + i * step;
    const auto [centre, cost] = fitter.fit(psi);
    grid[std::size_t(i)] = {psi, centre, cost};
  }
  // The cost is sharp near the camera, so refine several basins of the grid, not only
  // the lowest; the opposite heading of the best is always among them.
  std::vector<Candidate> seeds;
  for (int i = 0; i < steps; ++i) {
    const Candidate& c = grid[std::size_t(i)];
    if (c.cost <= grid[std::size_t((i + 1) % steps)].cost &&
        c.cost <= grid[std::size_t((i + steps - 1) % steps)].cost && std::isfinite(c.cost)) {
      seeds.push_back(c);
    }
  }
  if (seeds.empty()) return fallback_.estimate(in);
  std::sort(seeds.begin(), seeds.end(),
            [](const Candidate& a, const Candidate& b) { return a.cost < b.cost; });
  seeds.resize(std::min<std::size_t>(seeds.size(), std::size_t(params_.refined_basins)));
  const int opposite = (int(std::lround((seeds[0].psi + kPi) / step)) + steps / 2) % steps;
  seeds.push_back(grid[std::size_t(opposite)]);
  std::vector<Candidate> refined;
  for (const Candidate& c : seeds)
    refined.push_back(refine(fitter, c, 0.5 * step, params_.fine_step_rad));
  const Candidate best =
      *std::min_element(refined.begin(), refined.end(),
                        [](const Candidate& a, const Candidate& b) { return a.cost < b.cost; });
  // How much worse the best pose with bow and stern swapped is: the hull shape's certainty.
  double flipped_cost = kInfinity;
  for (const Candidate& c : refined) {
    if (std::abs(wrap_angle(c.psi - best.psi - kPi)) < kPi / 4)
      flipped_cost = std::min(flipped_cost, c.cost);
  }
  BearingEstimate out;
  out.valid = true;
  out.heading_rad = best.psi;
  out.centre_ne_m = in.camera_ne_m + best.centre;
  out.length_m = in.vessel->length_m;
  out.beam_m = in.vessel->beam_m;
  out.flip_margin = std::isfinite(flipped_cost) ? flipped_cost - best.cost : kInfinity;
  out.cost = best.cost;
  return out;
}

}  // namespace helmsman::perception
