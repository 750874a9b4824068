// The websocketpp server behind WebSocketServer, for either transport: Config is
// websocketpp::config::asio (ws://, http://) or asio_tls (wss://, https://; engine_tls.cpp
// gives it the TLS context). One network thread runs everything here; other threads reach it
// through the Mailbox only. Included by engine_plain.cpp and engine_tls.cpp, which each
// instantiate it once.
#pragma once

#include <websocketpp/server.hpp>

#include <atomic>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "connection_session.hpp"
#include "engine.hpp"
#include "http_replies.hpp"
#include "orchard_nav/bridge/protocol.hpp"

namespace orchard_nav::bridge {

/// Hard cap on one client frame, as a multiple of max_message_bytes: websocketpp closes the
/// connection (1009, message too big) above it; below it the session answers with a status.
constexpr std::size_t kHardLimitFactor = 2;
/// The bridge waits this long for close handshakes before it stops the network loop.
constexpr std::chrono::milliseconds kCloseGrace{300};

template <typename Config>
class ServerEngine final : public Engine, private ConnectionHost {
 public:
  using Server = websocketpp::server<Config>;
  using Hdl = websocketpp::connection_hdl;
  using Opcode = websocketpp::frame::opcode::value;

  /// Sets the server up; `secure`: it speaks TLS (the login cookie gets Secure). Call
  /// transport() for transport-specific settings, then start().
  ServerEngine(const Catalog& catalog, Backend& backend, ServerOptions options, bool secure)
      : catalog_(catalog),
        backend_(backend),
        options_(std::move(options)),
        secure_(secure),
        authenticator_(options_.auth_token) {
    Server& s = server_;
    s.clear_access_channels(websocketpp::log::alevel::all);
    s.clear_error_channels(websocketpp::log::elevel::all);
    s.init_asio();
    s.set_reuse_addr(true);
    s.set_max_message_size(kHardLimitFactor * catalog.maxMessageBytes());
    s.set_max_http_body_size(64 * 1024);
    s.set_validate_handler([this](Hdl h) { return validate(h); });
    s.set_open_handler([this](Hdl h) { open(h); });
    s.set_close_handler([this](Hdl h) { closed(h); });
    s.set_fail_handler([this](Hdl h) { closed(h); });
    s.set_message_handler([this](Hdl h, typename Server::message_ptr m) { message(h, m); });
    s.set_http_handler([this](Hdl h) { http(h); });
  }
  ~ServerEngine() override { stop(); }

  Server& transport() { return server_; }

  /// Binds and starts the network thread.
  /// @throws std::invalid_argument for an address that is not an IP address,
  /// std::runtime_error if it cannot be bound.
  void start() {
    std::error_code ec;
    const auto address = asio::ip::make_address(options_.address, ec);
    if (ec) {
      throw std::invalid_argument("address: '" + options_.address +
                                  "' is not an IPv4 or IPv6 address");
    }
    websocketpp::lib::error_code listen_ec;
    server_.listen(asio::ip::tcp::endpoint(address, options_.port), listen_ec);
    if (listen_ec) {
      throw std::runtime_error("cannot listen on " + options_.address + ":" +
                               std::to_string(options_.port) + ": " + listen_ec.message());
    }
    port_ = server_.get_local_endpoint(ec).port();
    server_.start_accept(listen_ec);
    if (listen_ec) throw std::runtime_error("cannot accept connections: " + listen_ec.message());
    session_id_ = std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(
                                     std::chrono::system_clock::now().time_since_epoch())
                                     .count());
    mailbox_->open(server_.get_io_service());
    thread_ = std::thread([this] {
      // A handler that throws must not take the bridge down: log it and keep serving.
      while (true) {
        try {
          server_.run();
          return;
        } catch (const std::exception& e) {
          backend_.log(true, std::string("network thread: ") + e.what() + " (continuing)");
        }
      }
    });
  }

  std::uint16_t port() const override { return port_; }
  std::size_t connectionCount() const override { return connection_count_.load(); }

  void deliver(std::uint32_t channel_id, std::shared_ptr<const std::vector<std::uint8_t>> cdr,
               std::uint64_t timestamp_ns) override {
    mailbox_->post([this, channel_id, cdr = std::move(cdr), timestamp_ns] {
      fanout(channel_id, cdr, timestamp_ns);
    });
  }

  void stop() override {
    if (stopping_.exchange(true)) return;
    mailbox_->post([this] { closeAll(); });
    mailbox_->close();
    if (thread_.joinable()) thread_.join();
  }

