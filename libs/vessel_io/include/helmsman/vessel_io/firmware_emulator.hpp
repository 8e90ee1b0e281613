#pragma once
// The Tito Neri Arduino firmware's behaviour behind its serial line, for the simulator's
// `serial` own-ship I/O: takes `r...` references (anything else that is not a known command
// is answered with an `[Error]` line and ignored), drops to zero (propellers, bow, angles)
// after watchdog_s without a valid reference, switches actuators off inside the dead bands,
// and formats the 25 Hz `t;...` telemetry. Pure: time and sensor values are passed in.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "helmsman/vessel_io/firmware_protocol.hpp"

namespace helmsman::vessel_io {

struct FirmwareParams {
  FieldOrder field_order = FieldOrder::kPortFirst;  // how this firmware reads references
  double watchdog_s = 4.0;
  DeadBands dead_bands;
  ReferenceLimits limits;
};

// What the IMU and the motors report, in the firmware's units.
struct FirmwareSensors {
  double measured_rpm_port = 0.0, measured_rpm_starboard = 0.0;
  std::array<double, 3> accelerometer_mps2{};
  std::array<double, 3> gyro_radps{};
  std::array<double, 3> magnetometer_ut{};
  bool imu_enabled = true;
};

class FirmwareEmulator {
 public:
  explicit FirmwareEmulator(const FirmwareParams& p) : p_(p) {}
  // One line from the host (without '\n'); the answer to write back, if any.
  std::optional<std::string> on_host_line(std::int64_t now_ns, std::string_view line);
  // What drives the actuators now: the last reference, zero after the watchdog, dead bands
  // applied, clamped to the limits.
  WireReference output(std::int64_t now_ns) const;
  bool watchdog_tripped(std::int64_t now_ns) const;
  Telemetry telemetry(std::int64_t now_ns, const FirmwareSensors& s) const;
  std::string telemetry_line(std::int64_t now_ns, const FirmwareSensors& s) const {
    return format_telemetry(telemetry(now_ns, s));
  }
  // The board restarts: reference forgotten, clock from 0.
  void reset(std::int64_t now_ns);
  std::uint64_t references_taken() const { return taken_; }
  std::uint64_t errors_answered() const { return errors_; }

 private:
  FirmwareParams p_;
  std::optional<WireReference> reference_;
  std::int64_t reference_ns_ = 0;
  std::int64_t boot_ns_ = 0;
  bool booted_ = false;
  std::uint64_t taken_ = 0, errors_ = 0;
};

}  // namespace helmsman::vessel_io
