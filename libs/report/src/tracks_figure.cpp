// Perception tracks against ground truth: per track its x and y over time next to the
// true obstacle it is nearest to on average, and the distance between the two.
#include <algorithm>
#include <cmath>
#include <limits>

#include "helmsman/report/report.hpp"
#include "helmsman/report/svg.hpp"
#include "obstacle_tracks.hpp"

namespace helmsman::report {
namespace {

constexpr std::size_t kMaxTracks = 12;  // more would make an unreadable page

double distance(const ObstacleSample& a, const ObstacleSample& b) {
  return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
}

// The true obstacle with the least mean distance over the track's samples.
std::string nearest_truth(const std::vector<ObstacleSample>& track, const TruthTracks& truth) {
  std::string best;
  double best_mean = std::numeric_limits<double>::infinity();
  for (const auto& id : truth.ids()) {
    double sum = 0.0;
    for (const auto& s : track) sum += distance(s, truth.at(id, s.t_s));
    const double mean = sum / static_cast<double>(track.size());
    if (mean < best_mean) best_mean = mean, best = id;
  }
  return best;
}

void track_panels(svg::Figure& fig, const std::string& id, const std::vector<ObstacleSample>& track,
                  const TruthTracks& truth) {
  const std::string match = nearest_truth(track, truth);
  std::vector<double> t, x, y, tx, ty, err;
  for (const auto& s : track) {
    const ObstacleSample g = truth.at(match, s.t_s);
    t.push_back(s.t_s);
    x.push_back(s.x_m), y.push_back(s.y_m);
    tx.push_back(g.x_m), ty.push_back(g.y_m);
    err.push_back(distance(s, g));
  }
  // Truth drawn over the track, dashed, so both stay visible where they agree.
  svg::Axes& px = fig.add_panel();
  px.title = "track " + id + " vs true " + match + ": x north";
  px.x_label = "t [s]";
  px.y_label = "x [m]";
  px.polyline(t, x, {"#1f77b4", "none", 1.8, 0.8, "", "track-x"}, "track");
  px.polyline(t, tx, {"#111", "none", 1.2, 1.0, "5 3", "truth-x"}, "truth");
  svg::Axes& py = fig.add_panel();
  py.title = "y east";
  py.x_label = "t [s]";
  py.y_label = "y [m]";
  py.polyline(t, y, {"#1f77b4", "none", 1.8, 0.8, "", "track-y"});
  py.polyline(t, ty, {"#111", "none", 1.2, 1.0, "5 3", "truth-y"});
  svg::Axes& e = fig.add_panel();
  e.title = "position error";
  e.x_label = "t [s]";
  e.y_label = "[m]";
  e.polyline(t, err, {"#d62728", "none", 1.5, 1.0, "", "track-error"});
}

}  // namespace

std::string tracks_figure(const RunFolder& f) {
  if (f.tracks.empty() || f.obstacles_truth.empty()) return "";
  const TruthTracks tracks(f.tracks), truth(f.obstacles_truth);
  svg::Figure fig("Perception tracks against ground truth", 3, 440, 220);
  std::size_t drawn = 0;
  for (const auto& id : tracks.ids()) {
    if (drawn++ == kMaxTracks) break;
    track_panels(fig, id, tracks.by_id.at(id), truth);
  }
  return fig.render();
}

}  // namespace helmsman::report
