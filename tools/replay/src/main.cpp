// helmsman-replay: publishes a recording (helmsman-recorder's MCAP) on the bus again with its
// original timing, each topic from the role the contract names as its publisher, the samples
// exactly as they were serialized on the wire.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "helmsman/bus/participant.hpp"
#include "helmsman/cli/cli.hpp"
#include "helmsman/recording/mcap.hpp"
#include "schedule.hpp"

namespace {

using namespace helmsman;
using Clock = std::chrono::steady_clock;

struct Args {
  std::string file;
  replay::ReplayOptions replay;
  int domain = 0;
  double wait_s = 2.0;
  bool json = false;
};

recording::ReadOptions lenient() {
  recording::ReadOptions o;
  o.allow_truncated = true;  // a killed recorder's file replays up to its last chunk
  return o;
}

// One writer per replayed channel, on a participant of the topic's contract publisher.
class Outlets {
 public:
  Outlets(int domain, const replay::Schedule& schedule) : domain_(domain), schedule_(schedule) {}

  void add(const recording::Channel& channel, const std::string& schema_name) {
    const auto* topic = contract::embedded().find(channel.topic);
    if (!schedule_.wanted(channel.topic)) return;
    if (topic == nullptr || topic->type != schema_name || topic->publishers.empty() ||
        channel.message_encoding != "cdr") {
      spdlog::warn("not replayed: {} ({}, {}): not a contract topic of that type", channel.topic,
                   schema_name, channel.message_encoding);
      return;
    }
    auto& p = participant(topic->publishers.front().service);
    writers_.emplace(channel.id, p.serialized_writer(channel.topic));
    topics_[channel.id] = channel.topic;
  }
  bool wait_for_readers(double seconds) {
    const auto end = Clock::now() + std::chrono::duration<double>(seconds);
    while (Clock::now() < end) {
      bool all = true;
      for (auto& [id, w] : writers_) all = all && w.matched() > 0;
      if (all) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }
  bus::Writer<bus::SerializedSample>* writer(std::uint16_t channel) {
    auto it = writers_.find(channel);
    return it == writers_.end() ? nullptr : &it->second;
  }
  const std::string& topic(std::uint16_t channel) { return topics_[channel]; }
  void flush() {
    for (auto& [id, w] : writers_) w.flush(2.0);
  }
  std::size_t size() const { return writers_.size(); }

 private:
  bus::Participant& participant(const std::string& role) {
    auto& p = participants_[role];
    if (!p) {
      bus::ParticipantConfig c;
      c.domain = domain_;
      p = std::make_unique<bus::Participant>(c, contract::embedded(), role, nullptr);
    }
    return *p;
  }
  int domain_;
  const replay::Schedule& schedule_;
  std::map<std::string, std::unique_ptr<bus::Participant>> participants_;
  std::map<std::uint16_t, bus::Writer<bus::SerializedSample>> writers_;
  std::map<std::uint16_t, std::string> topics_;
};

std::ifstream open(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw cli::UsageError("cannot open " + path);
  return in;
}

int replay_file(const Args& a) {
  replay::Schedule schedule(a.replay);
  Outlets outlets(a.domain, schedule);
  std::map<std::uint16_t, std::string> schema_names;
  recording::ReadVisitor scan;
  scan.on_schema = [&](const recording::Schema& s) { schema_names[s.id] = s.name; };
  scan.on_channel = [&](const recording::Channel& c) { outlets.add(c, schema_names[c.schema_id]); };
  std::ifstream first = open(a.file);
  const auto summary = recording::read_mcap(first, scan, lenient());
  if (!summary.complete) spdlog::warn("{} was not closed; replaying its whole chunks", a.file);
  spdlog::info("replaying {} messages on {} topics (rate {})", summary.messages, outlets.size(),
               a.replay.rate);
  if (!outlets.wait_for_readers(a.wait_s)) spdlog::info("some topics have no reader yet");

  std::map<std::string, std::uint64_t> sent;
  std::uint64_t total = 0;
  const auto start = Clock::now();
  recording::ReadVisitor play;
  play.on_message = [&](const recording::Message& m) {
    auto* w = outlets.writer(m.channel_id);
    if (w == nullptr) return;
    const auto due = schedule.due_ns(outlets.topic(m.channel_id), m.log_time_ns);
    if (!due) return;
    std::this_thread::sleep_until(start + std::chrono::nanoseconds(*due));
    bus::SerializedSample s;
    s.bytes.assign(reinterpret_cast<const std::uint8_t*>(m.data.data()),
                   reinterpret_cast<const std::uint8_t*>(m.data.data()) + m.data.size());
    if (w->write(s)) {
      ++sent[outlets.topic(m.channel_id)];
      ++total;
    }
  };
  std::ifstream second = open(a.file);
  recording::read_mcap(second, play, lenient());
  outlets.flush();
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  spdlog::info("replayed {} messages in {:.1f} s", total, seconds);
  if (a.json) {
    std::cout << nlohmann::json{{"file", a.file},
                                {"messages", total},
                                {"topics", sent},
                                {"seconds", seconds}}
                     .dump()
              << "\n";
  }
  return total > 0 ? cli::kExitOk : cli::kExitFailed;
}

}  // namespace

int main(int argc, char** argv) {
  cli::App app("helmsman-replay",
               "Publishes a Helmsman MCAP recording on the bus with its original timing: each\n"
               "topic as its contract publisher, the samples as serialized on the wire.",
               "0 replayed, 1 nothing replayed or a malformed file, 2 bad usage");
  Args a;
  app.add_option("file", a.file, "recording (.mcap)")->required();
  app.add_option("--rate", a.replay.rate, "speed factor (default 1 = recorded timing)")
      ->check(cli::number(0.01, 1000.0));
  app.add_option("--start", a.replay.start_s, "skip this many seconds of the recording")
      ->check(cli::number(0.0, 1e7));
  app.add_option("--topics", a.replay.topics, "only these topics (comma-separated)")
      ->delimiter(',');
  app.add_option("--domain", a.domain, "DDS domain (default 0)")->check(cli::integer(0, 232));
  app.add_option("--wait", a.wait_s, "seconds to wait for readers before the first sample")
      ->check(cli::number(0.0, 60.0));
  cli::add_json(app, a.json);
  if (auto code = app.parse_args(argc, argv)) return *code;
  spdlog::set_default_logger(spdlog::stderr_color_mt("replay"));
  return cli::run(app, [&] { return replay_file(a); });
}
