// Time plots (the paper's Figs. 12, 13): heading, speed, yaw rate, cross-track error, and
// one panel per actuator command.
#include <algorithm>
#include <cmath>

#include "helmsman/report/report.hpp"
#include "helmsman/report/svg.hpp"

namespace helmsman::report {
namespace {

using svg::Style;

constexpr double kDeg = 180.0 / M_PI;

double value_or_nan(const std::optional<double>& v) { return v ? *v : NAN; }

// Heading in degrees without the jumps at +-180.
std::vector<double> unwrapped_deg(const std::vector<TraceSample>& trace) {
  std::vector<double> out;
  for (const auto& s : trace) {
    const double d = s.psi_rad * kDeg;
    out.push_back(out.empty() ? d : out.back() + std::remainder(d - out.back(), 360.0));
  }
  return out;
}

// The reference heading on the same turn count as the heading at that time.
std::vector<double> reference_deg(const std::vector<TraceSample>& trace,
                                  const std::vector<double>& heading_deg) {
  std::vector<double> out;
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const double ref = value_or_nan(trace[i].heading_ref_rad) * kDeg;
    out.push_back(heading_deg[i] + std::remainder(ref - heading_deg[i], 360.0));
  }
  return out;
}

void heading_panel(svg::Axes& ax, const std::vector<TraceSample>& tr,
                   const std::vector<double>& t) {
  ax.title = "Heading";
  ax.x_label = "t [s]";
  ax.y_label = "psi [deg]";
  const auto psi = unwrapped_deg(tr);
  ax.polyline(t, reference_deg(tr, psi), {"#222", "none", 1.2, 1.0, "5 3", "heading-ref"},
              "heading reference");
  ax.polyline(t, psi, {"#d62728", "none", 1.5, 1.0, "", "heading"}, "heading");
}

void speed_panel(svg::Axes& ax, const std::vector<TraceSample>& tr, const std::vector<double>& t) {
  ax.title = "Speed (body frame)";
  ax.x_label = "t [s]";
  ax.y_label = "[m/s]";
  std::vector<double> u, v, sog;
  for (const auto& s : tr) {
    u.push_back(value_or_nan(s.u_mps));
    v.push_back(value_or_nan(s.v_mps));
    sog.push_back(std::hypot(u.back(), v.back()));
  }
  ax.polyline(t, sog, {"#444", "none", 1.0, 1.0, "4 3", "speed"}, "|V| = hypot(u, v)");
  ax.polyline(t, u, {"#1f77b4", "none", 1.5, 1.0, "", "surge"}, "u surge");
  ax.polyline(t, v, {"#2ca02c", "none", 1.5, 1.0, "", "sway"}, "v sway");
}

void series_panel(svg::Axes& ax, const std::vector<double>& t, std::vector<double> y,
                  const std::string& title, const std::string& unit, const std::string& cls) {
  ax.title = title;
  ax.x_label = "t [s]";
  ax.y_label = unit;
  const bool known = std::any_of(y.begin(), y.end(), [](double v) { return std::isfinite(v); });
  if (!known) ax.note("no values recorded");
  ax.polyline(t, std::move(y), {"#1f77b4", "none", 1.4, 1.0, "", cls});
}

// The unit from the name's suffix (port_speed_rps -> rev/s).
std::string unit_of(const std::string& name) {
  for (const auto& [suffix, unit] : {std::pair{"_rps", "[rev/s]"},
                                     {"_rad", "[rad]"},
                                     {"_pwm", "[-1..1]"},
                                     {"_n", "[N]"},
                                     {"_deg", "[deg]"}}) {
    const std::string s = suffix;
    if (name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0) {
      return unit;
    }
  }
  return "";
}

// Spans of every mode but tracking, shaded behind the curves (why the cross-track error
// has gaps, why the heading reference jumps).
void mode_bands(svg::Axes& ax, const std::vector<TraceSample>& tr) {
  static const std::vector<std::string> colours{"#fde0c5", "#d9e8f5", "#e5d8ef", "#e0e0e0"};
  std::vector<std::string> seen;
  std::size_t begin = 0;
  for (std::size_t i = 1; i <= tr.size(); ++i) {
    if (i < tr.size() && tr[i].mode == tr[begin].mode) continue;
    const std::string& mode = tr[begin].mode;
    if (!mode.empty() && mode != "tracking") {
      auto it = std::find(seen.begin(), seen.end(), mode);
      if (it == seen.end()) it = seen.insert(seen.end(), mode);
      const std::string& c = colours[static_cast<std::size_t>(it - seen.begin()) % colours.size()];
      const double end = i < tr.size() ? tr[i].t_s : tr.back().t_s;
      ax.band(tr[begin].t_s, end, {"none", c, 0.0, 1.0, "", "mode-band"}, mode);
    }
    begin = i;
  }
}

}  // namespace

std::string time_figure(const RunFolder& f) {
  if (f.trace.empty()) return "";
  const auto& tr = f.trace;
  std::vector<double> t, r, xte;
  for (const auto& s : tr) {
    t.push_back(s.t_s);
    r.push_back(value_or_nan(s.r_radps) * kDeg);
    xte.push_back(value_or_nan(s.cross_track_m));
  }
  svg::Figure fig("Vessel state against time", 1, 1000, 230);
  heading_panel(fig.add_panel(), tr, t);
  speed_panel(fig.add_panel(), tr, t);
  series_panel(fig.add_panel(), t, r, "Yaw rate", "r [deg/s]", "yaw-rate");
  svg::Axes& xt = fig.add_panel();
  mode_bands(xt, tr);
  series_panel(xt, t, xte, "Cross-track error (gaps: not tracking)", "[m]", "cross-track");
  return fig.render();
}

std::string actuator_figure(const RunFolder& f) {
  const ActuatorLog& a = f.actuators;
  if (a.names.empty() || a.t_s.empty()) return "";
  svg::Figure fig("Actuator commands", 1, 1000, 170);
  for (std::size_t k = 0; k < a.names.size(); ++k) {
    std::vector<double> y;
    for (const auto& row : a.values) y.push_back(value_or_nan(row[k]));
    series_panel(fig.add_panel(), a.t_s, std::move(y), a.names[k], unit_of(a.names[k]), "actuator");
  }
  return fig.render();
}

}  // namespace helmsman::report
