// The Foxglove WebSocket protocol (v1, subprotocols `foxglove.websocket.v1` and
// `foxglove.sdk.v1`) as pure functions: the JSON and binary messages the server sends, and
// the parsing of what clients send. No sockets and no DDS here, so every byte is unit-tested.
// Binary integers are little endian, as the protocol specifies.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace orchard_nav::bridge {

/// The subprotocols we speak, in order of preference.
inline const std::vector<std::string>& supportedSubprotocols() {
  static const std::vector<std::string> kSubprotocols = {"foxglove.websocket.v1",
                                                         "foxglove.sdk.v1"};
  return kSubprotocols;
}
/// The first subprotocol the client offered that we speak, if any.
std::optional<std::string> selectSubprotocol(const std::vector<std::string>& offered);

/// A client message that cannot be understood; the message says why, for a status reply.
class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class StatusLevel { kInfo = 0, kWarning = 1, kError = 2 };

/// A server channel: one ROS topic, CDR-encoded, with its ros2msg schema.
struct ChannelInfo {
  std::uint32_t id = 0;
  std::string topic;        ///< ROS name, e.g. `/odom`
  std::string schema_name;  ///< ROS type, e.g. `nav_msgs/msg/Odometry`
  std::string schema;       ///< foxgloveRos2msgSchema() of the type
};

/// A service clients may call, with the ros2msg schemas of its request and response.
struct ServiceInfo {
  std::uint32_t id = 0;
  std::string name;  ///< ROS name, e.g. `/track_controller/start`
  std::string type;  ///< e.g. `std_srvs/srv/Trigger`
  std::string request_schema;
  std::string response_schema;
};

// ---- sent by the server (JSON text) ----

/// `serverInfo` with capabilities clientPublish and services and supportedEncodings [cdr].
std::string serverInfoJson(const std::string& name, const std::string& session_id);
/// `advertise` with `encoding: cdr` and `schemaEncoding: ros2msg` for each channel.
std::string advertiseJson(const std::vector<ChannelInfo>& channels);
/// `advertiseServices`, with both the `request`/`response` objects and the older
/// `requestSchema`/`responseSchema` strings (clients read one or the other).
std::string advertiseServicesJson(const std::vector<ServiceInfo>& services);
std::string statusJson(StatusLevel level, const std::string& message);
std::string serviceCallFailureJson(std::uint32_t service_id, std::uint32_t call_id,
                                   const std::string& message);

// ---- sent by the server (binary) ----

/// Message Data: 0x01, uint32 subscription id, uint64 receive timestamp [ns], payload.
std::vector<std::uint8_t> messageDataFrame(std::uint32_t subscription_id,
                                           std::uint64_t timestamp_ns, const std::uint8_t* payload,
                                           std::size_t size);
/// Service Call Response: 0x03, uint32 service id, uint32 call id, uint32 encoding length,
/// encoding, payload.
std::vector<std::uint8_t> serviceCallResponseFrame(std::uint32_t service_id, std::uint32_t call_id,
                                                   const std::string& encoding,
                                                   const std::vector<std::uint8_t>& payload);

// ---- sent by clients ----

struct Subscribe {
  struct Entry {
    std::uint32_t subscription_id;
    std::uint32_t channel_id;
  };
  std::vector<Entry> subscriptions;
};
struct Unsubscribe {
  std::vector<std::uint32_t> subscription_ids;
};
struct ClientAdvertise {
  struct Entry {
    std::uint32_t channel_id;
    std::string topic;
    std::string encoding;
    std::string schema_name;
  };
  std::vector<Entry> channels;
};
struct ClientUnadvertise {
  std::vector<std::uint32_t> channel_ids;
};
/// A JSON op this server does not implement (parameters, connection graph, assets, …): the
/// name, so the reply can say which one.
struct UnsupportedOp {
  std::string op;
};
using ClientText =
    std::variant<Subscribe, Unsubscribe, ClientAdvertise, ClientUnadvertise, UnsupportedOp>;

/// Client Message Data: 0x01, uint32 channel id, payload.
struct ClientMessageData {
  std::uint32_t channel_id;
  std::vector<std::uint8_t> payload;
};
/// Service Call Request: 0x02, uint32 service id, uint32 call id, uint32 encoding length,
/// encoding, payload.
struct ServiceCallRequest {
  std::uint32_t service_id;
  std::uint32_t call_id;
  std::string encoding;
  std::vector<std::uint8_t> payload;
};
using ClientBinary = std::variant<ClientMessageData, ServiceCallRequest>;

/// Parses a client text message. @throws ProtocolError for malformed JSON, a missing or
/// non-string `op`, or fields of the wrong type or range (ids must be uint32).
ClientText parseClientText(const std::string& text);
/// Parses a client binary message. @throws ProtocolError for an empty or truncated frame or an
/// unknown opcode.
ClientBinary parseClientBinary(const std::uint8_t* data, std::size_t size);

}  // namespace orchard_nav::bridge
