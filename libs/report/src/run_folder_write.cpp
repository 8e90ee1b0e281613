// Writer of the run folder (docs/run-folder.md): what the reader reads back.
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "helmsman/report/run_folder.hpp"

namespace helmsman::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// 9 significant digits: sub-millimetre over kilometres, short lines.
std::string num(double v) {
  if (!std::isfinite(v)) return "";  // unknown
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 9);
  return std::string(buf, r.ptr);
}

std::string num(const std::optional<double>& v) { return v ? num(*v) : ""; }

class CsvOut {
 public:
  CsvOut(const fs::path& path, const std::string& header) : path_(path), out_(path) {
    if (!out_) throw std::runtime_error("cannot write " + path.string());
    out_ << header << '\n';
  }
  template <typename... Fields>
  void row(const Fields&... fields) {
    bool first = true;
    ((out_ << (first ? "" : ",") << fields, first = false), ...);
    out_ << '\n';
  }
  void close() {
    out_.close();
    if (!out_) throw std::runtime_error("error writing " + path_.string());
  }

 private:
  fs::path path_;
  std::ofstream out_;
};

json optional_json(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? json(*v) : json(nullptr);
}

json run_json(const RunInfo& r) {
  json j = r.raw.is_object() ? r.raw : json::object();
  j["format"] = kFormat;
  j["source"] = r.source;
  j["scenario"] = r.scenario;
  j["scenario_file"] = r.scenario_file;
  j["controller"] = r.controller;
  j["planner_mode"] = r.planner_mode;
  j["safety_margin_m"] = optional_json(r.safety_margin_m);
  j["start"] = {{"x_m", optional_json(r.start_x_m)},
                {"y_m", optional_json(r.start_y_m)},
                {"psi_rad", optional_json(r.start_psi_rad)}};
  j["goal"] = {{"x_m", optional_json(r.goal_x_m)}, {"y_m", optional_json(r.goal_y_m)}};
  j["vessel_length_m"] = optional_json(r.vessel_length_m);
  j["vessel_beam_m"] = optional_json(r.vessel_beam_m);
  j["actuators"] = r.actuators;
  j["started_utc"] = r.started_utc;
  return j;
}

void write_json(const fs::path& path, const json& j) {
  std::ofstream out(path);
  out << j.dump(2) << '\n';
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

void write_trace(const fs::path& p, const std::vector<TraceSample>& trace) {
  CsvOut out(p,
             "t_s,x_m,y_m,psi_rad,u_mps,v_mps,r_radps,ref_x_m,ref_y_m,cross_track_m,"
             "heading_ref_rad,mode");
  for (const auto& s : trace) {
    out.row(num(s.t_s), num(s.x_m), num(s.y_m), num(s.psi_rad), num(s.u_mps), num(s.v_mps),
            num(s.r_radps), num(s.ref_x_m), num(s.ref_y_m), num(s.cross_track_m),
            num(s.heading_ref_rad), s.mode);
  }
  out.close();
}

void write_actuators(const fs::path& p, const ActuatorLog& a) {
  std::string header = "t_s";
  for (const auto& n : a.names) header += "," + n;
  CsvOut out(p, header);
  for (std::size_t i = 0; i < a.t_s.size(); ++i) {
    std::string line = num(a.t_s[i]);
    for (const auto& v : a.values.at(i)) line += "," + num(v);
    out.row(line);
  }
  out.close();
}

void write_plans(const fs::path& p, const std::vector<PlanRecord>& plans) {
  CsvOut out(p, "plan,t_issued_s,status,k,t_s,x_m,y_m");
  for (const auto& plan : plans) {
    for (const auto& q : plan.points) {
      out.row(plan.plan, num(plan.t_issued_s), plan.status, q.k, num(q.t_s), num(q.x_m),
              num(q.y_m));
    }
  }
  out.close();
}

void write_obstacles(const fs::path& p, const std::vector<ObstacleSample>& obstacles) {
  CsvOut out(p, "t_s,id,x_m,y_m,psi_rad,length_m,width_m,vx_mps,vy_mps");
  for (const auto& o : obstacles) {
    out.row(num(o.t_s), o.id, num(o.x_m), num(o.y_m), num(o.psi_rad), num(o.length_m),
            num(o.width_m), num(o.vx_mps), num(o.vy_mps));
  }
  out.close();
}

}  // namespace

std::vector<std::string> write_run_folder(const RunFolder& f, const std::string& dir_name) {
  const fs::path dir(dir_name);
  fs::create_directories(dir);
  std::vector<std::string> written{"run.json"};
  write_json(dir / "run.json", run_json(f.run));
  const auto part = [&](const std::string& key, const std::string& file, auto&& write) {
    if (!f.has(key)) return;
    write(dir / file);
    written.push_back(file);
  };
  part("trace", "trace.csv", [&](const fs::path& p) { write_trace(p, f.trace); });
  part("actuators", "actuators.csv", [&](const fs::path& p) { write_actuators(p, f.actuators); });
  part("plans", "plans.csv", [&](const fs::path& p) { write_plans(p, f.plans); });
  part("obstacles_truth", "obstacles_truth.csv",
       [&](const fs::path& p) { write_obstacles(p, f.obstacles_truth); });
  part("tracks", "tracks.csv", [&](const fs::path& p) { write_obstacles(p, f.tracks); });
  if (f.kpis) {
    write_json(dir / "kpis.json", *f.kpis);
    written.push_back("kpis.json");
  }
  return written;
}

}  // namespace helmsman::report
