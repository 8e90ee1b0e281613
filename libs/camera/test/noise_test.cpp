#include "noise.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace helmsman::camera::detail {
namespace {

TEST(NormalQuantile, MatchesKnownValues) {
  EXPECT_NEAR(normal_quantile(0.5), 0.0, 1e-9);
  EXPECT_NEAR(normal_quantile(0.975), 1.959963985, 1e-8);
  EXPECT_NEAR(normal_quantile(0.001), -3.090232306, 1e-8);
  EXPECT_NEAR(normal_quantile(0.8413447461), 1.0, 1e-8);
}

TEST(GaussianTable, HasZeroMeanAndUnitVariance) {
  const GaussianTable table;
  double sum = 0, sum_sq = 0;
  for (float v : table.value) {
    sum += v;
    sum_sq += double(v) * v;
  }
  const double n = double(table.value.size());
  EXPECT_NEAR(sum / n, 0.0, 1e-6);
  EXPECT_NEAR(sum_sq / n, 1.0, 1e-5);
}

TEST(ColourNoiseTable, HasRequestedSigma) {
  const ColourNoiseTable table(4.0);
  double sum_sq = 0;
  for (auto v : table.value) sum_sq += double(v) * v;
  EXPECT_NEAR(std::sqrt(sum_sq / 256.0), 4.0, 0.3);
  const ColourNoiseTable silent(0.0);
  for (auto v : silent.value) EXPECT_EQ(v, 0);
}

TEST(PixelBits, AreWellMixedAcrossNeighbouringPixels) {
  // Neighbouring pixels must not share low bits (the Gaussian index) or the dropout field.
  int equal_low = 0;
  for (std::uint64_t i = 0; i < 10000; ++i) {
    if ((pixel_bits(42, i) & 0xfff) == (pixel_bits(42, i + 1) & 0xfff)) ++equal_low;
  }
  EXPECT_LT(equal_low, 10);
  EXPECT_NE(pixel_bits(1, 0), pixel_bits(2, 0));
}

}  // namespace
}  // namespace helmsman::camera::detail
