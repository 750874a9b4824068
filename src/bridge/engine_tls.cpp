#include <websocketpp/config/asio.hpp>

#include "server_engine.hpp"

namespace orchard_nav::bridge {
namespace {

using TlsContext = asio::ssl::context;

/// websocketpp's TLS server config with a shorter TLS shutdown: a client that closes without
/// answering the bridge's close_notify (browsers and node's ws do) is otherwise kept for the
/// default 5 s, still counted against max_clients and holding its relays.
struct TlsConfig : websocketpp::config::asio_tls {
  using type = TlsConfig;
  using base = websocketpp::config::asio_tls;
  struct transport_config : base::transport_config {
    static const long timeout_socket_shutdown = 500;  ///< [ms]
  };
  using transport_type = websocketpp::transport::asio::endpoint<transport_config>;
};

/// One context for every connection, loaded once so that a bad file stops the bridge at start
/// instead of failing each handshake. OpenSSL checks that the key is the certificate's when it
/// loads the key after the certificate.
std::shared_ptr<TlsContext> loadContext(const ServerOptions& options) {
  auto context = std::make_shared<TlsContext>(TlsContext::tls_server);
  context->set_options(TlsContext::default_workarounds | TlsContext::no_sslv2 |
                       TlsContext::no_sslv3 | TlsContext::no_tlsv1 | TlsContext::no_tlsv1_1 |
                       TlsContext::single_dh_use);
  std::error_code ec;
  context->use_certificate_chain_file(options.tls_certificate_file, ec);
  if (ec) {
    throw std::invalid_argument("tls_certificate_file: cannot load '" +
                                options.tls_certificate_file +
                                "' (a PEM certificate chain): " + ec.message());
  }
  context->use_private_key_file(options.tls_private_key_file, TlsContext::pem, ec);
  if (ec) {
    throw std::invalid_argument("tls_private_key_file: cannot load '" +
                                options.tls_private_key_file +
                                "' (a PEM private key): " + ec.message());
  }
  return context;
}

}  // namespace

std::unique_ptr<Engine> makeTlsEngine(const Catalog& catalog, Backend& backend,
                                      ServerOptions options) {
  const auto context = loadContext(options);
  auto engine =
      std::make_unique<ServerEngine<TlsConfig>>(catalog, backend, std::move(options), true);
  engine->transport().set_tls_init_handler(
      [context](websocketpp::connection_hdl) { return context; });
  engine->start();
  return engine;
}

}  // namespace orchard_nav::bridge
