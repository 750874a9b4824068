#include "orchard_nav/bridge/bridge_node.hpp"

#include <fastdds/rtps/common/SerializedPayload.h>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>

#include "orchard_nav/bridge/bridge_settings.hpp"
#include "orchard_nav/bridge/catalog.hpp"
#include "orchard_nav/msgs/type_registry.hpp"
#include "orchard_nav/ros/raw_endpoint.hpp"
#include "orchard_nav/ros/schema_parameters.hpp"
#include "websocket_server.hpp"

#ifndef ORCHARD_NAV_WEB_ROOT
#define ORCHARD_NAV_WEB_ROOT ""
#endif

namespace orchard_nav::bridge {

namespace {

using Strings = std::vector<std::string>;

ros::Qos rosQos(TopicQos qos) {
  switch (qos) {
    case TopicQos::kBestEffort:
      return ros::Qos::sensorData();
    case TopicQos::kReliable:
      return ros::Qos::defaults();
    case TopicQos::kLatched:
      return ros::Qos::latched();
  }
  return ros::Qos::defaults();
}

std::vector<std::uint8_t> serialize(const std_srvs::srv::Trigger_Response& response) {
  std_srvs::srv::Trigger_ResponsePubSubType type;
  auto& r = const_cast<std_srvs::srv::Trigger_Response&>(response);
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&r)());
  if (!type.serialize(&r, &payload)) throw std::runtime_error("Trigger response: CDR failed");
  return {payload.data, payload.data + payload.length};
}

/// The built-in mission page: the source tree's web/mission when it exists (a build tree), else
/// <prefix>/share/orchard_nav/web/mission next to the installed executable; empty if neither.
std::string defaultWebRoot() {
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates = {ORCHARD_NAV_WEB_ROOT};
  char exe[4096];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof(exe) - 1);
  if (n > 0) {
    candidates.push_back(fs::path(std::string(exe, static_cast<std::size_t>(n))).parent_path() /
                         ".." / "share" / "orchard_nav" / "web" / "mission");
  }
  std::error_code ec;
  for (const fs::path& c : candidates) {
    if (!c.empty() && fs::exists(c / "index.html", ec)) return fs::weakly_canonical(c, ec).string();
  }
  return {};
}

std::uint64_t nowNs() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

}  // namespace

struct BridgeNode::Impl : Backend {
  Impl(ros::Context& context, ros::NodeOptions options) : node(context, std::move(options)) {}

  void declareParameters();
  void createEndpoints();

  // Backend, on the network thread.
  void channelInUse(std::uint32_t channel_id, bool in_use) override {
    node.executor().post([this, channel_id, in_use] { setRelay(channel_id, in_use); });
  }
  bool publish(std::size_t index, const std::vector<std::uint8_t>& cdr) override {
    return publishers.at(index)->publish(cdr.data(), cdr.size());
  }
  void callService(std::size_t index, const std::vector<std::uint8_t>&, ServiceDone done) override {
    // A Trigger request has no content: the client's bytes are not needed to form it.
    node.executor().post([this, index, done] {
      const auto& client = clients.at(index);
      const std::string& name = catalog->services().at(index).name;
      if (!client->serviceReady()) {
        done(std::nullopt, name + ": no server (is its node running?)");
        return;
      }
      const bool sent = client->asyncCall(
          std_srvs::srv::Trigger_Request(),
          [done](const std_srvs::srv::Trigger_Response& r) { done(serialize(r), ""); });
      if (!sent) done(std::nullopt, name + ": the request could not be written");
    });
  }
  void log(bool warning, const std::string& line, const std::string& throttle_key) override {
    const auto level = warning ? ros::LogLevel::kWarn : ros::LogLevel::kInfo;
    if (throttle_key.empty()) {
      node.logger().log(level, line);
    } else {
      node.logger().logThrottled(level, throttle_key, std::chrono::milliseconds(1000), line);
    }
  }

  // On the executor thread.
  void setRelay(std::uint32_t channel_id, bool in_use) {
    if (!in_use) {
      relays.erase(channel_id);
      return;
    }
    const RelayedTopic* topic = catalog->topicByChannel(channel_id);
    if (topic == nullptr || relays.count(channel_id) != 0) return;
    WebSocketServer* s = server.get();
    try {
      relays[channel_id] = std::make_unique<ros::RawSubscription>(
          node.context(), node.ns(), node.name(), ros::topicToDds(topic->channel.topic),
          topic->channel.schema_name, rosQos(topic->qos),
          [s, channel_id](const std::shared_ptr<const ros::SerializedMessage>& m) {
            const std::uint64_t stamp = m->source_timestamp_ns > 0
                                            ? static_cast<std::uint64_t>(m->source_timestamp_ns)
                                            : nowNs();
            s->deliver(channel_id, std::shared_ptr<const std::vector<std::uint8_t>>(m, &m->bytes),
                       stamp);
          });
    } catch (const std::exception& e) {
      node.logger().error("cannot subscribe " + topic->channel.topic + ": " + e.what());
    }
  }

  ros::Node node;
  BridgeParameters parameters;
  ServerOptions server_options;
  std::unique_ptr<Catalog> catalog;
  std::vector<std::unique_ptr<ros::RawPublisher>> publishers;
  std::vector<std::shared_ptr<ros::ServiceClient<ros::TriggerService>>> clients;
  std::map<std::uint32_t, std::unique_ptr<ros::RawSubscription>> relays;
  std::unique_ptr<WebSocketServer> server;  // last: stopped and destroyed first
};

