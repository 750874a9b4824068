#include <websocketpp/config/asio_no_tls.hpp>

#include "server_engine.hpp"

namespace orchard_nav::bridge {

std::unique_ptr<Engine> makePlainEngine(const Catalog& catalog, Backend& backend,
                                        ServerOptions options) {
  auto engine = std::make_unique<ServerEngine<websocketpp::config::asio>>(
      catalog, backend, std::move(options), false);
  engine->start();
  return engine;
}

}  // namespace orchard_nav::bridge
