// libFuzzer target: the strict run-folder reader on any folder. The input is a folder packed
// as sections, each "@@ FILE" on a line of its own followed by the file's text (FILE one of
// the run folder's files); the sections are written into a scratch folder and read with
// load_run_folder. Whatever the input, the reader only throws RunFolderError, and what it
// returns holds no NaN or infinity where a number is required. Seeds: corpus/run_folder
// (a paper run over DDS cut to a few rows, and malformed variants).
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "helmsman/runfolder/columns.hpp"
#include "helmsman/runfolder/read.hpp"

namespace fs = std::filesystem;
namespace rf = helmsman::runfolder;

namespace {

void require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz property violated: %s\n", what);
  std::abort();
}

constexpr std::array<std::string_view, 7> kFiles{rf::kRunJson,    rf::kTraceCsv,
                                                 rf::kActuatorsCsv, rf::kPlansCsv,
                                                 rf::kObstaclesTruthCsv, rf::kTracksCsv,
                                                 rf::kKpisJson};

bool is_run_folder_file(std::string_view name) {
  for (auto f : kFiles) {
    if (f == name) return true;
  }
  return false;
}

// One scratch folder per fuzzing process, emptied per input.
const fs::path& scratch() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("run_folder_fuzz." + std::to_string(getpid()));
    fs::create_directories(d);
    return d;
  }();
  for (auto f : kFiles) fs::remove(dir / f);
  return dir;
}

void write_section(const fs::path& dir, std::string_view name, std::string_view body) {
  if (!is_run_folder_file(name)) return;
  std::ofstream(dir / std::string(name), std::ios::binary)
      .write(body.data(), static_cast<std::streamsize>(body.size()));
}

// Writes each "@@ FILE" section; text before the first section and unknown names are
// ignored, a repeated section overwrites (as stray files in a folder would be).
void unpack(std::string_view text, const fs::path& dir) {
  std::string_view name;
  std::size_t body = text.npos;  // start of the current section's text
  std::size_t line = 0;
  while (line < text.size()) {
    const std::size_t end = std::min(text.find('\n', line), text.size());
    if (text.substr(line, end - line).starts_with("@@ ")) {
      if (body != text.npos) write_section(dir, name, text.substr(body, line - body));
      name = text.substr(line + 3, end - line - 3);
      body = std::min(end + 1, text.size());
    }
    line = end + 1;
  }
  if (body != text.npos) write_section(dir, name, text.substr(body));
}

void check(const rf::RunFolder& r) {
  for (const auto& s : r.trace) {
    require(std::isfinite(s.t_s + s.x_m + s.y_m + s.psi_rad), "trace number not finite");
  }
  for (const auto& row : r.actuators.values) {
    require(row.size() == r.actuators.names.size(), "actuator row of the wrong width");
  }
  require(r.actuators.t_s.size() == r.actuators.values.size(), "actuator times and rows differ");
  for (const auto& p : r.plans) {
    for (const auto& q : p.points) require(std::isfinite(q.t_s + q.x_m + q.y_m), "plan point");
  }
  for (const auto* list : {&r.obstacles_truth, &r.tracks}) {
    for (const auto& o : *list) {
      require(std::isfinite(o.t_s + o.x_m + o.y_m + o.psi_rad + o.length_m + o.width_m),
              "obstacle number not finite");
    }
  }
  if (r.kpis) require(r.kpis->is_object(), "kpis.json not an object");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fs::path& dir = scratch();
  unpack({reinterpret_cast<const char*>(data), size}, dir);
  try {
    check(rf::load_run_folder(dir.string()));
  } catch (const rf::RunFolderError&) {
  }
  return 0;
}