 private:
  // ConnectionHost, for the sessions (network thread).
  void send(const Hdl& hdl, const std::string& payload, bool binary) override {
    websocketpp::lib::error_code ec;
    server_.send(hdl, payload, binary ? Opcode::binary : Opcode::text, ec);
  }
  bool publish(std::size_t index, const std::vector<std::uint8_t>& cdr) override {
    return backend_.publish(index, cdr);
  }
  void want(Connection& connection, std::uint32_t channel_id) override {
    if (channel_users_[channel_id]++ == 0) {
      backend_.channelInUse(channel_id, true);
      return;
    }
    // A latched topic's reader exists already and will not deliver its sample again.
    const auto cached = latched_.find(channel_id);
    if (cached != latched_.end()) {
      sendData(connection, channel_id, *cached->second.first, cached->second.second);
    }
  }
  void release(std::uint32_t channel_id) override {
    auto it = channel_users_.find(channel_id);
    if (it == channel_users_.end()) return;
    if (--it->second == 0) {
      channel_users_.erase(it);
      latched_.erase(channel_id);
      backend_.channelInUse(channel_id, false);
    }
  }
  void callService(const Hdl& hdl, std::uint32_t service_id, std::uint32_t call_id,
                   const std::vector<std::uint8_t>& request) override;

  void sendData(Connection& c, std::uint32_t channel_id, const std::vector<std::uint8_t>& cdr,
                std::uint64_t timestamp_ns) {
    const auto subscription = c.session.subscriptionFor(channel_id);
    if (!subscription) return;
    websocketpp::lib::error_code ec;
    const auto con = server_.get_con_from_hdl(c.hdl, ec);
    if (ec) return;
    if (con->get_buffered_amount() > options_.send_buffer_limit_bytes) {
      ++c.dropped;
      if (!c.dropping) {
        c.dropping = true;
        const std::string line = "client " + c.peer + " is not keeping up: dropping messages (" +
                                 std::to_string(c.dropped) + " so far)";
        backend_.log(true, line);
        send(c.hdl, statusJson(StatusLevel::kWarning, line), false);
      }
      return;
    }
    c.dropping = false;
    const auto frame = messageDataFrame(*subscription, timestamp_ns, cdr.data(), cdr.size());
    con->send(frame.data(), frame.size(), Opcode::binary);
  }

  void fanout(std::uint32_t channel_id, const std::shared_ptr<const std::vector<std::uint8_t>>& cdr,
              std::uint64_t timestamp_ns) {
    if (channel_users_.count(channel_id) == 0) return;  // released while the sample travelled
    const RelayedTopic* topic = catalog_.topicByChannel(channel_id);
    if (topic != nullptr && topic->qos == TopicQos::kLatched) {
      latched_[channel_id] = {cdr, timestamp_ns};
    }
    for (auto& [hdl, connection] : connections_) {
      sendData(*connection, channel_id, *cdr, timestamp_ns);
    }
  }

  HttpRequest requestOf(const typename Server::connection_ptr& con) const {
    return {peerAddress(con->get_remote_endpoint()),
            con->get_request().get_method(),
            con->get_resource(),
            con->get_request_header("Authorization"),
            con->get_request_header("Cookie"),
            con->get_request_body()};
  }

  static void apply(const typename Server::connection_ptr& con, const HttpReply& reply) {
    con->set_status(static_cast<websocketpp::http::status_code::value>(reply.status));
    for (const auto& [name, value] : reply.headers) con->append_header(name, value);
    con->set_body(reply.body);
  }

  bool validate(const Hdl& hdl);

  void open(const Hdl& hdl) {
    ConnectionHost& host = *this;
    auto connection = std::make_unique<Connection>(host, catalog_, hdl);
    connection->peer = server_.get_con_from_hdl(hdl)->get_remote_endpoint();
    backend_.log(false, "client " + connection->peer + " connected");
    Connection& c = *connection;
    connections_.emplace(hdl, std::move(connection));
    connection_count_ = connections_.size();
    c.session.start(options_.server_name, session_id_);
  }

  void closed(const Hdl& hdl) {
    const auto it = connections_.find(hdl);
    if (it == connections_.end()) return;
    it->second->session.close();
    backend_.log(false, "client " + it->second->peer + " disconnected (" +
                            std::to_string(it->second->session.refusedMessages()) +
                            " messages refused)");
    connections_.erase(it);
    connection_count_ = connections_.size();
  }

