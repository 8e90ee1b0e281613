#pragma once
// The bridge's WebSocket side (websocketpp on Boost.Asio, no TLS): accepts clients that ask
// for foxglove.websocket.v1, greets them with serverInfo and advertise, applies their
// subscribe/unsubscribe operations (protocol.hpp) and sends each sample to the clients
// subscribed to its channel. Every client's state lives on the one I/O thread; publish() only
// posts to it. A slow client misses messages instead of growing memory. A plain HTTP
// request on the same port gets the dashboard: the files of web_dir (read at start, served
// by name only) and GET /state, the latest JSON handed to set_state().
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "protocol.hpp"

namespace helmsman::bridge_service {

// websocketpp 0.8 is not valid C++20 (template-ids as constructor names), so its translation
// unit is C++17 and this header stays C++17 too.
struct LiveOptions {
  std::string bind_address = "127.0.0.1";
  int port = 8765;
  std::uint64_t max_pending_bytes = 8u << 20;  // per client, and for the queue to the I/O thread
  std::string web_dir;                         // the dashboard's files; empty: none
};

struct LiveStats {
  std::uint64_t clients = 0;   // connected now
  std::uint64_t sent = 0;      // message frames sent
  std::uint64_t dropped = 0;   // samples not sent (a client or the queue over its limit)
  std::uint64_t rejected = 0;  // client messages answered with an error status
  std::uint64_t http = 0;      // HTTP requests answered
};

class LiveServer {
 public:
  // Listens on bind_address:port (throws std::runtime_error when it cannot, or when web_dir
  // has no index.html).
  LiveServer(const LiveOptions& options, std::vector<Channel> channels);
  ~LiveServer();
  LiveServer(const LiveServer&) = delete;
  LiveServer& operator=(const LiveServer&) = delete;

  // Thread-safe (DDS threads): one sample of a channel, the CDR bytes as on the wire.
  void publish(std::uint32_t channel_id, std::int64_t log_time_ns,
               const std::vector<std::uint8_t>& cdr);
  // Thread-safe: the body of the next GET /state answers.
  void set_state(std::string json);
  LiveStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace helmsman::bridge_service
