#pragma once
// helmsman-recorder: records contract topics into MCAP as they cross the wire (serialized
// CDR, omgidl schemas from the build's IDL). SIGTERM closes the file with its summary; a
// killed recorder loses at most the open chunk (flush_period_s of traffic).
#include <optional>
#include <string>
#include <vector>

#include "helmsman/node/service.hpp"
#include "helmsman/node/wire_tap.hpp"
#include "session.hpp"

namespace helmsman::recorder_service {

struct RecorderSettings {
  std::string output = "recording.mcap";
  std::vector<std::string> topics;  // empty: every contract topic (camera frames if `camera`)
  bool camera = false;
  SessionOptions session;
};

// Reads and validates the recorder's keys (config::ConfigError on bad values).
RecorderSettings read_settings(config::Reader& config);
class RecorderService final : public node::Service {
 public:
  std::string_view name() const override { return "recorder"; }
  void configure(config::Reader& config) override { settings_ = read_settings(config); }
  void activate(node::Context& context) override;
  double step_period_s() const override { return 0.2; }
  void step(std::int64_t now_ns) override;
  void deactivate() override;

 private:
  RecorderSettings settings_;
  node::Context* context_ = nullptr;
  std::optional<Session> session_;
  std::optional<node::WireTap> wire_;
  std::int64_t next_report_ns_ = 0;
};

}  // namespace helmsman::recorder_service
