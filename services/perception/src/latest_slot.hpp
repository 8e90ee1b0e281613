#pragma once
// A mailbox between the DDS thread and the perception worker with one slot per camera:
// in each the newest frame wins, so a worker slower than the cameras sees fresh frames and
// memory stays bounded (one pending frame per camera plus the one being processed). The
// cameras are served in the order their pending frames arrived, so none starves.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace helmsman::perception_service {

enum class PutResult {
  kStored,
  kReplaced,  // an untaken value of the same key was overwritten (a stale frame dropped)
  kRefused,   // closed, or a key beyond the first max_keys
};

template <class T>
class LatestSlot {
 public:
  explicit LatestSlot(std::size_t max_keys = 8) : max_keys_(max_keys) {}

  // Copies value into key's pending buffer (reusing its capacity).
  PutResult put(const std::string& key, const T& value) {
    PutResult result = PutResult::kStored;
    {
      std::lock_guard lock(mutex_);
      if (closed_) return PutResult::kRefused;
      std::size_t i = 0;
      while (i < slots_.size() && slots_[i].key != key) ++i;
      if (i == slots_.size()) {
        if (slots_.size() >= max_keys_) return PutResult::kRefused;
        slots_.push_back({key, T{}, false});
      }
      Slot& s = slots_[i];
      if (s.full) {
        result = PutResult::kReplaced;
      } else {
        order_.push_back(i);
      }
      s.value = value;
      s.full = true;
    }
    wake_.notify_one();
    return result;
  }

  // Waits for a value and swaps it into out (out's old buffers become that key's next
  // pending buffer). False once closed.
  bool take(T& out) {
    std::unique_lock lock(mutex_);
    wake_.wait(lock, [this] { return closed_ || !order_.empty(); });
    if (closed_) return false;
    Slot& s = slots_[order_.front()];
    order_.pop_front();
    std::swap(out, s.value);
    s.full = false;
    return true;
  }

  void close() {
    {
      std::lock_guard lock(mutex_);
      closed_ = true;
    }
    wake_.notify_all();
  }

 private:
  struct Slot {
    std::string key;
    T value;
    bool full = false;
  };
  std::size_t max_keys_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<Slot> slots_;
  std::deque<std::size_t> order_;  // slots with a pending value, oldest first
  bool closed_ = false;
};

}  // namespace helmsman::perception_service
