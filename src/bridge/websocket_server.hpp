// The network side of the bridge: a websocketpp server (standalone asio, one network thread)
// that speaks the Foxglove protocol through one ClientSession per connection and serves the
// mission page's files on the same port, over ws:// and http://, or wss:// and https:// when
// given a certificate and key (server_engine.hpp, engine_tls.cpp). It knows nothing of DDS:
// relayed messages come in through deliver(), and what sessions ask for goes out through
// Backend.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "orchard_nav/bridge/catalog.hpp"

namespace orchard_nav::bridge {

struct ServerOptions {
  std::string address = "127.0.0.1";  ///< interface to listen on
  std::uint16_t port = 8765;          ///< 0: any free port (see WebSocketServer::port())
  std::string web_root;               ///< folder served over HTTP; empty: no HTTP files
  std::string server_name = "orchard_nav_bridge";
  /// Messages waiting in one client's send buffer above which new message data for it is
  /// dropped (a slow client must not grow the bridge's memory without bound) [bytes].
  std::size_t send_buffer_limit_bytes = 16u * 1024u * 1024u;
  /// A service call without a reply after this long gets a serviceCallFailure [ms].
  std::uint32_t service_timeout_ms = 5000;
  /// Shared token clients must present (auth.hpp); empty: no authentication.
  std::string auth_token;
  /// WebSocket clients at once; one more gets HTTP 503 on its upgrade.
  std::size_t max_clients = 8;
  /// PEM certificate chain and private key: both set, the server speaks TLS only (wss://,
  /// https://); both empty, plain ws:// and http://.
  std::string tls_certificate_file;
  std::string tls_private_key_file;
};

/// What the server needs from the DDS side. Called on the network thread.
class Backend {
 public:
  virtual ~Backend() = default;
  /// The first client subscribed to a relayed channel (in_use) or the last one left.
  virtual void channelInUse(std::uint32_t channel_id, bool in_use) = 0;
  virtual bool publish(std::size_t publishable_index, const std::vector<std::uint8_t>& cdr) = 0;
  /// Calls Catalog::services()[index]; `done` (callable from any thread, at most once) gets
  /// the CDR response, or no response and the reason.
  using ServiceDone =
      std::function<void(std::optional<std::vector<std::uint8_t>>, const std::string& error)>;
  virtual void callService(std::size_t service_index, const std::vector<std::uint8_t>& request,
                           ServiceDone done) = 0;
  /// A line for the node's log (connections, refused messages, dropped data); with a
  /// `throttle_key`, at most one line per key and second.
  virtual void log(bool warning, const std::string& line, const std::string& throttle_key = "") = 0;
};

class Engine;

class WebSocketServer {
 public:
  /// Binds and starts the network thread.
  /// @throws std::invalid_argument for a bad address or unusable TLS files,
  /// std::runtime_error if the address cannot be bound (e.g. port in use).
  WebSocketServer(const Catalog& catalog, Backend& backend, ServerOptions options);
  /// stop(), then frees everything.
  ~WebSocketServer();
  WebSocketServer(const WebSocketServer&) = delete;
  WebSocketServer& operator=(const WebSocketServer&) = delete;

  /// The port actually bound.
  std::uint16_t port() const;
  /// Forwards one message of a relayed channel to every client subscribed to it. Thread-safe
  /// (called from DDS listener threads); the bytes are shared, not copied per client.
  void deliver(std::uint32_t channel_id, std::shared_ptr<const std::vector<std::uint8_t>> cdr,
               std::uint64_t timestamp_ns);
  /// Closes every connection, stops listening and joins the network thread. Idempotent.
  void stop();

  std::size_t connectionCount() const;

 private:
  std::unique_ptr<Engine> engine_;
};

}  // namespace orchard_nav::bridge
