#include "fit_commands.hpp"

#include <chrono>
#include <fstream>
#include <sstream>

#include "helmsman/cli/cli.hpp"
#include "helmsman/runfolder/batch_writer.hpp"
#include "helmsman/runfolder/read.hpp"
#include "helmsman/vessel_fit/vessel_yaml.hpp"

namespace helmsman::simtool {
namespace {

// Bad input (exit 2), the message naming the run folder once.
cli::UsageError bad_run(const std::string& dir, const std::string& what) {
  return cli::UsageError(what.rfind(dir, 0) == 0 ? what : dir + ": " + what);
}

vessel_fit::ManoeuvreRecord read_record(const std::string& dir, const vessel::VesselParams& p,
                                        std::string& source) {
  try {
    const runfolder::RunFolder run = runfolder::load_run_folder(dir);
    source = run.run.source;
    return vessel_fit::record_from_run(run, p);
  } catch (const runfolder::RunFolderError& e) {
    throw bad_run(dir, e.what());
  } catch (const vessel_fit::FitInputError& e) {
    throw bad_run(dir, e.what());
  }
}

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes the fitted vessel file and reads it back with the simulator's loader.
void write_vessel(const FitRequest& q, const vessel_fit::FitResult& r) {
  std::ostringstream header;
  header << "Fitted by helmsman-simtool fit from the run " << q.run_dir
         << "\nstart model: " << q.vessel_path << "\nrms position error " << r.errors.rms_position_m
         << " m, rms heading error " << r.errors.rms_heading_rad << " rad";
  const std::string yaml =
      vessel_fit::fitted_vessel_yaml(file_text(q.vessel_path), r.fitted, header.str());
  std::ofstream out(q.out_path);
  out << yaml;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + q.out_path);
  vessel::load_vessel_params(q.out_path);
}

nlohmann::json values(const vessel_fit::FitResult& r, bool fitted) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& v : r.values) j[v.key] = fitted ? v.fitted : v.start;
  return j;
}

void report(const vessel_fit::FitResult& r, double seconds, std::ostream& text) {
  text << "fit: " << r.evaluations << " evaluations in " << seconds << " s, " << r.stop_reason
       << (r.converged ? "" : " (NOT converged)") << "; " << r.windows << " windows, " << r.samples
       << " samples\n";
  for (const auto& v : r.values) {
    text << "  " << v.key << ": " << v.start << " -> " << v.fitted << "\n";
  }
  for (const auto& k : r.held) text << "  " << k << ": held (thruster never ran)\n";
  text << "  rms position error " << r.start_errors.rms_position_m << " -> "
       << r.errors.rms_position_m << " m, rms heading error " << r.start_errors.rms_heading_rad
       << " -> " << r.errors.rms_heading_rad << " rad\n";
}

}  // namespace

nlohmann::json fit(const FitRequest& q, std::ostream& text) {
  const vessel::VesselParams start = vessel::load_vessel_params(q.vessel_path);
  std::string source;
  const vessel_fit::ManoeuvreRecord record = read_record(q.run_dir, start, source);
  text << "fit: " << record.poses.size() << " trace samples, " << record.commands.size()
       << " commands from " << q.run_dir << " (" << (source.empty() ? "unknown" : source)
       << " run), start model " << q.vessel_path << "\n";
  const auto t0 = std::chrono::steady_clock::now();  // a tool may read the clock
  const auto progress = [&](const vessel_fit::FitProgress& p) {
    text << "fit: " << p.evaluations << " evaluations, best cost " << p.best_cost << "\n";
  };
  vessel_fit::FitResult r;
  try {
    r = vessel_fit::fit_vessel(record, start, q.settings, progress);
  } catch (const vessel_fit::FitInputError& e) {
    throw bad_run(q.run_dir, e.what());
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  report(r, seconds, text);
  if (!q.out_path.empty()) {
    write_vessel(q, r);
    text << "fit: wrote " << q.out_path << "\n";
  }
  return {{"ok", r.converged},
          {"run_dir", q.run_dir},
          {"source", source},
          {"vessel", q.vessel_path},
          {"out", q.out_path.empty() ? nlohmann::json(nullptr) : nlohmann::json(q.out_path)},
          {"algorithm", "NLOPT_LN_BOBYQA"},
          {"fitted", values(r, true)},
          {"start", values(r, false)},
          {"held", r.held},
          {"rms_position_error_m", r.errors.rms_position_m},
          {"rms_heading_error_rad", r.errors.rms_heading_rad},
          {"rms_speed_error_mps", r.errors.rms_speed_mps},
          {"rms_yaw_rate_error_radps", r.errors.rms_yaw_rate_radps},
          {"cost", r.errors.cost},
          {"start_rms_position_error_m", r.start_errors.rms_position_m},
          {"start_rms_heading_error_rad", r.start_errors.rms_heading_rad},
          {"start_cost", r.start_errors.cost},
          {"evaluations", r.evaluations},
          {"improvements", r.improvements},
          {"stop_reason", r.stop_reason},
          {"converged", r.converged},
          {"windows", r.windows},
          {"samples", r.samples},
          {"window_s", q.settings.window_s},
          {"fit_time_s", seconds}};
}

nlohmann::json excite(const vessel::VesselParams& p, const vessel_fit::ExcitationSettings& s,
                      const std::string& run_dir, std::ostream& text) {
  const runfolder::RunFolder run = vessel_fit::excitation_run(p, s);
  const auto files = runfolder::write_run_folder(run, run_dir);
  text << "excite: " << run.trace.size() << " samples over " << s.duration_s << " s ("
       << (s.measured_state ? "sensor model" : "true state") << ") written to " << run_dir << "\n";
  return {{"ok", true},
          {"run_dir", run_dir},
          {"files", files},
          {"samples", run.trace.size()},
          {"duration_s", s.duration_s},
          {"measured_state", s.measured_state},
          {"seed", s.seed}};
}

}  // namespace helmsman::simtool
