#include "helmsman/perception/tracker.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "helmsman/perception/assignment.hpp"

namespace helmsman::perception {
namespace {

constexpr double kPi = std::numbers::pi;

// An oriented rectangle on the water: centre, heading (along its length) and half sizes.
struct Footprint {
  Eigen::Vector2d centre;
  double heading_rad, half_length_m, half_beam_m;
};

// Half its extent along the unit vector u.
double reach_along(const Footprint& f, const Eigen::Vector2d& u) {
  const Eigen::Vector2d along(std::cos(f.heading_rad), std::sin(f.heading_rad));
  const Eigen::Vector2d across(-along.y(), along.x());
  return f.half_length_m * std::abs(u.dot(along)) + f.half_beam_m * std::abs(u.dot(across));
}

// Separating-axis test: two rectangles overlap unless one of their four edge normals
// separates them.
bool overlap(const Footprint& a, const Footprint& b) {
  const Eigen::Vector2d d = b.centre - a.centre;
  for (const Footprint* f : {&a, &b}) {
    const Eigen::Vector2d along(std::cos(f->heading_rad), std::sin(f->heading_rad));
    for (const Eigen::Vector2d& u : {along, Eigen::Vector2d(-along.y(), along.x())}) {
      if (std::abs(u.dot(d)) > reach_along(a, u) + reach_along(b, u)) return false;
    }
  }
  return true;
}

Eigen::Matrix<double, 2, 4> measurement_matrix() {
  Eigen::Matrix<double, 2, 4> h = Eigen::Matrix<double, 2, 4>::Zero();
  h(0, 0) = h(1, 1) = 1.0;
  return h;
}

// The measured heading, or its opposite when the track's course says the hull shape
// got bow and stern the wrong way round.
double resolve_bow(const Track& t, const TrackMeasurement& m, const TrackerParams& p) {
  const double speed = t.state.tail<2>().norm();
  if (t.confirmed && speed > p.min_speed_for_course_m_s && m.flip_margin < p.sure_flip_margin) {
    const double course = std::atan2(t.state(3), t.state(2));
    if (std::abs(wrap_angle(m.heading_rad - course)) > kPi / 2)
      return wrap_angle(m.heading_rad + kPi);
    return m.heading_rad;
  }
  if (t.hits > 0 && m.flip_margin < p.sure_flip_margin &&
      std::abs(wrap_angle(m.heading_rad - t.heading_rad)) > kPi / 2) {
    return wrap_angle(m.heading_rad + kPi);  // keep the track's own bow
  }
  return m.heading_rad;
}

}  // namespace

MultiObjectTracker::MultiObjectTracker(TrackerParams params) : params_(params) {}

void MultiObjectTracker::reset() {
  tracks_.clear();
  started_ = false;
}

std::vector<Track> MultiObjectTracker::confirmed_tracks() const {
  std::vector<Track> out;
  std::copy_if(tracks_.begin(), tracks_.end(), std::back_inserter(out),
               [](const Track& t) { return t.confirmed; });
  return out;
}

void MultiObjectTracker::predict(Track& t, double dt) const {
  Eigen::Matrix4d f = Eigen::Matrix4d::Identity();
  f(0, 2) = f(1, 3) = dt;
  // Discrete white-noise acceleration, per axis [dt^4/4, dt^3/2; dt^3/2, dt^2] q.
  const double q = params_.accel_sigma_m_s2 * params_.accel_sigma_m_s2;
  Eigen::Matrix4d qm = Eigen::Matrix4d::Zero();
  for (int axis = 0; axis < 2; ++axis) {
    qm(axis, axis) = q * dt * dt * dt * dt / 4;
    qm(axis, axis + 2) = qm(axis + 2, axis) = q * dt * dt * dt / 2;
    qm(axis + 2, axis + 2) = q * dt * dt;
  }
  t.state = f * t.state;
  t.covariance = f * t.covariance * f.transpose() + qm;
}

double MultiObjectTracker::gate_distance(const Track& t, const TrackMeasurement& m) const {
  const auto h = measurement_matrix();
  const Eigen::Matrix2d s = h * t.covariance * h.transpose() + m.covariance_m2;
  const Eigen::Vector2d innovation = m.position_ne_m - h * t.state;
  return innovation.dot(s.ldlt().solve(innovation));
}

void MultiObjectTracker::correct(Track& t, const TrackMeasurement& m, std::int64_t stamp_ns) const {
  // A cut-off view of an established moored vessel (passing alongside it) says it is still
  // there, but its centre and heading are biased towards the visible part: keep the pose.
  const bool slow = t.state.tail<2>().norm() < params_.min_speed_for_course_m_s;
  if (m.truncated && t.confirmed && slow && t.hits >= params_.established_hits) {
    ++t.hits;
    t.misses = 0;
    t.last_update_ns = t.accountable_ns = stamp_ns;
    return;
  }
  const auto h = measurement_matrix();
  const Eigen::Matrix2d s = h * t.covariance * h.transpose() + m.covariance_m2;
  const Eigen::Matrix<double, 4, 2> gain = t.covariance * h.transpose() * s.inverse();
  t.state += gain * (m.position_ne_m - h * t.state);
  // Joseph form keeps the covariance symmetric and positive.
  const Eigen::Matrix4d ikh = Eigen::Matrix4d::Identity() - gain * h;
  t.covariance = ikh * t.covariance * ikh.transpose() + gain * m.covariance_m2 * gain.transpose();
  const double heading = resolve_bow(t, m, params_);
  t.heading_rad =
      wrap_angle(t.heading_rad + params_.heading_gain * wrap_angle(heading - t.heading_rad));
  const double g = params_.size_gain;
  auto blend = [&](double track, double measured) {
    const double change = measured - track;
    return track + g * (m.truncated ? std::max(0.0, change) : change);
  };
  t.length_m = blend(t.length_m, m.length_m);
  t.beam_m = blend(t.beam_m, m.beam_m);
  t.height_m += g * (m.height_m - t.height_m);
  ++t.class_votes[std::size_t(m.vessel_class)];
  t.vessel_class = VesselClass(std::max_element(t.class_votes.begin(), t.class_votes.end()) -
                               t.class_votes.begin());
  ++t.hits;
  t.misses = 0;
  t.last_update_ns = stamp_ns;
  t.accountable_ns = stamp_ns;
  if (t.hits >= params_.confirm_hits) t.confirmed = true;
}

Track MultiObjectTracker::start_track(const TrackMeasurement& m, std::int64_t stamp_ns) {
  Track t;
  t.id = next_id_++;
  t.state << m.position_ne_m, 0.0, 0.0;
  t.covariance.setZero();
  t.covariance.topLeftCorner<2, 2>() = m.covariance_m2;
  const double v2 = params_.initial_speed_sigma_m_s * params_.initial_speed_sigma_m_s;
  t.covariance(2, 2) = t.covariance(3, 3) = v2;
  t.heading_rad = m.heading_rad;
  t.length_m = m.length_m;
  t.beam_m = m.beam_m;
  t.height_m = m.height_m;
  t.vessel_class = m.vessel_class;
  ++t.class_votes[std::size_t(m.vessel_class)];
  t.hits = 1;
  t.last_update_ns = stamp_ns;
  t.accountable_ns = stamp_ns;
  t.confirmed = params_.confirm_hits <= 1;
  return t;
}

// Footprint overlap, not only the centre: a second estimate of a moored vessel with a wrong
// heading (seen at an angle, partly) has its centre off the hull yet lies across it; as a
// track it blocked the paper's goal for a whole mission (held out of view for minutes).
bool MultiObjectTracker::inside_known_vessel(const TrackMeasurement& m) const {
  const Footprint seen{m.position_ne_m, m.heading_rad, 0.5 * m.length_m, 0.5 * m.beam_m};
  const double pad = params_.fragment_pad_m;
  for (const Track& t : tracks_) {
    if (!t.confirmed || t.hits < params_.established_hits) continue;
    const Footprint known{t.state.head<2>(), t.heading_rad, 0.5 * t.length_m + pad,
                          0.5 * t.beam_m + pad};
    if (overlap(seen, known)) return true;
  }
  return false;
}

void MultiObjectTracker::update(std::int64_t stamp_ns, const std::vector<TrackMeasurement>& ms,
                                const Observable& observable) {
  const double dt =
      started_ ? std::max<double>(0.0, double(stamp_ns - last_stamp_ns_) * 1e-9) : 0.0;
  if (!started_ || stamp_ns > last_stamp_ns_) last_stamp_ns_ = stamp_ns;
  started_ = true;
  for (Track& t : tracks_) {
    const bool slow = t.state.tail<2>().norm() < params_.min_speed_for_course_m_s;
    // Only established tracks: a fragment confirmed from a few hits is not remembered.
    const bool established = t.confirmed && t.hits >= params_.established_hits;
    const bool out_of_view = observable && !observable(t.state.head<2>());
    t.unobservable = established && slow && out_of_view;
    if (t.unobservable) {
      t.accountable_ns = stamp_ns;  // held: a moored vessel stays where it was seen
    } else {
      predict(t, dt);
      // A vessel under way that left the view (passing abeam or astern, where no camera
      // looks) coasts on its velocity, its covariance growing, until max_unseen_moving_coast_s.
      if (established && out_of_view) t.accountable_ns = stamp_ns;
    }
  }
  Eigen::MatrixXd cost(Eigen::Index(tracks_.size()), Eigen::Index(ms.size()));
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    for (std::size_t j = 0; j < ms.size(); ++j) {
      cost(Eigen::Index(i), Eigen::Index(j)) = gate_distance(tracks_[i], ms[j]);
    }
  }
  const std::vector<int> assigned = solve_assignment(cost, params_.gate_chi2);
  std::vector<char> used(ms.size(), 0);
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    const int j = assigned[i];
    if (j >= 0) {
      correct(tracks_[i], ms[std::size_t(j)], stamp_ns);
      used[std::size_t(j)] = 1;
    } else if (!tracks_[i].unobservable &&
               (!observable || observable(tracks_[i].state.head<2>()))) {
      // A miss only where this frame could have seen it: with several cameras a vessel in
      // one view is not missed by the others.
      ++tracks_[i].misses;
    }
  }
  std::erase_if(tracks_, [&](const Track& t) {
    if (!t.confirmed) {
      return t.misses > params_.max_tentative_misses ||
             double(stamp_ns - t.last_update_ns) * 1e-9 > params_.max_coast_s;
    }
    const double unseen_s = double(stamp_ns - t.last_update_ns) * 1e-9;
    if (unseen_s > params_.max_unseen_coast_s) return true;
    const bool moving = t.state.tail<2>().norm() >= params_.min_speed_for_course_m_s;
    if (moving && unseen_s > params_.max_unseen_moving_coast_s) return true;
    return double(stamp_ns - t.accountable_ns) * 1e-9 > params_.max_coast_s;
  });
  for (std::size_t j = 0; j < ms.size(); ++j) {
    if (!used[j] && !inside_known_vessel(ms[j])) tracks_.push_back(start_track(ms[j], stamp_ns));
  }
}

}  // namespace helmsman::perception
