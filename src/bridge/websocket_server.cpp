#include "websocket_server.hpp"

#include "engine.hpp"

namespace orchard_nav::bridge {

WebSocketServer::WebSocketServer(const Catalog& catalog, Backend& backend, ServerOptions options)
    : engine_(options.tls_certificate_file.empty()
                  ? makePlainEngine(catalog, backend, std::move(options))
                  : makeTlsEngine(catalog, backend, std::move(options))) {}

WebSocketServer::~WebSocketServer() { stop(); }

std::uint16_t WebSocketServer::port() const { return engine_->port(); }

std::size_t WebSocketServer::connectionCount() const { return engine_->connectionCount(); }

void WebSocketServer::deliver(std::uint32_t channel_id,
                              std::shared_ptr<const std::vector<std::uint8_t>> cdr,
                              std::uint64_t timestamp_ns) {
  engine_->deliver(channel_id, std::move(cdr), timestamp_ns);
}

void WebSocketServer::stop() { engine_->stop(); }

}  // namespace orchard_nav::bridge
