// index.html: one self-contained page (inline SVG, inline CSS, no scripts).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

#include "helmsman/report/report.hpp"
#include "helmsman/report/svg.hpp"
#include "obstacle_tracks.hpp"

namespace helmsman::report {
namespace {

using nlohmann::json;
using svg::escape;

constexpr const char* kCss =
    "body{font-family:sans-serif;margin:1.5em;max-width:1300px}"
    "table{border-collapse:collapse;margin:0.5em 0 1.5em}"
    "td,th{border:1px solid #ccc;padding:2px 8px;text-align:left;font-size:13px}"
    "tr.ok td{background:#c8efc8;font-weight:bold}tr.bad td{background:#f6c4c4;font-weight:bold}"
    ".banner{padding:0.5em 1em;font-size:18px;font-weight:bold;display:inline-block}"
    ".banner.ok{background:#c8efc8}.banner.bad{background:#f6c4c4}"
    "figure{margin:1em 0}figcaption{font-size:13px;color:#444}";

std::string value_text(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_null()) return "-";
  if (v.is_number_float()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v.get<double>());
    return buf;
  }
  return v.dump();
}

// Nested objects become dotted keys (planner.p99_ms); lists stay JSON.
void flatten(const json& j, const std::string& prefix,
             std::vector<std::pair<std::string, json>>& out) {
  for (const auto& [k, v] : j.items()) {
    const std::string key = prefix.empty() ? k : prefix + "." + k;
    if (v.is_object() && !v.empty()) {
      flatten(v, key, out);
    } else {
      out.emplace_back(key, v);
    }
  }
}

// The outcome first, in the paper's Table 2 order, then the rest alphabetically.
void order_kpis(std::vector<std::pair<std::string, json>>& rows) {
  static const std::vector<std::string> first{"success",
                                              "failure",
                                              "goal_reached",
                                              "collisions",
                                              "min_clearance_m",
                                              "safety_margin_m",
                                              "max_path_deviation_m",
                                              "mean_path_deviation_m",
                                              "steady_state_error_m",
                                              "heading_overshoot_pct",
                                              "arrival_time_s"};
  const auto rank = [&](const std::string& k) {
    const auto it = std::find(first.begin(), first.end(), k);
    return static_cast<std::size_t>(it - first.begin());
  };
  std::stable_sort(rows.begin(), rows.end(),
                   [&](const auto& a, const auto& b) { return rank(a.first) < rank(b.first); });
}

std::string table(const json& j, bool highlight_success) {
  std::vector<std::pair<std::string, json>> rows;
  flatten(j, "", rows);
  if (highlight_success) order_kpis(rows);
  std::string out = "<table>\n";
  for (const auto& [k, v] : rows) {
    std::string cls;
    if (highlight_success && k == "success" && v.is_boolean()) {
      cls = v.get<bool>() ? " class=\"ok\"" : " class=\"bad\"";
    }
    out += "<tr" + cls + "><td>" + escape(k) + "</td><td>" + escape(value_text(v)) + "</td></tr>\n";
  }
  return out + "</table>\n";
}

std::string banner(const RunFolder& f) {
  if (!f.kpis || !f.kpis->contains("success") || !(*f.kpis)["success"].is_boolean()) {
    return "<p class=\"banner\">outcome unknown (no kpis.json success)</p>\n";
  }
  const bool ok = (*f.kpis)["success"].get<bool>();
  std::string why;
  if (!ok && f.kpis->contains("failure") && (*f.kpis)["failure"].is_string()) {
    why = ": " + (*f.kpis)["failure"].get<std::string>();
  }
  return std::string("<p class=\"banner ") + (ok ? "ok\">SUCCESS" : "bad\">FAILED") + escape(why) +
         "</p>\n";
}

}  // namespace

std::string index_html(const RunFolder& f, const std::vector<NamedFigure>& figures,
                       const std::vector<std::string>& notes) {
  const std::string name = f.run.scenario.empty() ? "run" : f.run.scenario;
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
      escape("Helmsman run report: " + name) + "</title>\n<style>" + kCss +
      "</style>\n</head>\n<body>\n";
  out += "<h1>" + escape("Run report: " + name) + "</h1>\n" + banner(f);
  out += "<h2>KPIs</h2>\n";
  out += f.kpis ? table(*f.kpis, true) : "<p>no kpis.json</p>\n";
  out += "<h2>Run</h2>\n" + table(f.run.raw, false);
  if (!notes.empty()) {
    out += "<h2>Notes</h2>\n<ul>\n";
    for (const auto& n : notes) out += "<li>" + escape(n) + "</li>\n";
    out += "</ul>\n";
  }
  for (const auto& fig : figures) {
    out += "<h2>" + escape(fig.caption) + "</h2>\n<figure>\n" + fig.svg + "<figcaption><a href=\"" +
           escape(fig.file) + "\">" + escape(fig.file) + "</a></figcaption>\n</figure>\n";
  }
  return out + "</body>\n</html>\n";
}

ReportResult write_report(const RunFolder& f, const std::string& out_dir) {
  namespace fs = std::filesystem;
  ReportResult r;
  r.out_dir = out_dir;
  r.notes = f.notes;
  fs::create_directories(out_dir);
  const auto write = [&](const std::string& file, const std::string& text) {
    std::ofstream out(fs::path(out_dir) / file);
    out << text;
    out.close();
    if (!out) throw std::runtime_error("cannot write " + (fs::path(out_dir) / file).string());
    r.files.push_back(file);
  };
  std::vector<NamedFigure> figures{
      {"xy.svg", "Paths and obstacles (north up)", xy_figure(f)},
      {"time.svg", "Heading, speed, yaw rate, cross-track error", time_figure(f)},
      {"actuators.svg", "Actuator commands", actuator_figure(f)},
      {"tracks.svg", "Perception tracks against ground truth", tracks_figure(f)}};
  std::vector<NamedFigure> drawn;
  for (auto& fig : figures) {
    if (fig.svg.empty()) {
      r.notes.push_back(fig.file + " not drawn: no data for it");
      continue;
    }
    write(fig.file, fig.svg);
    drawn.push_back(std::move(fig));
  }
  const TruthTracks tracks(f.tracks);
  if (tracks.ids().size() > 12) {
    r.notes.push_back("tracks.svg shows the first 12 of " + std::to_string(tracks.ids().size()) +
                      " tracks");
  }
  write("index.html", index_html(f, drawn, r.notes));
  return r;
}

}  // namespace helmsman::report
