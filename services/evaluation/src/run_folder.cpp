#include "run_folder.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace helmsman::evaluation {
namespace {

std::runtime_error io_error(const std::string& what, const std::string& path) {
  return std::runtime_error(what + " " + path + ": " + std::strerror(errno));
}

// JSON has no NaN or infinity: unknown or unbounded values are null.
nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

}  // namespace

CsvFile::CsvFile(std::string path, const std::string& header) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw io_error("cannot create", path_);
  pending_ = header + "\n";
  flush();
}

CsvFile::~CsvFile() {
  try {
    flush();
  } catch (const std::exception&) {
    // Destructors must not throw; the periodic flush reports write errors.
  }
  if (fd_ >= 0) ::close(fd_);
}

void CsvFile::row(const std::vector<std::string>& fields) {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) pending_ += ',';
    pending_ += fields[i];
  }
  pending_ += '\n';
  ++rows_;
}

void CsvFile::flush() {
  std::size_t done = 0;
  while (done < pending_.size()) {
    const ssize_t n = ::write(fd_, pending_.data() + done, pending_.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      pending_.erase(0, done);
      throw io_error("cannot write", path_);
    }
    done += static_cast<std::size_t>(n);
  }
  pending_.clear();
}

std::string field(double v) {
  if (!std::isfinite(v)) return {};
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string field(const std::optional<double>& v) { return v ? field(*v) : std::string(); }

void write_json_file(const std::string& dir, const std::string& name, const nlohmann::json& j) {
  const std::string path = dir + "/" + name, tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out) throw io_error("cannot create", tmp);
    out << j.dump(2) << "\n";
    out.flush();
    if (!out) throw io_error("cannot write", tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw io_error("cannot rename to", path);
}

nlohmann::json kpis_json(const lockstep::ScenarioResult& r, const std::string& controller,
                         bool complete, const nlohmann::json& rejected) {
  const auto& k = r.kpis;
  nlohmann::json j{
      {"name", r.name},
      {"source", "dds"},
      {"complete", complete},
      {"controller", controller.empty() ? nlohmann::json(nullptr) : nlohmann::json(controller)},
      {"success", r.success},
      {"failure", r.failure},
      {"goal_reached", r.goal_reached},
      {"collisions", r.collisions},
      {"min_clearance_m", finite_or_null(r.min_clearance_m)},
      {"safety_margin_m", r.safety_margin_m},
      {"max_path_deviation_m", r.max_path_deviation_m},
      {"mean_path_deviation_m", k.mean_path_deviation_m},
      {"steady_state_error_m", k.steady_state_error_m},
      {"final_goal_error_m", finite_or_null(r.final_goal_error_m)},
      {"heading_overshoot_pct", k.heading_overshoot_pct},
      {"arrival_time_s",
       r.goal_reached ? nlohmann::json(r.arrival_time_s) : nlohmann::json(nullptr)},
      {"hold_steps", r.hold_steps},
      {"safe_outputs", nullptr},  // the controller's own count; not on any topic
      {"planner",
       {{"mode", r.planner.mode.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.planner.mode)},
        {"replans", r.planner.replans},
        {"holds", r.planner.holds},
        {"fallbacks", r.planner.fallbacks},
        {"p50_ms", r.planner.p50_ms},
        {"p99_ms", r.planner.p99_ms},
        {"max_ms", r.planner.max_ms}}},
      {"planner_p99_ms", r.planner.p99_ms},
      {"simulated_s", r.simulated_s},
      {"wall_s", r.wall_s},
      {"rejected_samples", rejected}};
  j["actuator_total_variation"] = nlohmann::json::object();
  j["actuator_dominant_frequency_hz"] = nlohmann::json::object();
  for (const auto& a : k.actuators) {
    j["actuator_total_variation"][a.name] = a.total_variation;
    j["actuator_dominant_frequency_hz"][a.name] = a.dominant_frequency_hz;
  }
  return j;
}

}  // namespace helmsman::evaluation
