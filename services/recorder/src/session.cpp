#include "session.hpp"

#include <filesystem>

namespace helmsman::recorder_service {

std::string part_path(const std::string& first_path, int part) {
  if (part == 0) return first_path;
  std::filesystem::path p(first_path);
  const std::string stem = p.stem().string();
  return (p.parent_path() / (stem + "." + std::to_string(part) + p.extension().string())).string();
}

Session::Session(SessionOptions options, std::vector<TopicSpec> topics, std::string schema_text,
                 PartOpener open_part)
    : options_(std::move(options)),
      topics_(std::move(topics)),
      schema_text_(std::move(schema_text)),
      open_part_(std::move(open_part)),
      sequences_(topics_.size(), 0) {
  for (const auto& t : topics_) counts_.push_back({t.topic, 0, 0});
  open_next_part(0);
}

Session::~Session() {
  try {
    close();
  } catch (...) {  // a destructor must not throw; close() errors surface when called directly
  }
}

void Session::open_next_part(std::int64_t first_log_ns) {
  if (writer_) {
    writer_->close();
    closed_parts_bytes_ += writer_->bytes_written();
    writer_.reset();
  }
  ++part_;
  sink_ = open_part_(part_);
  writer_ = std::make_unique<recording::McapWriter>(*sink_, options_.writer);
  channels_.clear();
  std::vector<std::pair<std::string, std::uint16_t>> schemas;
  for (const auto& t : topics_) {
    std::uint16_t schema = 0;
    for (const auto& [type, id] : schemas) {
      if (type == t.type) schema = id;
    }
    if (schema == 0) {
      schema = writer_->add_schema(t.type, "omgidl", schema_text_);
      schemas.emplace_back(t.type, schema);
    }
    channels_.push_back(writer_->add_channel(schema, t.topic, "cdr"));
  }
  part_start_ns_ = first_log_ns;
}

void Session::maybe_split(std::int64_t log_time_ns) {
  const bool by_size =
      options_.split_bytes > 0 &&
      writer_->bytes_written() + writer_->open_chunk_bytes() >= options_.split_bytes;
  const bool by_time = options_.split_s > 0 && writer_->statistics().message_count > 0 &&
                       static_cast<double>(log_time_ns - part_start_ns_) * 1e-9 >= options_.split_s;
  if (by_size || by_time) open_next_part(log_time_ns);
}

void Session::record(std::size_t topic_index, std::int64_t log_time_ns,
                     std::int64_t publish_time_ns, std::span<const std::byte> cdr) {
  std::lock_guard lock(mutex_);
  if (closed_ || topic_index >= topics_.size()) return;
  if (writer_->statistics().message_count == 0) part_start_ns_ = log_time_ns;
  maybe_split(log_time_ns);
  const auto stamp = [](std::int64_t ns) {
    return static_cast<std::uint64_t>(std::max<std::int64_t>(ns, 0));
  };
  writer_->write(channels_[topic_index], sequences_[topic_index]++, stamp(log_time_ns),
                 stamp(publish_time_ns), cdr);
  ++messages_;
  ++counts_[topic_index].messages;
  counts_[topic_index].bytes += cdr.size();
}

void Session::tick(std::int64_t steady_ns) {
  std::lock_guard lock(mutex_);
  if (closed_) return;
  if (static_cast<double>(steady_ns - last_flush_ns_) * 1e-9 >= options_.flush_period_s) {
    writer_->flush_chunk();
    last_flush_ns_ = steady_ns;
  }
}

void Session::close() {
  std::lock_guard lock(mutex_);
  if (closed_) return;
  closed_ = true;
  writer_->close();
}

SessionStats Session::stats() const {
  std::lock_guard lock(mutex_);
  return {messages_, closed_parts_bytes_ + (writer_ ? writer_->bytes_written() : 0), part_ + 1,
          counts_};
}

}  // namespace helmsman::recorder_service
