#include "helmsman/perception/depth_processing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace helmsman::perception {
namespace {

void require(bool ok, const std::string& field, const std::string& why) {
  if (!ok) throw std::invalid_argument("perception parameter " + field + ": " + why);
}

float median_of(std::array<float, 64>& values, int n) {
  auto* mid = values.data() + n / 2;
  std::nth_element(values.data(), mid, values.data() + n);
  return *mid;
}

// One causal sweep of the recursive filter over count samples spaced stride apart.
void sweep(float* d, int count, std::ptrdiff_t stride, float alpha, float delta0, float delta2) {
  float prev = d[0];
  for (int i = 1; i < count; ++i) {
    float& cur = d[i * stride];
    if (cur > 0.0f && prev > 0.0f && std::abs(cur - prev) < delta0 + delta2 * cur * cur) {
      cur = alpha * cur + (1.0f - alpha) * prev;
    }
    prev = cur;
  }
}

// Fills bounded runs of zeros no longer than max_run along one line.
void fill_line(float* d, int count, std::ptrdiff_t stride, int max_run) {
  int i = 0;
  while (i < count) {
    if (d[i * stride] > 0.0f) {
      ++i;
      continue;
    }
    int end = i;
    while (end < count && !(d[end * stride] > 0.0f)) ++end;  // NaN is a hole too
    if (i > 0 && end < count && end - i <= max_run) {
      const float fill = std::max(d[(i - 1) * stride], d[end * stride]);
      for (int k = i; k < end; ++k) d[k * stride] = fill;
    }
    i = end;
  }
}

}  // namespace

void validate(const DepthProcessingParams& p) {
  require(p.decimation.factor >= 1 && p.decimation.factor <= 8, "decimation.factor",
          "must be 1..8");
  require(p.decimation.min_depth_m >= 0 && p.decimation.min_depth_m < p.decimation.max_depth_m,
          "decimation.min_depth_m", "must be >= 0 and below max_depth_m");
  require(p.spatial.alpha > 0 && p.spatial.alpha <= 1, "spatial.alpha", "must be in (0, 1]");
  require(p.spatial.delta_m >= 0 && p.spatial.delta_per_range2 >= 0, "spatial.delta_m",
          "thresholds must be >= 0");
  require(p.spatial.iterations >= 0 && p.spatial.iterations <= 5, "spatial.iterations",
          "must be 0..5");
  require(p.temporal.alpha > 0 && p.temporal.alpha <= 1, "temporal.alpha", "must be in (0, 1]");
  require(p.temporal.delta_m >= 0 && p.temporal.delta_per_range2 >= 0, "temporal.delta_m",
          "thresholds must be >= 0");
  require(p.hole_fill.max_run_px >= 0 && p.hole_fill.max_run_px <= 64, "hole_fill.max_run_px",
          "must be 0..64");
}

void decimate(const std::vector<std::uint16_t>& depth_units, double depth_scale_m,
              const camera::PinholeIntrinsics& k, const DecimationParams& params, DepthImage& out) {
  const int f = params.factor;
  if (depth_units.size() != std::size_t(k.pixel_count())) {
    throw std::invalid_argument("decimate: depth size does not match the intrinsics");
  }
  out.scale = f;
  out.intrinsics = k;
  out.intrinsics.width_px = k.width_px / f;
  out.intrinsics.height_px = k.height_px / f;
  // Pixel centres at (i + 0.5): a block of f pixels maps the principal point by 1/f.
  out.intrinsics.fx_px = k.fx_px / f;
  out.intrinsics.fy_px = k.fy_px / f;
  out.intrinsics.cx_px = k.cx_px / f;
  out.intrinsics.cy_px = k.cy_px / f;
  out.depth_m.assign(std::size_t(out.intrinsics.pixel_count()), 0.0f);
  const auto lo = static_cast<std::uint32_t>(std::ceil(params.min_depth_m / depth_scale_m));
  const auto hi = static_cast<std::uint32_t>(std::floor(params.max_depth_m / depth_scale_m));
  const auto scale = static_cast<float>(depth_scale_m);
  std::array<float, 64> block{};
  for (int v = 0; v < out.height(); ++v) {
    for (int u = 0; u < out.width(); ++u) {
      int n = 0;
      for (int dv = 0; dv < f; ++dv) {
        const std::uint16_t* row = &depth_units[std::size_t(v * f + dv) * std::size_t(k.width_px)];
        for (int du = 0; du < f; ++du) {
          const std::uint32_t d = row[u * f + du];
          if (d >= lo && d <= hi && d != 0) block[std::size_t(n++)] = float(d) * scale;
        }
      }
      if (n > 0) out.depth_m[out.index(u, v)] = n == 1 ? block[0] : median_of(block, n);
    }
  }
}

void spatial_filter(const SpatialFilterParams& p, DepthImage& image) {
  if (!p.enabled) return;
  const int w = image.width(), h = image.height();
  const auto alpha = float(p.alpha), d0 = float(p.delta_m), d2 = float(p.delta_per_range2);
  float* data = image.depth_m.data();
  for (int it = 0; it < p.iterations; ++it) {
    for (int v = 0; v < h; ++v) {
      float* row = data + std::ptrdiff_t(v) * w;
      sweep(row, w, 1, alpha, d0, d2);
      sweep(row + (w - 1), w, -1, alpha, d0, d2);
    }
    for (int u = 0; u < w; ++u) {
      sweep(data + u, h, w, alpha, d0, d2);
      sweep(data + std::ptrdiff_t(h - 1) * w + u, h, -w, alpha, d0, d2);
    }
  }
}

void TemporalDepthFilter::apply(DepthImage& image) {
  if (!params_.enabled) return;
  if (previous_.size() != image.depth_m.size()) {
    previous_ = image.depth_m;
    return;
  }
  const auto alpha = float(params_.alpha), d0 = float(params_.delta_m);
  const auto d2 = float(params_.delta_per_range2);
  for (std::size_t i = 0; i < previous_.size(); ++i) {
    float& cur = image.depth_m[i];
    const float prev = previous_[i];
    if (cur > 0.0f && prev > 0.0f && std::abs(cur - prev) < d0 + d2 * cur * cur) {
      cur = alpha * cur + (1.0f - alpha) * prev;
    }
    previous_[i] = cur;
  }
}

void fill_holes(const HoleFillParams& p, DepthImage& image) {
  if (!p.enabled || p.max_run_px == 0) return;
  const int w = image.width(), h = image.height();
  float* data = image.depth_m.data();
  for (int v = 0; v < h; ++v) fill_line(data + std::ptrdiff_t(v) * w, w, 1, p.max_run_px);
  for (int u = 0; u < w; ++u) fill_line(data + u, h, w, p.max_run_px);
}

}  // namespace helmsman::perception
