// libFuzzer target: the scenario loader on any file. The input is the scenario file (an
// in-memory file, /proc/self/fd/N); relative vessel and class files resolve to the shipped
// configuration. Whatever the input, load() only throws ConfigError, and a scenario it
// returns is usable: finite start and goal outside every obstacle's margin, positive speed
// and duration, finite obstacle outlines. Seeds: corpus/scenario (shipped scenarios).
#include <sys/mman.h>
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "helmsman/config/reader.hpp"
#include "helmsman/scenario/scenario.hpp"

namespace scenario = helmsman::scenario;

namespace {

void require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz property violated: %s\n", what);
  std::abort();
}

// One in-memory file for the whole run, rewritten per input.
int scenario_fd() {
  static const int fd = memfd_create("scenario.yaml", 0);
  require(fd >= 0, "memfd_create failed");
  return fd;
}

void write_file(int fd, const std::uint8_t* data, std::size_t size) {
  require(ftruncate(fd, 0) == 0 && lseek(fd, 0, SEEK_SET) == 0, "cannot reset the memfd");
  for (std::size_t done = 0; done < size;) {
    const ssize_t n = write(fd, data + done, size - done);
    require(n > 0, "cannot write the memfd");
    done += static_cast<std::size_t>(n);
  }
}

void check(const scenario::Scenario& s) {
  require(std::isfinite(s.start.x + s.start.y + s.start.psi), "start not finite");
  require(std::isfinite(s.goal.x + s.goal.y), "goal not finite");
  require(s.nominal_speed_mps > 0.0, "speed not positive");
  require(s.duration_s > 0.0, "duration not positive");
  require(s.safety_margin_m >= 0.0, "negative margin");
  for (const auto& o : s.obstacles) {
    for (const auto& v : o.vertices) require(std::isfinite(v.x + v.y), "obstacle not finite");
  }
  require(scenario::margin_violations(s.start.position(), s.safety_margin_m, s.obstacles)
              .empty(),
          "start inside an obstacle's margin");
  require(scenario::margin_violations(s.goal, s.safety_margin_m, s.obstacles).empty(),
          "goal inside an obstacle's margin");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const int fd = scenario_fd();
  write_file(fd, data, size);
  try {
    check(scenario::load("/proc/self/fd/" + std::to_string(fd)));
  } catch (const helmsman::config::ConfigError&) {
  }
  return 0;
}
