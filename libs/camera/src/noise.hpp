#pragma once
// Cheap, deterministic per-pixel noise. A counter-based generator (SplitMix64 of
// frame key + pixel index) gives every pixel its own 64 random bits, so a frame's noise
// depends only on the seed, the stamp and the pixel, never on drawing order. Gaussian
// samples come from quantile tables instead of Box-Muller.

#include <array>
#include <cstdint>

namespace helmsman::camera::detail {

inline std::uint64_t splitmix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

inline std::uint64_t pixel_bits(std::uint64_t frame_key, std::uint64_t pixel) {
  return splitmix64(frame_key + pixel * 0x9e3779b97f4a7c15ULL);
}

// Standard normal quantile (Acklam's rational approximation, |error| < 1.2e-9).
double normal_quantile(double p);

// Layout of the 64 bits a pixel draws.
inline constexpr int kGaussianBits = 12;  // bits 0..11: index into the depth table
inline constexpr int kDropoutBits = 20;   // bits 12..31: uniform for the depth dropout
inline constexpr std::uint32_t kDropoutScale = 1u << kDropoutBits;

// 4096 equiprobable standard normal values, rescaled to unit variance exactly.
struct GaussianTable {
  GaussianTable();
  float operator[](std::uint64_t bits) const { return value[bits & ((1u << kGaussianBits) - 1)]; }
  std::array<float, 1u << kGaussianBits> value;
};

// 256 normal values times sigma, rounded to whole 8-bit levels (bits 32..55, one byte per
// colour channel).
struct ColourNoiseTable {
  explicit ColourNoiseTable(double sigma_levels);
  int operator[](std::uint64_t byte) const { return value[byte & 0xff]; }
  std::array<std::int16_t, 256> value;
};

}  // namespace helmsman::camera::detail
