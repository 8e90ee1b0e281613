#include "obstacle_tracks.hpp"

#include <algorithm>
#include <cmath>

namespace helmsman::report {
namespace {

double lerp(double a, double b, double w) { return a + w * (b - a); }

// Headings interpolate the short way round.
double lerp_angle(double a, double b, double w) {
  return a + w * std::remainder(b - a, 2.0 * M_PI);
}

}  // namespace

TruthTracks::TruthTracks(const std::vector<ObstacleSample>& samples) {
  for (const auto& s : samples) {
    auto [it, fresh] = by_id.try_emplace(s.id);
    if (fresh) order_.push_back(s.id);
    it->second.push_back(s);
  }
  for (auto& [id, v] : by_id) {
    std::stable_sort(v.begin(), v.end(), [](const ObstacleSample& a, const ObstacleSample& b) {
      return a.t_s < b.t_s;
    });
  }
}

ObstacleSample TruthTracks::at(const std::string& id, double t_s) const {
  const auto& v = by_id.at(id);
  if (t_s <= v.front().t_s) return v.front();
  if (t_s >= v.back().t_s) return v.back();
  const auto hi = std::upper_bound(v.begin(), v.end(), t_s,
                                   [](double t, const ObstacleSample& s) { return t < s.t_s; });
  const ObstacleSample& b = *hi;
  const ObstacleSample& a = *(hi - 1);
  const double w = b.t_s > a.t_s ? (t_s - a.t_s) / (b.t_s - a.t_s) : 0.0;
  ObstacleSample out = a;
  out.t_s = t_s;
  out.x_m = lerp(a.x_m, b.x_m, w);
  out.y_m = lerp(a.y_m, b.y_m, w);
  out.psi_rad = lerp_angle(a.psi_rad, b.psi_rad, w);
  return out;
}

bool TruthTracks::is_moving(const std::string& id) const {
  const auto& v = by_id.at(id);
  return std::any_of(v.begin(), v.end(), [&](const ObstacleSample& s) {
    return std::hypot(s.x_m - v.front().x_m, s.y_m - v.front().y_m) > 1e-6;
  });
}

bool TruthTracks::any_moving() const {
  return std::any_of(by_id.begin(), by_id.end(),
                     [&](const auto& kv) { return is_moving(kv.first); });
}

}  // namespace helmsman::report