  void message(const Hdl& hdl, const typename Server::message_ptr& msg) {
    const auto it = connections_.find(hdl);
    if (it == connections_.end()) return;
    ClientSession& session = it->second->session;
    const std::uint64_t refused_before = session.refusedMessages();
    const std::string& payload = msg->get_payload();
    if (msg->get_opcode() == Opcode::text) {
      session.onText(payload);
    } else {
      session.onBinary(reinterpret_cast<const std::uint8_t*>(payload.data()), payload.size());
    }
    if (session.refusedMessages() != refused_before) {
      backend_.log(true,
                   "client " + it->second->peer + ": refused a message: " + session.lastRefusal() +
                       " (" + std::to_string(session.refusedMessages()) + " so far)",
                   "refused " + it->second->peer);
    }
  }

  void http(const Hdl& hdl) {
    const auto con = server_.get_con_from_hdl(hdl);
    apply(con, pageReply(authenticator_, requestOf(con), options_, secure_, backend_));
  }

  void closeAll() {
    websocketpp::lib::error_code ec;
    server_.stop_listening(ec);
    for (auto& [hdl, connection] : connections_) {
      server_.close(hdl, websocketpp::close::status::going_away, "bridge shutting down", ec);
    }
    auto timer = std::make_shared<asio::steady_timer>(server_.get_io_service(), kCloseGrace);
    timer->async_wait([this, timer](const std::error_code&) { server_.stop(); });
  }

  const Catalog& catalog_;
  Backend& backend_;
  const ServerOptions options_;
  const bool secure_;
  Authenticator authenticator_;
  Server server_;
  std::shared_ptr<Mailbox> mailbox_ = std::make_shared<Mailbox>();
  std::map<Hdl, std::unique_ptr<Connection>, std::owner_less<Hdl>> connections_;
  std::map<std::uint32_t, int> channel_users_;
  std::map<std::uint32_t,
           std::pair<std::shared_ptr<const std::vector<std::uint8_t>>, std::uint64_t>>
      latched_;
  std::string session_id_;
  std::uint16_t port_ = 0;
  std::atomic<std::size_t> connection_count_{0};
  std::atomic<bool> stopping_{false};
  std::thread thread_;
};

template <typename Config>
bool ServerEngine<Config>::validate(const Hdl& hdl) {
  const auto con = server_.get_con_from_hdl(hdl);
  if (const auto refused = refusal(authenticator_, requestOf(con), backend_)) {
    apply(con, *refused);
    return false;
  }
  if (connections_.size() >= options_.max_clients) {
    backend_.log(true,
                 "refused a WebSocket client from " + con->get_remote_endpoint() + ": " +
                     std::to_string(options_.max_clients) + " clients connected (max_clients)",
                 "max_clients");
    apply(con, {503, {}, "too many clients\n"});
    return false;
  }
  const auto chosen = selectSubprotocol(con->get_requested_subprotocols());
  if (!chosen) {
    backend_.log(true, "refused a WebSocket client from " + con->get_remote_endpoint() +
                           ": it offers none of the subprotocols foxglove.websocket.v1, "
                           "foxglove.sdk.v1");
    apply(con, {400, {}, "expected subprotocol foxglove.websocket.v1 or foxglove.sdk.v1\n"});
    return false;
  }
  con->select_subprotocol(*chosen);
  return true;
}

template <typename Config>
void ServerEngine<Config>::callService(const Hdl& hdl, std::uint32_t service_id,
                                       std::uint32_t call_id,
                                       const std::vector<std::uint8_t>& request) {
  const auto index = catalog_.serviceIndex(service_id);
  if (!index) return;  // the session checked it
  auto answered = std::make_shared<bool>(false);
  auto timer = std::make_shared<asio::steady_timer>(
      server_.get_io_service(), std::chrono::milliseconds(options_.service_timeout_ms));
  const std::string name = catalog_.services()[*index].name;
  timer->async_wait([this, hdl, service_id, call_id, answered, name](const std::error_code& ec) {
    if (ec || *answered) return;
    *answered = true;
    send(hdl,
         serviceCallFailureJson(
             service_id, call_id,
             name + ": no reply within " + std::to_string(options_.service_timeout_ms) + " ms"),
         false);
  });
  std::weak_ptr<Mailbox> weak = mailbox_;
  backend_.callService(
      *index, request,
      [this, weak, hdl, service_id, call_id, answered, timer](
          std::optional<std::vector<std::uint8_t>> response, const std::string& error) {
        const auto box = weak.lock();
        if (!box) return;
        box->post([this, hdl, service_id, call_id, answered, timer, response, error] {
          if (*answered) return;
          *answered = true;
          timer->cancel();
          if (response) {
            const auto frame = serviceCallResponseFrame(service_id, call_id, "cdr", *response);
            send(hdl, std::string(frame.begin(), frame.end()), true);
          } else {
            send(hdl, serviceCallFailureJson(service_id, call_id, error), false);
          }
        });
      });
}

}  // namespace orchard_nav::bridge
