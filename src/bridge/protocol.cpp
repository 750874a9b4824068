#include "orchard_nav/bridge/protocol.hpp"

#include <algorithm>
#include <limits>
#include <nlohmann/json.hpp>

namespace orchard_nav::bridge {

using nlohmann::json;

namespace {

constexpr std::uint8_t kServerMessageData = 0x01;
constexpr std::uint8_t kServerServiceCallResponse = 0x03;
constexpr std::uint8_t kClientMessageData = 0x01;
constexpr std::uint8_t kClientServiceCallRequest = 0x02;

void putU32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
void putU64(std::vector<std::uint8_t>& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

/// Reads little-endian integers from a client frame, refusing to read past its end.
class Reader {
 public:
  Reader(const std::uint8_t* data, std::size_t size, const char* what)
      : data_(data), size_(size), what_(what) {}
  std::uint32_t u32(const char* field) {
    need(4, field);
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(data_[at_ + i]) << (8 * i);
    at_ += 4;
    return v;
  }
  std::string text(std::size_t n, const char* field) {
    need(n, field);
    std::string s(reinterpret_cast<const char*>(data_ + at_), n);
    at_ += n;
    return s;
  }
  std::vector<std::uint8_t> rest() const { return {data_ + at_, data_ + size_}; }

 private:
  void need(std::size_t n, const char* field) const {
    if (size_ - at_ < n) {
      throw ProtocolError(std::string(what_) + " frame of " + std::to_string(size_) +
                          " bytes is truncated at its " + field);
    }
  }
  const std::uint8_t* data_;
  std::size_t size_;
  const char* what_;
  std::size_t at_ = 1;  // after the opcode
};

/// A client value for an error message: numbers as written, anything else by its type (dumping
/// a client's deeply nested array could recurse without bound).
std::string describe(const json& v) {
  if (v.is_number()) return v.dump();
  return v.type_name();
}

const json& field(const json& object, const char* name, const std::string& where) {
  const auto it = object.find(name);
  if (it == object.end()) throw ProtocolError(where + ": missing field '" + name + "'");
  return *it;
}

std::uint32_t idField(const json& object, const char* name, const std::string& where) {
  const json& v = field(object, name, where);
  if (!v.is_number_integer() || v.get<std::int64_t>() < 0 ||
      v.get<std::int64_t>() > std::numeric_limits<std::uint32_t>::max()) {
    throw ProtocolError(where + ": '" + name + "' must be an integer in [0, 2^32), got " +
                        describe(v));
  }
  return v.get<std::uint32_t>();
}

std::string stringField(const json& object, const char* name, const std::string& where) {
  const json& v = field(object, name, where);
  if (!v.is_string()) throw ProtocolError(where + ": '" + name + "' must be a string");
  return v.get<std::string>();
}

const json& arrayField(const json& object, const char* name, const std::string& where) {
  const json& v = field(object, name, where);
  if (!v.is_array()) throw ProtocolError(where + ": '" + name + "' must be an array");
  return v;
}

std::vector<std::uint32_t> idArray(const json& object, const char* name, const std::string& op) {
  std::vector<std::uint32_t> ids;
  for (const json& v : arrayField(object, name, op)) {
    if (!v.is_number_integer() || v.get<std::int64_t>() < 0 ||
        v.get<std::int64_t>() > std::numeric_limits<std::uint32_t>::max()) {
      throw ProtocolError(op + ": every entry of '" + name +
                          "' must be an integer in [0, 2^32), got " + describe(v));
    }
    ids.push_back(v.get<std::uint32_t>());
  }
  return ids;
}

const json& objectEntry(const json& v, const std::string& where) {
  if (!v.is_object()) throw ProtocolError(where + " must be an object");
  return v;
}

}  // namespace

std::optional<std::string> selectSubprotocol(const std::vector<std::string>& offered) {
  for (const std::string& p : offered) {
    const auto& ours = supportedSubprotocols();
    if (std::find(ours.begin(), ours.end(), p) != ours.end()) return p;
  }
  return std::nullopt;
}

std::string serverInfoJson(const std::string& name, const std::string& session_id) {
  return json{{"op", "serverInfo"},
              {"name", name},
              {"capabilities", {"clientPublish", "services"}},
              {"supportedEncodings", {"cdr"}},
              // ros-foxglove-bridge sends this; the Foxglove app then offers ROS 2 types.
              {"metadata", {{"ROS_DISTRO", "jazzy"}}},
              {"sessionId", session_id}}
      .dump();
}

std::string advertiseJson(const std::vector<ChannelInfo>& channels) {
  json list = json::array();
  for (const ChannelInfo& c : channels) {
    list.push_back({{"id", c.id},
                    {"topic", c.topic},
                    {"encoding", "cdr"},
                    {"schemaName", c.schema_name},
                    {"schema", c.schema},
                    {"schemaEncoding", "ros2msg"}});
  }
  return json{{"op", "advertise"}, {"channels", list}}.dump();
}

std::string advertiseServicesJson(const std::vector<ServiceInfo>& services) {
  json list = json::array();
  for (const ServiceInfo& s : services) {
    const auto part = [&](const char* suffix, const std::string& schema) {
      return json{{"encoding", "cdr"},
                  {"schemaName", s.type + suffix},
                  {"schemaEncoding", "ros2msg"},
                  {"schema", schema}};
    };
    list.push_back({{"id", s.id},
                    {"name", s.name},
                    {"type", s.type},
                    {"request", part("_Request", s.request_schema)},
                    {"response", part("_Response", s.response_schema)},
                    {"requestSchema", s.request_schema},
                    {"responseSchema", s.response_schema}});
  }
  return json{{"op", "advertiseServices"}, {"services", list}}.dump();
}

std::string statusJson(StatusLevel level, const std::string& message) {
  // dump() with replacement: a message quoting bad client bytes must still be valid UTF-8.
  return json{{"op", "status"}, {"level", static_cast<int>(level)}, {"message", message}}.dump(
      -1, ' ', false, json::error_handler_t::replace);
}

std::string serviceCallFailureJson(std::uint32_t service_id, std::uint32_t call_id,
                                   const std::string& message) {
  return json{{"op", "serviceCallFailure"},
              {"serviceId", service_id},
              {"callId", call_id},
              {"message", message}}
      .dump(-1, ' ', false, json::error_handler_t::replace);
}

std::vector<std::uint8_t> messageDataFrame(std::uint32_t subscription_id,
                                           std::uint64_t timestamp_ns, const std::uint8_t* payload,
                                           std::size_t size) {
  std::vector<std::uint8_t> out;
  out.reserve(1 + 4 + 8 + size);
  out.push_back(kServerMessageData);
  putU32(out, subscription_id);
  putU64(out, timestamp_ns);
  out.insert(out.end(), payload, payload + size);
  return out;
}

std::vector<std::uint8_t> serviceCallResponseFrame(std::uint32_t service_id, std::uint32_t call_id,
                                                   const std::string& encoding,
                                                   const std::vector<std::uint8_t>& payload) {
  std::vector<std::uint8_t> out;
  out.reserve(1 + 12 + encoding.size() + payload.size());
  out.push_back(kServerServiceCallResponse);
  putU32(out, service_id);
  putU32(out, call_id);
  putU32(out, static_cast<std::uint32_t>(encoding.size()));
  out.insert(out.end(), encoding.begin(), encoding.end());
  out.insert(out.end(), payload.begin(), payload.end());
  return out;
}

ClientText parseClientText(const std::string& text) {
  json message;
  try {
    message = json::parse(text);
  } catch (const json::parse_error& e) {
    throw ProtocolError(std::string("malformed JSON: ") + e.what());
  }
  if (!message.is_object()) throw ProtocolError("a text message must be a JSON object");
  const std::string op = stringField(message, "op", "message");
  if (op == "subscribe") {
    Subscribe s;
    for (const json& e : arrayField(message, "subscriptions", op)) {
      const json& entry = objectEntry(e, "subscribe: each subscription");
      s.subscriptions.push_back(
          {idField(entry, "id", "subscribe"), idField(entry, "channelId", "subscribe")});
    }
    return s;
  }
  if (op == "unsubscribe") return Unsubscribe{idArray(message, "subscriptionIds", op)};
  if (op == "advertise") {
    ClientAdvertise a;
    for (const json& e : arrayField(message, "channels", op)) {
      const json& entry = objectEntry(e, "advertise: each channel");
      a.channels.push_back({idField(entry, "id", "advertise"),
                            stringField(entry, "topic", "advertise"),
                            stringField(entry, "encoding", "advertise"),
                            stringField(entry, "schemaName", "advertise")});
    }
    return a;
  }
  if (op == "unadvertise") return ClientUnadvertise{idArray(message, "channelIds", op)};
  return UnsupportedOp{op};
}

ClientBinary parseClientBinary(const std::uint8_t* data, std::size_t size) {
  if (size == 0) throw ProtocolError("empty binary message (no opcode)");
  if (data[0] == kClientMessageData) {
    Reader r(data, size, "client message data");
    ClientMessageData m;
    m.channel_id = r.u32("channel id");
    m.payload = r.rest();
    return m;
  }
  if (data[0] == kClientServiceCallRequest) {
    Reader r(data, size, "service call request");
    ServiceCallRequest m;
    m.service_id = r.u32("service id");
    m.call_id = r.u32("call id");
    const std::uint32_t n = r.u32("encoding length");
    m.encoding = r.text(n, "encoding");
    m.payload = r.rest();
    return m;
  }
  throw ProtocolError("unknown binary opcode " + std::to_string(data[0]) +
                      " (expected 1 message data or 2 service call request)");
}

}  // namespace orchard_nav::bridge
