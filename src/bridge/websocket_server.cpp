#include "websocket_server.hpp"

#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "orchard_nav/bridge/auth.hpp"
#include "orchard_nav/bridge/session.hpp"

namespace orchard_nav::bridge {

namespace {

using Server = websocketpp::server<websocketpp::config::asio>;
using Hdl = websocketpp::connection_hdl;
using Opcode = websocketpp::frame::opcode::value;

/// Hard cap on one client frame, as a multiple of max_message_bytes: websocketpp closes the
/// connection (1009, message too big) above it; below it the session answers with a status.
constexpr std::size_t kHardLimitFactor = 2;
/// The bridge waits this long for close handshakes before it stops the network loop.
constexpr std::chrono::milliseconds kCloseGrace{300};

std::string contentType(const std::string& path) {
  const auto ends = [&](const char* ext) {
    const std::string e = ext;
    return path.size() >= e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
  };
  if (ends(".html")) return "text/html; charset=utf-8";
  if (ends(".js") || ends(".mjs")) return "text/javascript; charset=utf-8";
  if (ends(".css")) return "text/css; charset=utf-8";
  if (ends(".json")) return "application/json";
  if (ends(".svg")) return "image/svg+xml";
  if (ends(".png")) return "image/png";
  return "application/octet-stream";
}

/// A request path that names a file below the web root: `/`, letters, digits, `_-.`, no `..`.
bool safePath(const std::string& path) {
  if (path.empty() || path[0] != '/' || path.find("..") != std::string::npos) return false;
  for (const char c : path) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '/' || c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

}  // namespace

/// Lets other threads post work to the network thread until stop().
struct Mailbox {
  std::mutex mutex;
  Server* server = nullptr;
  template <typename F>
  void post(F&& work) {
    std::lock_guard<std::mutex> lock(mutex);
    if (server != nullptr) asio::post(server->get_io_service(), std::forward<F>(work));
  }
};

struct WebSocketServer::Impl {
  struct Connection : SessionActions {
    Connection(Impl& i, Hdl h) : impl(i), hdl(std::move(h)), session(i.catalog, *this) {}
    void sendText(const std::string& text) override { impl.send(hdl, text, Opcode::text); }
    void sendBinary(std::vector<std::uint8_t> frame) override {
      impl.send(hdl, std::string(frame.begin(), frame.end()), Opcode::binary);
    }
    void channelWanted(std::uint32_t channel_id) override { impl.want(*this, channel_id); }
    void channelReleased(std::uint32_t channel_id) override { impl.release(channel_id); }
    bool publish(std::size_t index, const std::vector<std::uint8_t>& cdr) override {
      return impl.backend.publish(index, cdr);
    }
    void callService(std::uint32_t service_id, std::uint32_t call_id,
                     const std::vector<std::uint8_t>& request) override {
      impl.callService(hdl, service_id, call_id, request);
    }

    Impl& impl;
    Hdl hdl;
    ClientSession session;
    bool dropping = false;
    std::uint64_t dropped = 0;
    std::string peer;
  };

  Impl(const Catalog& c, Backend& b, ServerOptions o, std::atomic<std::size_t>& count)
      : catalog(c),
        backend(b),
        options(std::move(o)),
        connection_count(count),
        authenticator(options.auth_token) {}

  /// Whether the request carries the token; otherwise answers it (401, or 429 while its
  /// address is locked out) and logs the refusal, at most once per second and address.
  bool authorised(const Server::connection_ptr& con) {
    if (!authenticator.enabled()) return true;
    const std::string peer = peerAddress(con->get_remote_endpoint());
    const auto presented = presentedToken(con->get_request_header("Authorization"),
                                          con->get_resource(), con->get_request_header("Cookie"));
    const auto verdict = authenticator.check(peer, presented);
    if (verdict == Authenticator::Verdict::kAccepted) return true;
    con->append_header("Content-Type", "text/plain");
    if (verdict == Authenticator::Verdict::kLockedOut) {
      con->set_status(websocketpp::http::status_code::too_many_requests);
      con->set_body("too many failed attempts; try again later\n");
      backend.log(true, "refused " + peer + ": locked out after repeated wrong tokens",
                  "lockout " + peer);
      return false;
    }
    con->set_status(websocketpp::http::status_code::unauthorized);
    con->append_header("WWW-Authenticate", "Bearer");
    con->set_body(presented ? "wrong token\n" : "a token is needed\n");
    if (presented) {
      backend.log(true,
                  "refused " + peer + ": wrong token (" +
                      std::to_string(authenticator.failures(peer)) + " failed attempts)",
                  "auth " + peer);
    }
    return false;
  }

