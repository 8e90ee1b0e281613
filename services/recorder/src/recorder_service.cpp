#include "recorder_service.hpp"

#include <fcntl.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace helmsman::recorder_service {
namespace {

constexpr std::string_view kCameraTopic = "helmsman/camera_frame";

// Unbuffered file: every chunk is in the kernel once written, so SIGKILL keeps it.
class FileSink final : public recording::ByteSink {
 public:
  explicit FileSink(const std::string& path) : path_(path) {
    const auto dir = std::filesystem::path(path).parent_path();
    if (!dir.empty()) std::filesystem::create_directories(dir);
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
  }
  ~FileSink() override { ::close(fd_); }
  void write(std::span<const std::byte> bytes) override {
    while (!bytes.empty()) {
      const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) throw std::runtime_error("write " + path_ + ": " + std::strerror(errno));
      bytes = bytes.subspan(static_cast<std::size_t>(n));
    }
  }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace

RecorderSettings read_settings(config::Reader& c) {
  RecorderSettings s;
  s.output = c.text_or("output", s.output);
  if (s.output.empty()) c.fail("output", "must not be empty");
  if (c.has("topics")) s.topics = c.texts("topics");
  s.camera = c.boolean_or("camera", s.camera);
  const std::string compression = c.choice_or("compression", "zstd", {"zstd", "lz4", "none"});
  s.session.writer.compression =
      recording::compression_from_name(compression == "none" ? "" : compression);
  s.session.writer.chunk_size_bytes =
      static_cast<std::uint64_t>(c.integer_or("chunk_bytes", 1 << 20, 1024, 1 << 28));
  s.session.split_bytes =
      static_cast<std::uint64_t>(c.integer_or("split_bytes", 0, 0, std::int64_t{1} << 40));
  s.session.split_s = c.number_or("split_s", 0.0, {0.0, 86400.0});
  s.session.flush_period_s = c.number_or("flush_period_s", 1.0, {0.05, 60.0});
  return s;
}

std::vector<TopicSpec> select_topics(const contract::Contract& contract,
                                     const RecorderSettings& settings) {
  // The contract says which topics the recorder takes (its subscriptions).
  const auto recordable = contract.subscribed_by("recorder");
  const auto find = [&](std::string_view name) -> const contract::Topic* {
    for (const auto* t : recordable) {
      if (t->name == name) return t;
    }
    return nullptr;
  };
  std::vector<TopicSpec> out;
  for (const auto& name : settings.topics) {
    const auto* t = find(name);
    if (t == nullptr) {
      throw std::invalid_argument("recorder: topic '" + name +
                                  "' is not among the contract's recorded topics");
    }
    out.push_back({t->name, t->type});
  }
  if (!settings.topics.empty()) return out;
  for (const auto* t : recordable) {
    if (t->name == kCameraTopic && !settings.camera) continue;
    out.push_back({t->name, t->type});
  }
  return out;
}

void RecorderService::activate(node::Context& ctx) {
  context_ = &ctx;
  const auto topics = select_topics(ctx.bus.contract(), settings_);
  const std::string first = settings_.output;
  session_.emplace(settings_.session, topics, std::string(bus::idl_text()), [first](int part) {
    return std::make_unique<FileSink>(part_path(first, part));
  });
  wire_.emplace(ctx.bus_config, ctx.bus.contract(), "recorder", [&ctx](const bus::Event& e) {
    if (bus::is_fault(e.kind)) {
      ctx.diagnostics.report(std::string("dds_") + bus::to_string(e.kind), node::Level::kWarn,
                             e.topic + ": " + e.detail);
    }
  });
  for (std::size_t i = 0; i < topics.size(); ++i) {
    readers_.push_back(wire_->serialized_reader(
        topics[i].topic, [this, i](const bus::SerializedSample& s, const bus::SampleMeta& m) {
          session_->record(i, m.reception_timestamp_ns, m.source_timestamp_ns,
                           std::as_bytes(std::span(s.bytes)));
        }));
  }
  spdlog::info("recording {} topics into {}", topics.size(), first);
}

void RecorderService::step(std::int64_t now_ns) {
  session_->tick(context_->clock.steady_ns());
  if (now_ns < next_report_ns_) return;
  next_report_ns_ = now_ns + 5'000'000'000LL;
  const SessionStats s = session_->stats();
  context_->diagnostics.report("messages", node::Level::kOk,
                               std::to_string(s.messages) + " messages, " +
                                   std::to_string(s.bytes_written) + " bytes, " +
                                   std::to_string(s.parts) + " part(s)");
}

void RecorderService::deactivate() {
  readers_.clear();  // no sample arrives while the file closes
  wire_.reset();
  if (!session_) return;
  session_->close();
  const SessionStats s = session_->stats();
  spdlog::info("recorded {} messages ({} bytes, {} part(s)) into {}", s.messages, s.bytes_written,
               s.parts, settings_.output);
  for (const auto& t : s.topics) spdlog::info("  {}: {} messages", t.topic, t.messages);
}

}  // namespace helmsman::recorder_service
