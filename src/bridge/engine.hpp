// The transport-independent face of the bridge's websocketpp server (server_engine.hpp), so that
// WebSocketServer picks ws:// or wss:// at run time and only engine_tls.cpp sees OpenSSL.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "websocket_server.hpp"

namespace orchard_nav::bridge {

class Engine {
 public:
  virtual ~Engine() = default;
  virtual std::uint16_t port() const = 0;
  virtual std::size_t connectionCount() const = 0;
  virtual void deliver(std::uint32_t channel_id,
                       std::shared_ptr<const std::vector<std::uint8_t>> cdr,
                       std::uint64_t timestamp_ns) = 0;
  virtual void stop() = 0;
};

/// ws:// and http://, listening and running when it returns.
/// @throws std::invalid_argument (bad address), std::runtime_error (cannot bind).
std::unique_ptr<Engine> makePlainEngine(const Catalog& catalog, Backend& backend,
                                        ServerOptions options);

/// wss:// and https:// with options.tls_certificate_file and tls_private_key_file; TLS 1.2 or
/// newer only.
/// @throws std::invalid_argument when the certificate or key cannot be loaded or do not
/// match (the message names the file and OpenSSL's reason), as makePlainEngine otherwise.
std::unique_ptr<Engine> makeTlsEngine(const Catalog& catalog, Backend& backend,
                                      ServerOptions options);

}  // namespace orchard_nav::bridge