namespace {

// The token of `auth_token_file` (surrounding whitespace dropped, as a secret file written
// with echo has a newline). @throws ros::ParameterError if unreadable or too weak.
std::string readToken(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ros::ParameterError("auth_token_file: cannot read '" + path + "'");
  std::string token((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto first = token.find_first_not_of(" \t\r\n");
  const auto last = token.find_last_not_of(" \t\r\n");
  token = first == std::string::npos ? "" : token.substr(first, last - first + 1);
  // Cookie-safe characters only: the mission page's login stores the token in a cookie.
  const bool safe = std::all_of(token.begin(), token.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '~' ||
           c == '-';
  });
  if (token.size() < 16 || !safe) {
    throw ros::ParameterError("auth_token_file: '" + path +
                              "' must hold a token of at least 16 characters from A-Z a-z 0-9 . _ "
                              "~ - (e.g. openssl rand -hex 24)");
  }
  return token;
}

}  // namespace

void BridgeNode::Impl::declareParameters() {
  BridgeSettings settings;
  ros::declareSchema(node.parameters(), bridgeSettingsSchema(), settings);
  try {
    validateBridgeSettings(settings);
  } catch (const parameters::ParameterValueError& e) {
    throw ros::ParameterError(node.fullyQualifiedName() + ": " + e.what());
  }
  server_options.port = static_cast<std::uint16_t>(settings.port);
  if (!settings.auth_token_file.empty()) {
    server_options.auth_token = readToken(settings.auth_token_file);
  }
  server_options.address = settings.address;
  if (server_options.address.empty()) {
    server_options.address = server_options.auth_token.empty() ? "127.0.0.1" : "0.0.0.0";
  }
  server_options.max_clients = static_cast<std::size_t>(settings.max_clients);
  server_options.tls_certificate_file = settings.tls_certificate_file;
  server_options.tls_private_key_file = settings.tls_private_key_file;
  parameters.topics = settings.topics;
  parameters.topic_types = settings.topic_types;
  parameters.topic_qos = settings.topic_qos;
  parameters.client_publish_topics = settings.client_publish_topics;
  parameters.client_publish_types = settings.client_publish_types;
  parameters.trigger_services = settings.trigger_services;
  parameters.max_message_bytes = static_cast<std::size_t>(settings.max_message_bytes);
  server_options.send_buffer_limit_bytes =
      static_cast<std::size_t>(settings.send_buffer_limit_bytes);
  server_options.service_timeout_ms =
      static_cast<std::uint32_t>(std::lround(1000.0 * settings.service_timeout));
  server_options.web_root = settings.web_root;
  if (server_options.web_root.empty()) {
    server_options.web_root = defaultWebRoot();
    if (server_options.web_root.empty()) {
      node.logger().warn(
          "no mission page found (web/mission of the source tree or "
          "share/orchard_nav/web/mission): set web_root; WebSocket clients work");
    }
  } else if (!std::filesystem::exists(server_options.web_root + "/index.html")) {
    throw ros::ParameterError(node.fullyQualifiedName() + ": web_root: '" +
                              server_options.web_root + "' has no index.html");
  }

  // Names as the graph sees them (remaps applied), so -r /odom:=/robot/odom works.
  for (auto* list :
       {&parameters.topics, &parameters.client_publish_topics, &parameters.trigger_services}) {
    for (std::string& name : *list) {
      if (!name.empty() && name[0] == '/') name = node.resolve(name);
    }
  }
  try {
    catalog = std::make_unique<Catalog>(parameters, msgs::builtinTypes());
  } catch (const std::invalid_argument& e) {
    throw ros::ParameterError(node.fullyQualifiedName() + ": " + e.what());
  }
}

void BridgeNode::Impl::createEndpoints() {
  for (const PublishableTopic& t : catalog->publishable()) {
    publishers.push_back(std::make_unique<ros::RawPublisher>(node.context(), node.ns(), node.name(),
                                                             ros::topicToDds(t.topic), t.type,
                                                             ros::Qos::latched()));
  }
  for (const ServiceInfo& s : catalog->services()) {
    clients.push_back(node.createClient<ros::TriggerService>(s.name));
  }
  try {
    server = std::make_unique<WebSocketServer>(*catalog, *this, server_options);
  } catch (const std::invalid_argument& e) {
    throw ros::ParameterError(node.fullyQualifiedName() + ": " + e.what());
  }
}

BridgeNode::BridgeNode(ros::Context& context, ros::NodeOptions options)
    : impl_(std::make_unique<Impl>(context, std::move(options))) {
  impl_->declareParameters();
  impl_->node.finishParameters();
  impl_->createEndpoints();
  const auto& c = *impl_->catalog;
  const ServerOptions& o = impl_->server_options;
  const bool tls = !o.tls_certificate_file.empty();
  if (!tls && !o.auth_token.empty() && o.address != "127.0.0.1" && o.address != "::1") {
    impl_->node.logger().warn(
        "the token and all data cross the network in clear: set tls_certificate_file and "
        "tls_private_key_file, or listen on loopback behind a TLS proxy or VPN");
  }
  impl_->node.logger().info(std::string("Foxglove WebSocket server on ") +
                            (tls ? "wss://" : "ws://") + o.address + ":" + std::to_string(port()) +
                            " (mission page " + (tls ? "https" : "http") +
                            "://<host>:" + std::to_string(port()) + "/ from " + o.web_root +
                            "): " + std::to_string(c.topics().size()) + " topics, " +
                            std::to_string(c.publishable().size()) + " client-publish topics, " +
                            std::to_string(c.services().size()) + " services");
}

BridgeNode::~BridgeNode() {
  onShutdown();
  impl_->relays.clear();  // no DDS callback reaches the server after this
}

std::uint16_t BridgeNode::port() const { return impl_->server->port(); }

void BridgeNode::onShutdown() {
  if (impl_->server) impl_->server->stop();
}

}  // namespace orchard_nav::bridge
