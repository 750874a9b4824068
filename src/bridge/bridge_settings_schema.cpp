// The bridge node's schema. The lists' cross-checks (equal lengths, known types, no duplicates)
// are the Catalog's (BridgeParameters::validate), which also serves the core's own tests.
#include "orchard_nav/bridge/bridge_settings.hpp"

namespace orchard_nav::bridge {

const parameters::Schema<BridgeSettings>& bridgeSettingsSchema() {
  using namespace orchard_nav::parameters;
  using S = BridgeSettings;
  constexpr auto kRo = Mutability::kReadOnly;
  static const Schema<S> kSchema{
      "bridge",
      {
          field<&S::port>("port", "", closed(0, 65535), kRo,
                          "TCP port of the WebSocket and HTTP server; 0 = any free port (logged)"),
          field<&S::auth_token_file>(
              "auth_token_file", "", finite(), kRo,
              "file with the token clients must present (>= 16 of A-Z a-z 0-9 . _ ~ -); "
              "empty = no authentication (docs/security.md)"),
          field<&S::address>("address", "", finite(), kRo,
                             "interface address to listen on (0.0.0.0 all IPv4, :: all IPv6); "
                             "empty = 0.0.0.0 with auth_token_file, 127.0.0.1 without"),
          field<&S::max_clients>("max_clients", "", closed(1, 256), kRo,
                                 "WebSocket clients at once; one more gets HTTP 503"),
          field<&S::tls_certificate_file>(
              "tls_certificate_file", "", finite(), kRo,
              "PEM certificate (chain); with tls_private_key_file: wss:// and https:// only; "
              "empty = ws:// and http://"),
          field<&S::tls_private_key_file>("tls_private_key_file", "", finite(), kRo,
                                          "PEM private key of tls_certificate_file; both or "
                                          "neither"),
          array<&S::topics>("topics", "", finite(), std::nullopt, kRo,
                            "topics relayed to clients (a reader exists while one subscribes)"),
          array<&S::topic_types>("topic_types", "", finite(), std::nullopt, kRo,
                                 "ROS type (pkg/msg/Name) of each entry of topics"),
          choice<&S::topic_qos>("topic_qos", {"best_effort", "reliable", "latched"}, kRo,
                                "QoS of each entry of topics"),
          array<&S::client_publish_topics>("client_publish_topics", "", finite(), std::nullopt, kRo,
                                           "topics clients may publish (latched writers)"),
          array<&S::client_publish_types>("client_publish_types", "", finite(), std::nullopt, kRo,
                                          "ROS type of each entry of client_publish_topics"),
          array<&S::trigger_services>("trigger_services", "", finite(), std::nullopt, kRo,
                                      "std_srvs/srv/Trigger services clients may call"),
          field<&S::max_message_bytes>("max_message_bytes", "bytes", closed(1024, 268435456), kRo,
                                       "largest client message handled; larger: an error "
                                       "status, over twice this closes the connection"),
          field<&S::send_buffer_limit_bytes>("send_buffer_limit_bytes", "bytes",
                                             closed(1024, 1073741824), kRo,
                                             "per-client send backlog above which message data "
                                             "to that client is dropped"),
          field<&S::service_timeout>("service_timeout", "s", closed(0.1, 600), kRo,
                                     "a service call without a reply after this fails"),
          field<&S::web_root>("web_root", "", finite(), kRo,
                              "folder of the mission page (with index.html); empty = the "
                              "built-in one"),
      }};
  return kSchema;
}

void validateBridgeSettings(const BridgeSettings& s) {
  const auto& schema = bridgeSettingsSchema();
  schema.validate(s);
  if (s.tls_certificate_file.empty() != s.tls_private_key_file.empty()) {
    throw parameters::ParameterValueError(
        schema.scope, "tls_private_key_file",
        "set with tls_certificate_file: the two go together (both for TLS, or neither)",
        parameters::format(s.tls_private_key_file));
  }
}

}  // namespace orchard_nav::bridge
