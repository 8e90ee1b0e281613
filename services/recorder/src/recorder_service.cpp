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

void RecorderService::activate(node::Context& ctx) {
  context_ = &ctx;
  const auto tapped =
      ctx.bus.contract().observed_by("recorder", settings_.topics, settings_.camera);
  std::vector<TopicSpec> topics;
  for (const auto* t : tapped) topics.push_back({t->name, t->type});
  const std::string first = settings_.output;
  session_.emplace(settings_.session, topics, std::string(bus::idl_text()), [first](int part) {
    return std::make_unique<FileSink>(part_path(first, part));
  });
  wire_.emplace(ctx, "recorder", tapped,
                [this](std::size_t i, const bus::SerializedSample& s, const bus::SampleMeta& m) {
                  session_->record(i, m.reception_timestamp_ns, m.source_timestamp_ns,
                                   std::as_bytes(std::span(s.bytes)));
                });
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
  wire_.reset();  // no sample arrives while the file closes
  if (!session_) return;
  session_->close();
  const SessionStats s = session_->stats();
  spdlog::info("recorded {} messages ({} bytes, {} part(s)) into {}", s.messages, s.bytes_written,
               s.parts, settings_.output);
  for (const auto& t : s.topics) spdlog::info("  {}: {} messages", t.topic, t.messages);
}

}  // namespace helmsman::recorder_service