  void send(const Hdl& hdl, const std::string& payload, Opcode opcode) {
    websocketpp::lib::error_code ec;
    server.send(hdl, payload, opcode, ec);
  }

  void want(Connection& connection, std::uint32_t channel_id) {
    if (channel_users[channel_id]++ == 0) {
      backend.channelInUse(channel_id, true);
      return;
    }
    // A latched topic's reader exists already and will not deliver its sample again.
    const auto cached = latched.find(channel_id);
    if (cached != latched.end()) {
      sendData(connection, channel_id, *cached->second.first, cached->second.second);
    }
  }

  void release(std::uint32_t channel_id) {
    auto it = channel_users.find(channel_id);
    if (it == channel_users.end()) return;
    if (--it->second == 0) {
      channel_users.erase(it);
      latched.erase(channel_id);
      backend.channelInUse(channel_id, false);
    }
  }

  void sendData(Connection& c, std::uint32_t channel_id, const std::vector<std::uint8_t>& cdr,
                std::uint64_t timestamp_ns) {
    const auto subscription = c.session.subscriptionFor(channel_id);
    if (!subscription) return;
    websocketpp::lib::error_code ec;
    const auto con = server.get_con_from_hdl(c.hdl, ec);
    if (ec) return;
    if (con->get_buffered_amount() > options.send_buffer_limit_bytes) {
      ++c.dropped;
      if (!c.dropping) {
        c.dropping = true;
        const std::string line = "client " + c.peer + " is not keeping up: dropping messages (" +
                                 std::to_string(c.dropped) + " so far)";
        backend.log(true, line);
        send(c.hdl, statusJson(StatusLevel::kWarning, line), Opcode::text);
      }
      return;
    }
    c.dropping = false;
    const auto frame = messageDataFrame(*subscription, timestamp_ns, cdr.data(), cdr.size());
    con->send(frame.data(), frame.size(), Opcode::binary);
  }

  void fanout(std::uint32_t channel_id, const std::shared_ptr<const std::vector<std::uint8_t>>& cdr,
              std::uint64_t timestamp_ns) {
    if (channel_users.count(channel_id) == 0) return;  // released while the sample travelled
    const RelayedTopic* topic = catalog.topicByChannel(channel_id);
    if (topic != nullptr && topic->qos == TopicQos::kLatched) {
      latched[channel_id] = {cdr, timestamp_ns};
    }
    for (auto& [hdl, connection] : connections)
      sendData(*connection, channel_id, *cdr, timestamp_ns);
  }

