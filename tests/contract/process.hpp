#pragma once
// A child process for tests (libs/support ChildProcess), stopped with SIGTERM at destruction.
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "helmsman/support/child_process.hpp"

namespace helmsman::test {

class ChildProcess : public support::ChildProcess {
 public:
  // stderr_path: where the child's stderr goes (empty: inherited).
  explicit ChildProcess(std::vector<std::string> argv, const std::string& stderr_path = "")
      : support::ChildProcess(std::move(argv), support::SpawnOptions{"", "", stderr_path}) {}
};

// One of 90 slots, held for the life of the test process by an exclusive lock on a file in
// the temporary directory (the kernel drops it at exit, also after a crash): concurrent
// test processes never share a slot. A slot derived from the pid alone collided (two
// concurrent tests on one domain heard each other's simulators).
inline int test_domain_slot() {
  constexpr int kSlots = 90;
  static const int slot = [] {
    const int first = static_cast<int>(getpid() % kSlots);
    const std::filesystem::path dir = std::filesystem::temp_directory_path();
    for (int k = 0; k < kSlots; ++k) {
      const int s = (first + k) % kSlots;
      const std::string path = (dir / ("helmsman-test-domain-" + std::to_string(s))).string();
      const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
      if (fd < 0) continue;
      if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return s;  // fd stays open: the lock is held
      ::close(fd);
    }
    return first;  // every slot taken: share one rather than fail
  }();
  return slot;
}

// A DDS domain id for this test process (20..199), so concurrent tests do not hear each
// other; shell tests use 200 and above (tests/integration).
inline int test_domain(int offset) { return 20 + test_domain_slot() * 2 + offset; }

}  // namespace helmsman::test
