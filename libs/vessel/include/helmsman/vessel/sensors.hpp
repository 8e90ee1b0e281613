#pragma once
// Sensor models: GNSS (position, velocity over ground) and a heading/yaw-rate unit, each
// sampled at its own rate from the true state, with Gaussian noise, a fixed latency and
// random dropouts. Time is integer nanoseconds, passed in.

#include <cstdint>
#include <deque>
#include <random>

#include "helmsman/vessel/fossen_model.hpp"
#include "helmsman/vessel/params.hpp"

namespace helmsman::vessel {

struct MeasuredState {
  // GNSS; stamps are the measurement instants (not the release instants).
  bool position_valid = false;  // a fix exists and is not older than stale_after_s
  std::int64_t position_stamp_ns = 0;
  std::uint64_t position_seq = 0;  // increments with every released fix
  double x_m = 0.0;
  double y_m = 0.0;
  double velocity_north_mps = 0.0;
  double velocity_east_mps = 0.0;
  // Heading unit.
  bool heading_valid = false;
  std::int64_t heading_stamp_ns = 0;
  std::uint64_t heading_seq = 0;
  double psi_rad = 0.0;
  double r_radps = 0.0;
  // Counters.
  std::uint64_t position_dropouts = 0;
  std::uint64_t heading_dropouts = 0;
};

// The vessel state a controller sees in a measurement: the body velocity is the GNSS
// velocity over ground rotated by the measured heading.
VesselState from_measured(const MeasuredState& m);

class SensorModel {
 public:
  SensorModel(const SensorParams& p, std::uint64_t seed);
  // Samples the truth at every due sample instant up to now_ns, releases measurements whose
  // latency has elapsed and refreshes validity. Call at least at the fastest sensor rate.
  const MeasuredState& step(std::int64_t now_ns, const VesselState& truth);
  const MeasuredState& measured() const { return out_; }

 private:
  struct Fix {
    std::int64_t stamp_ns;
    double a, b, c, d;  // x, y, vn, ve or psi, r
  };
  void sample_gnss(std::int64_t t_ns, const VesselState& s);
  void sample_heading(std::int64_t t_ns, const VesselState& s);
  void release(std::int64_t now_ns);
  bool dropped(double probability);

  SensorParams p_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::int64_t gnss_period_ns_, heading_period_ns_;
  std::int64_t next_gnss_ns_ = 0, next_heading_ns_ = 0;
  std::deque<Fix> gnss_queue_, heading_queue_;
  MeasuredState out_;
};

}  // namespace helmsman::vessel