  void callService(const Hdl& hdl, std::uint32_t service_id, std::uint32_t call_id,
                   const std::vector<std::uint8_t>& request) {
    const auto index = catalog.serviceIndex(service_id);
    if (!index) return;  // the session checked it
    auto answered = std::make_shared<bool>(false);
    auto timer = std::make_shared<asio::steady_timer>(
        server.get_io_service(), std::chrono::milliseconds(options.service_timeout_ms));
    const std::string name = catalog.services()[*index].name;
    timer->async_wait([this, hdl, service_id, call_id, answered, name](const std::error_code& ec) {
      if (ec || *answered) return;
      *answered = true;
      send(hdl,
           serviceCallFailureJson(
               service_id, call_id,
               name + ": no reply within " + std::to_string(options.service_timeout_ms) + " ms"),
           Opcode::text);
    });
    std::weak_ptr<Mailbox> weak = mailbox;
    backend.callService(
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
              send(hdl, std::string(frame.begin(), frame.end()), Opcode::binary);
            } else {
              send(hdl, serviceCallFailureJson(service_id, call_id, error), Opcode::text);
            }
          });
        });
  }

  bool validate(const Hdl& hdl) {
    const auto con = server.get_con_from_hdl(hdl);
    if (!authorised(con)) return false;
    if (connections.size() >= options.max_clients) {
      backend.log(true,
                  "refused a WebSocket client from " + con->get_remote_endpoint() + ": " +
                      std::to_string(options.max_clients) + " clients connected (max_clients)",
                  "max_clients");
      con->set_status(websocketpp::http::status_code::service_unavailable);
      con->set_body("too many clients\n");
      return false;
    }
    const auto chosen = selectSubprotocol(con->get_requested_subprotocols());
    if (!chosen) {
      backend.log(true, "refused a WebSocket client from " + con->get_remote_endpoint() +
                            ": it offers none of the subprotocols foxglove.websocket.v1, "
                            "foxglove.sdk.v1");
      con->set_status(websocketpp::http::status_code::bad_request);
      con->set_body("expected subprotocol foxglove.websocket.v1 or foxglove.sdk.v1\n");
      return false;
    }
    con->select_subprotocol(*chosen);
    return true;
  }

  void open(const Hdl& hdl) {
    auto connection = std::make_unique<Connection>(*this, hdl);
    connection->peer = server.get_con_from_hdl(hdl)->get_remote_endpoint();
    backend.log(false, "client " + connection->peer + " connected");
    Connection& c = *connection;
    connections.emplace(hdl, std::move(connection));
    connection_count = connections.size();
    c.session.start(options.server_name, session_id);
  }

  void closed(const Hdl& hdl) {
    const auto it = connections.find(hdl);
    if (it == connections.end()) return;
    it->second->session.close();
    backend.log(false, "client " + it->second->peer + " disconnected (" +
                           std::to_string(it->second->session.refusedMessages()) +
                           " messages refused)");
    connections.erase(it);
    connection_count = connections.size();
  }

  void message(const Hdl& hdl, const Server::message_ptr& msg) {
    const auto it = connections.find(hdl);
    if (it == connections.end()) return;
    ClientSession& session = it->second->session;
    const std::uint64_t refused_before = session.refusedMessages();
    const std::string& payload = msg->get_payload();
    if (msg->get_opcode() == Opcode::text) {
      session.onText(payload);
    } else {
      session.onBinary(reinterpret_cast<const std::uint8_t*>(payload.data()), payload.size());
    }
    if (session.refusedMessages() != refused_before) {
      backend.log(true,
                  "client " + it->second->peer + ": refused a message: " + session.lastRefusal() +
                      " (" + std::to_string(session.refusedMessages()) + " so far)",
                  "refused " + it->second->peer);
    }
  }

  // POST /login with `token=…`: the mission page's login. On success the token becomes an
  // HttpOnly, SameSite=Strict cookie, which the browser then sends with every page request and
  // with the page's WebSocket upgrade (same origin).
  void login(const Server::connection_ptr& con) {
    const std::string peer = peerAddress(con->get_remote_endpoint());
    const auto token = formToken(con->get_request_body());
    const auto verdict = authenticator.check(peer, token ? token : std::optional<std::string>(""));
    if (verdict == Authenticator::Verdict::kAccepted) {
      con->set_status(websocketpp::http::status_code::see_other);
      con->append_header("Location", "/");
      con->append_header("Set-Cookie",
                         "orchard_nav_token=" + *token + "; Path=/; HttpOnly; SameSite=Strict");
      backend.log(false, "mission page login from " + peer);
      return;
    }
    con->set_status(verdict == Authenticator::Verdict::kLockedOut
                        ? websocketpp::http::status_code::too_many_requests
                        : websocketpp::http::status_code::see_other);
    con->append_header("Location", "/login.html?failed=1");
    backend.log(true,
                "mission page login refused for " + peer + " (" +
                    std::to_string(authenticator.failures(peer)) + " failed attempts)",
                "auth " + peer);
  }

  void http(const Hdl& hdl) {
    const auto con = server.get_con_from_hdl(hdl);
    std::string path = con->get_resource();
    path = path.substr(0, path.find('?'));
    if (authenticator.enabled() && path == "/login" && con->get_request().get_method() == "POST") {
      login(con);
      return;
    }
    // The login page and what it needs are public; everything else needs the token.
    const bool is_public = path == "/login.html" || path == "/style.css" || path == "/favicon.svg";
    if (!is_public && !authorised(con)) {
      if (path == "/" || path == "/index.html") {
        con->set_status(websocketpp::http::status_code::see_other);
        con->append_header("Location", "/login.html");
      }
      return;
    }
    if (path == "/") path = "/index.html";
    std::ifstream file;
    if (!options.web_root.empty() && safePath(path)) {
      file.open(options.web_root + path, std::ios::binary);
    }
    if (!file) {
      con->set_status(websocketpp::http::status_code::not_found);
      con->append_header("Content-Type", "text/plain");
      con->set_body("not found: " + path + "\n");
      return;
    }
    std::ostringstream body;
    body << file.rdbuf();
    con->set_status(websocketpp::http::status_code::ok);
    con->append_header("Content-Type", contentType(path));
    con->append_header("Cache-Control", "no-cache");
    con->set_body(body.str());
  }

  void closeAll() {
    websocketpp::lib::error_code ec;
    server.stop_listening(ec);
    for (auto& [hdl, connection] : connections) {
      server.close(hdl, websocketpp::close::status::going_away, "bridge shutting down", ec);
    }
    auto timer = std::make_shared<asio::steady_timer>(server.get_io_service(), kCloseGrace);
    timer->async_wait([this, timer](const std::error_code&) { server.stop(); });
  }

  const Catalog& catalog;
  Backend& backend;
  ServerOptions options;
  std::atomic<std::size_t>& connection_count;
  Authenticator authenticator;
  Server server;
  std::shared_ptr<Mailbox> mailbox = std::make_shared<Mailbox>();
  std::map<Hdl, std::unique_ptr<Connection>, std::owner_less<Hdl>> connections;
  std::map<std::uint32_t, int> channel_users;
  std::map<std::uint32_t,
           std::pair<std::shared_ptr<const std::vector<std::uint8_t>>, std::uint64_t>>
      latched;
  std::string session_id;
  std::atomic<bool> stopping{false};
};

