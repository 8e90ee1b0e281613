#include "helmsman/node/service.hpp"

namespace helmsman::node {

void Diagnostics::report(const std::string& name, Level level, std::string message) {
  std::lock_guard lock(mutex_);
  auto& e = entries_[name];
  e.level = level;
  e.message = std::move(message);
  ++e.count;
}

std::map<std::string, Diagnostics::Entry> Diagnostics::snapshot() const {
  std::lock_guard lock(mutex_);
  return entries_;
}

std::uint64_t Diagnostics::count(const std::string& name) const {
  std::lock_guard lock(mutex_);
  auto it = entries_.find(name);
  return it == entries_.end() ? 0 : it->second.count;
}

}  // namespace helmsman::node
