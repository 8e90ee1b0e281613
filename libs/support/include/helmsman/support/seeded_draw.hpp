#pragma once
// Seeded random draws that are the same on every platform: mt19937_64 is specified bit for
// bit, the std:: distributions are not, so the mapping to reals and indices is our own.

#include <cstdint>
#include <random>

namespace helmsman::support {

class SeededDraw {
 public:
  explicit SeededDraw(std::uint64_t seed) : rng_(seed) {}
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng_() >> 11) * 0x1.0p-53;
  }
  std::size_t index(std::size_t n) { return static_cast<std::size_t>(rng_() % n); }
  int integer(int lo, int hi) {  // [lo, hi]
    return lo + static_cast<int>(index(static_cast<std::size_t>(hi - lo + 1)));
  }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }

 private:
  std::mt19937_64 rng_;
};

}  // namespace helmsman::support
