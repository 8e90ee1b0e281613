#include "live_picture.hpp"

#include <algorithm>
#include <cmath>

namespace helmsman::bridge_service {

double OwnShip::speed() const { return std::hypot(u, v); }

LivePicture::LivePicture(std::size_t track_capacity, double track_spacing_m, double plot_window_s)
    : track_capacity_(std::max<std::size_t>(track_capacity, 2)),
      track_spacing_m_(track_spacing_m),
      plot_window_ns_(static_cast<std::int64_t>(plot_window_s * 1e9)) {}

void LivePicture::sample_plots(std::int64_t stamp_ns) {
  if (!own_) return;
  std::optional<double> xte;
  if (control_) xte = control_->cross_track_m;
  if (plots_.empty() || stamp_ns > plots_.back().stamp_ns) {
    plots_.push_back({stamp_ns, own_->pose.psi, own_->speed(), xte});
  }
  while (!plots_.empty() && plots_.front().stamp_ns < stamp_ns - plot_window_ns_) {
    plots_.pop_front();
  }
}

void LivePicture::set_own_ship(const OwnShip& own) {
  own_ = own;
  const geometry::Vec2 p = own.pose.position();
  // Spacing, not time, decides: a ship holding station does not flood the track.
  if (track_.empty() || geometry::norm(p - track_.back()) >= track_spacing_m_) {
    track_.push_back(p);
    if (track_.size() > track_capacity_) track_.pop_front();
  }
}

std::optional<geometry::Vec2> LivePicture::reference() const {
  if (!own_) return std::nullopt;
  return plan_position_at(plan_.points, own_->stamp_ns);
}

std::optional<geometry::Vec2> plan_position_at(const std::vector<PlanPoint>& plan,
                                               std::int64_t t_ns) {
  if (plan.empty()) return std::nullopt;
  if (t_ns <= plan.front().time_ns) return plan.front().position;
  if (t_ns >= plan.back().time_ns) return plan.back().position;
  const auto after =
      std::upper_bound(plan.begin(), plan.end(), t_ns,
                       [](std::int64_t t, const PlanPoint& p) { return t < p.time_ns; });
  const PlanPoint& b = *after;
  const PlanPoint& a = *(after - 1);
  const double span = static_cast<double>(b.time_ns - a.time_ns);
  const double f = span > 0 ? static_cast<double>(t_ns - a.time_ns) / span : 0.0;
  return a.position + f * (b.position - a.position);
}

}  // namespace helmsman::bridge_service
