// libFuzzer target: the lab's ROS 2 topics as the gateway's ros2 backend decodes them
// (telemetry arrays of any length, NavSatFix with any status, position and covariance,
// yaw, Imu yaw rate; ros2::decode_telemetry and ros2::to_gga), then the whole GatewayLoop
// with the yaw heading source and no command. Each record of the input is one sample, 40 ms
// after the previous: a kind byte, then its fields as raw little-endian numbers (missing
// bytes are zero). Seeds: corpus/ros2_sample.
#include <cstring>

#include "fuzz_properties.hpp"
#include "helmsman/vessel_io/ros2_interface.hpp"

using namespace helmsman::vessel_io;

namespace {

// Reads numbers off the input; past its end, zeros.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool empty() const { return at_ >= size_; }
  template <class T>
  T next() {
    T v{};
    const std::size_t n = std::min(sizeof v, size_ - std::min(at_, size_));
    std::memcpy(&v, data_ + std::min(at_, size_), n);
    at_ += sizeof v;
    return v;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_, at_ = 0;
};

void add_telemetry(Bytes& b, std::int64_t t_ns, GatewayInputs& in) {
  std::vector<float> numbers(b.next<std::uint8_t>() % 32);
  for (auto& v : numbers) v = b.next<float>();
  const auto d = ros2::decode_telemetry(numbers);
  fuzz::require(d.telemetry.has_value() == (d.fault == ros2::TelemetryFault::kNone),
                "telemetry both decoded and refused");
  if (d.telemetry) {
    in.telemetry.push_back({t_ns, *d.telemetry});
  } else {
    in.link_events.push_back(GatewayEvent::kTelemetryNonFinite);
  }
}

void add_fix(Bytes& b, std::int64_t t_ns, GatewayInputs& in) {
  ros2::NavSatFix f;
  f.stamp_ns = t_ns + static_cast<std::int64_t>(b.next<std::int16_t>()) * 1'000'000;
  f.status = b.next<std::int8_t>();
  f.latitude_deg = b.next<double>();
  f.longitude_deg = b.next<double>();
  f.altitude_m = b.next<double>();
  f.position_covariance[0] = f.position_covariance[4] = b.next<double>();
  f.position_covariance_type = b.next<std::uint8_t>();
  const auto d = ros2::to_gga(f, 0.05);
  if (!d.gga) {
    in.link_events.push_back(GatewayEvent::kNavSatFixNonFinite);
    return;
  }
  if (d.gga->has_position) {
    fuzz::require(std::isfinite(d.gga->latitude_deg + d.gga->longitude_deg + d.gga->altitude_m),
                  "a decoded fix with a non-finite position");
  }
  in.fixes.push_back({t_ns, *d.gga});
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  GatewayParams p;
  p.heading_source = HeadingSource::kYaw;
  GatewayLoop loop{p};
  Bytes b(data, size);
  std::int64_t t_ns = 1'797'000'000'000'000'000;
  while (!b.empty()) {
    GatewayInputs in;
    in.utc_ns = t_ns;
    switch (b.next<std::uint8_t>() % 4) {
      case 0:
        add_telemetry(b, t_ns, in);
        break;
      case 1:
        add_fix(b, t_ns, in);
        break;
      case 2:
        if (const auto y = ros2::usable_yaw(b.next<float>())) in.yaw_rad.push_back({t_ns, *y});
        break;
      default:
        if (const auto r = ros2::usable_yaw_rate(b.next<double>())) {
          in.yaw_rate_radps.push_back({t_ns, *r});
        }
    }
    const GatewayStep out = loop.step(t_ns, in);
    if (out.reference) {
      fuzz::require(*out.reference == loop.zero_reference(), "a reference other than zero");
    }
    fuzz::check_step(loop, out);
    t_ns += 40'000'000;
  }
  return 0;
}
