#include "stack.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <thread>

namespace helmsman::pipebench {
namespace {

namespace fs = std::filesystem;

pid_t spawn(const ServiceSpec& s, const fs::path& root, const fs::path& log) {
  std::vector<std::string> argv_s{s.binary.string()};
  argv_s.insert(argv_s.end(), s.args.begin(), s.args.end());
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed for " + s.name);
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      close(fd);
    }
    if (chdir(root.c_str()) != 0) _exit(127);
    std::vector<char*> argv;
    for (auto& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

}  // namespace

Stack::Stack(const std::vector<ServiceSpec>& services, const fs::path& root,
             const fs::path& log_dir) {
  for (const auto& s : services) {
    children_.push_back({s.name, spawn(s, root, log_dir / (s.name + ".log"))});
  }
}

Stack::~Stack() { stop(); }

std::string Stack::exited() const {
  for (const auto& c : children_) {
    if (c.pid > 0 && waitpid(c.pid, nullptr, WNOHANG) == c.pid) return c.name;
  }
  return "";
}

void Stack::stop() {
  for (const auto& c : children_) {
    if (c.pid > 0) kill(c.pid, SIGTERM);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  for (auto& c : children_) {
    while (c.pid > 0 && waitpid(c.pid, nullptr, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > deadline) {
        kill(c.pid, SIGKILL);
        waitpid(c.pid, nullptr, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    c.pid = -1;
  }
}

fs::path find_binary(const fs::path& build_dir, const std::string& name) {
  for (const char* sub : {"services", "tools"}) {
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(build_dir / sub, ec);
         it != fs::recursive_directory_iterator(); it.increment(ec)) {
      if (ec) break;
      if (it->is_regular_file() && it->path().filename() == name &&
          access(it->path().c_str(), X_OK) == 0) {
        return it->path();
      }
    }
  }
  return {};
}

}  // namespace helmsman::pipebench