WebSocketServer::WebSocketServer(const Catalog& catalog, Backend& backend, ServerOptions options)
    : impl_(std::make_unique<Impl>(catalog, backend, std::move(options), connections_)) {
  Impl& i = *impl_;
  Server& s = i.server;
  s.clear_access_channels(websocketpp::log::alevel::all);
  s.clear_error_channels(websocketpp::log::elevel::all);
  s.init_asio();
  s.set_reuse_addr(true);
  s.set_max_message_size(kHardLimitFactor * catalog.maxMessageBytes());
  s.set_max_http_body_size(64 * 1024);
  s.set_validate_handler([&i](Hdl h) { return i.validate(h); });
  s.set_open_handler([&i](Hdl h) { i.open(h); });
  s.set_close_handler([&i](Hdl h) { i.closed(h); });
  s.set_fail_handler([&i](Hdl h) { i.closed(h); });
  s.set_message_handler([&i](Hdl h, Server::message_ptr m) { i.message(h, m); });
  s.set_http_handler([&i](Hdl h) { i.http(h); });

  std::error_code ec;
  const auto address = asio::ip::make_address(i.options.address, ec);
  if (ec) {
    throw std::invalid_argument("address: '" + i.options.address +
                                "' is not an IPv4 or IPv6 address");
  }
  websocketpp::lib::error_code listen_ec;
  s.listen(asio::ip::tcp::endpoint(address, i.options.port), listen_ec);
  if (listen_ec) {
    throw std::runtime_error("cannot listen on " + i.options.address + ":" +
                             std::to_string(i.options.port) + ": " + listen_ec.message());
  }
  port_ = s.get_local_endpoint(ec).port();
  s.start_accept(listen_ec);
  if (listen_ec) throw std::runtime_error("cannot accept connections: " + listen_ec.message());
  i.session_id = std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(
                                    std::chrono::system_clock::now().time_since_epoch())
                                    .count());
  {
    std::lock_guard<std::mutex> lock(i.mailbox->mutex);
    i.mailbox->server = &s;
  }
  thread_ = std::thread([&i] {
    // A handler that throws must not take the bridge down: log it and keep serving.
    while (true) {
      try {
        i.server.run();
        return;
      } catch (const std::exception& e) {
        i.backend.log(true, std::string("network thread: ") + e.what() + " (continuing)");
      }
    }
  });
}

WebSocketServer::~WebSocketServer() { stop(); }

void WebSocketServer::deliver(std::uint32_t channel_id,
                              std::shared_ptr<const std::vector<std::uint8_t>> cdr,
                              std::uint64_t timestamp_ns) {
  impl_->mailbox->post([impl = impl_.get(), channel_id, cdr = std::move(cdr), timestamp_ns] {
    impl->fanout(channel_id, cdr, timestamp_ns);
  });
}

void WebSocketServer::stop() {
  if (impl_->stopping.exchange(true)) return;
  impl_->mailbox->post([impl = impl_.get()] { impl->closeAll(); });
  {
    std::lock_guard<std::mutex> lock(impl_->mailbox->mutex);
    impl_->mailbox->server = nullptr;
  }
  if (thread_.joinable()) thread_.join();
}

}  // namespace orchard_nav::bridge
