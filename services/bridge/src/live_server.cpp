#include "live_server.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

namespace helmsman::bridge_service {
namespace {

using Server = websocketpp::server<websocketpp::config::asio>;
using Handle = websocketpp::connection_hdl;

struct WebFile {
  std::string content_type;
  std::string body;
};

std::string content_type(const std::filesystem::path& p) {
  const std::string ext = p.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".png") return "image/png";
  return "application/octet-stream";
}

// Every regular file directly in dir, by request path ("/" is index.html).
std::map<std::string, WebFile> load_web(const std::string& dir) {
  std::map<std::string, WebFile> out;
  if (dir.empty()) return out;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream body;
    body << in.rdbuf();
    out["/" + entry.path().filename().string()] = {content_type(entry.path()), body.str()};
  }
  if (out.count("/index.html") == 0) {
    throw std::runtime_error("bridge: no index.html in the dashboard's directory " + dir);
  }
  out["/"] = out["/index.html"];
  return out;
}

}  // namespace

struct LiveServer::Impl {
  LiveOptions settings;
  std::vector<Channel> channels;
  std::map<std::string, WebFile> web;  // "/index.html" -> its type and bytes
  std::mutex state_mutex;
  std::string state = "{}";
  Server server;
  std::map<Handle, ClientSubscriptions, std::owner_less<Handle>> clients;  // I/O thread only
  std::atomic<std::uint64_t> queued_bytes{0};
  std::atomic<std::uint64_t> client_count{0}, sent{0}, dropped{0}, rejected{0}, http{0};
  std::thread io;
  std::unique_ptr<boost::asio::steady_timer> stop_deadline;  // set once shutting down

  void send_text(Handle h, const std::string& text) {
    websocketpp::lib::error_code ec;
    server.send(h, text, websocketpp::frame::opcode::text, ec);
  }

  void reply(Handle h, const std::vector<std::string>& statuses) {
    rejected += statuses.size();
    for (const auto& s : statuses) send_text(h, s);
  }

  bool validate(Handle h) {
    const auto con = server.get_con_from_hdl(h);
    for (const auto& p : con->get_requested_subprotocols()) {
      if (p == kSubprotocol) {
        con->select_subprotocol(p);
        return true;
      }
    }
    con->set_body("the bridge speaks the foxglove.websocket.v1 subprotocol only\n");
    return false;
  }

  void open(Handle h) {
    clients.emplace(h, ClientSubscriptions(channels));
    client_count = clients.size();
    send_text(h, server_info("helmsman-bridge", std::to_string(::getpid())));
    send_text(h, advertise(channels));
  }

  void close(Handle h) {
    clients.erase(h);
    client_count = clients.size();
    if (stop_deadline && clients.empty()) stop_deadline->cancel();  // every client said goodbye
  }

  void message(Handle h, const Server::message_ptr& m) {
    const auto c = clients.find(h);
    if (c == clients.end()) return;
    if (m->get_opcode() == websocketpp::frame::opcode::text) {
      reply(h, c->second.handle_text(m->get_payload()));
    } else {
      reply(h, c->second.handle_binary());
    }
  }

  // A request that is no WebSocket upgrade: the dashboard's files and its /state.
  void serve_http(Handle h) {
    ++http;
    const auto con = server.get_con_from_hdl(h);
    std::string resource = con->get_resource();
    resource = resource.substr(0, resource.find('?'));
    con->append_header("Cache-Control", "no-store");
    if (con->get_request().get_method() != "GET") {
      con->set_status(websocketpp::http::status_code::method_not_allowed);
      con->set_body("GET only\n");
    } else if (resource == "/state") {
      std::lock_guard lock(state_mutex);
      con->append_header("Content-Type", "application/json");
      con->set_body(state);
      con->set_status(websocketpp::http::status_code::ok);
    } else if (const auto f = web.find(resource); f != web.end()) {
      con->append_header("Content-Type", f->second.content_type);
      con->set_body(f->second.body);
      con->set_status(websocketpp::http::status_code::ok);
    } else {
      con->set_status(websocketpp::http::status_code::not_found);
      con->set_body("not found: " + resource + "\n");
    }
  }

  void deliver(std::uint32_t channel, std::uint64_t log_time_ns,
               const std::vector<std::uint8_t>& cdr) {
    for (auto& [h, subscriptions] : clients) {
      for (const std::uint32_t id : subscriptions.subscriptions_of(channel)) {
        websocketpp::lib::error_code ec;
        const auto con = server.get_con_from_hdl(h, ec);
        if (ec || con->get_buffered_amount() > settings.max_pending_bytes) {
          ++dropped;
          continue;
        }
        const auto frame = message_data(id, log_time_ns, cdr);
        server.send(h, frame.data(), frame.size(), websocketpp::frame::opcode::binary, ec);
        ec ? ++dropped : ++sent;
      }
    }
  }

  void listen() {
    server.clear_access_channels(websocketpp::log::alevel::all);
    server.clear_error_channels(websocketpp::log::elevel::all);
    server.init_asio();
    server.set_reuse_addr(true);
    server.set_validate_handler([this](Handle h) { return validate(h); });
    server.set_open_handler([this](Handle h) { open(h); });
    server.set_close_handler([this](Handle h) { close(h); });
    server.set_fail_handler([this](Handle h) { close(h); });
    server.set_message_handler([this](Handle h, Server::message_ptr m) { message(h, m); });
    server.set_http_handler([this](Handle h) { serve_http(h); });
    boost::system::error_code ec;
    const auto address = boost::asio::ip::make_address(settings.bind_address, ec);
    if (ec) throw std::runtime_error("bridge: bad bind_address '" + settings.bind_address + "'");
    websocketpp::lib::error_code listen_ec;
    server.listen(
        boost::asio::ip::tcp::endpoint(address, static_cast<unsigned short>(settings.port)),
        listen_ec);
    if (listen_ec) {
      throw std::runtime_error("bridge: cannot listen on " + settings.bind_address + ":" +
                               std::to_string(settings.port) + ": " + listen_ec.message());
    }
    server.start_accept();
    io = std::thread([this] { server.run(); });
  }

  // Closes every client with a close frame, then stops the loop once they have all closed
  // (at most 1 s later).
  void shut_down() {
    boost::asio::post(server.get_io_service(), [this] {
      websocketpp::lib::error_code ec;
      server.stop_listening(ec);
      stop_deadline = std::make_unique<boost::asio::steady_timer>(server.get_io_service(),
                                                                  std::chrono::seconds(1));
      stop_deadline->async_wait([this](const boost::system::error_code&) { server.stop(); });
      if (clients.empty()) stop_deadline->cancel();
      std::vector<Handle> open_clients;  // close() may end a connection, and erase it, at once
      for (const auto& client : clients) open_clients.push_back(client.first);
      for (const auto& h : open_clients) {
        server.close(h, websocketpp::close::status::going_away, "bridge stopping", ec);
      }
    });
    if (io.joinable()) io.join();
  }
};

LiveServer::LiveServer(const LiveOptions& settings, std::vector<Channel> channels)
    : impl_(std::make_unique<Impl>()) {
  impl_->settings = settings;
  impl_->channels = std::move(channels);
  impl_->web = load_web(settings.web_dir);
  impl_->listen();
}

void LiveServer::set_state(std::string json) {
  std::lock_guard lock(impl_->state_mutex);
  impl_->state = std::move(json);
}

LiveServer::~LiveServer() { impl_->shut_down(); }

void LiveServer::publish(std::uint32_t channel_id, std::int64_t log_time_ns,
                         const std::vector<std::uint8_t>& cdr) {
  Impl& s = *impl_;
  if (s.client_count == 0) return;
  if (s.queued_bytes + cdr.size() > s.settings.max_pending_bytes) {
    ++s.dropped;  // the I/O thread is behind: drop rather than queue without bound
    return;
  }
  s.queued_bytes += cdr.size();
  auto bytes = std::make_shared<const std::vector<std::uint8_t>>(cdr);
  const auto stamp = static_cast<std::uint64_t>(std::max<std::int64_t>(log_time_ns, 0));
  boost::asio::post(s.server.get_io_service(), [&s, channel_id, stamp, bytes] {
    s.queued_bytes -= bytes->size();
    s.deliver(channel_id, stamp, *bytes);
  });
}

LiveStats LiveServer::stats() const {
  return {impl_->client_count, impl_->sent, impl_->dropped, impl_->rejected, impl_->http};
}

}  // namespace helmsman::bridge_service
