#include "orchard_nav/bridge/catalog.hpp"

#include <set>
#include <stdexcept>

namespace orchard_nav::bridge {

namespace {

constexpr const char* kTrigger = "std_srvs/srv/Trigger";
constexpr std::size_t kMinMessageBytes = 1024;
constexpr std::size_t kMaxMessageBytes = 256u * 1024u * 1024u;

void checkName(const std::string& field, const std::string& name) {
  if (name.size() < 2 || name[0] != '/' || name.back() == '/' ||
      name.find("//") != std::string::npos) {
    throw std::invalid_argument(field + ": '" + name +
                                "' is not an absolute ROS name (expected e.g. /odom)");
  }
}

void checkUnique(const std::string& field, const std::vector<std::string>& names) {
  std::set<std::string> seen;
  for (const std::string& n : names) {
    checkName(field, n);
    if (!seen.insert(n).second)
      throw std::invalid_argument(field + ": '" + n + "' is listed twice");
  }
}

void checkTypes(const std::string& field, const std::vector<std::string>& types,
                const msgs::TypeRegistry& registry) {
  for (const std::string& t : types) {
    if (!registry.hasMessage(t)) {
      throw std::invalid_argument(field + ": '" + t +
                                  "' is not a known message type (expected pkg/msg/Name of idl/)");
    }
  }
}

void checkSameLength(const std::string& a, std::size_t na, const std::string& b, std::size_t nb) {
  if (na != nb) {
    throw std::invalid_argument(b + " has " + std::to_string(nb) + " entries but " + a + " has " +
                                std::to_string(na) + ": expected one per topic");
  }
}

}  // namespace

std::string foxgloveRos2msgSchema(const msgs::TypeRegistry& types, const std::string& type_name) {
  return types.ros2msgDefinition(type_name);
}

TopicQos topicQosFromString(const std::string& name) {
  if (name == "best_effort") return TopicQos::kBestEffort;
  if (name == "reliable") return TopicQos::kReliable;
  if (name == "latched") return TopicQos::kLatched;
  throw std::invalid_argument("'" + name +
                              "' is not a QoS (expected best_effort, reliable or latched)");
}

std::string toString(TopicQos qos) {
  switch (qos) {
    case TopicQos::kBestEffort:
      return "best_effort";
    case TopicQos::kReliable:
      return "reliable";
    case TopicQos::kLatched:
      return "latched";
  }
  return "?";
}

void BridgeParameters::validate(const msgs::TypeRegistry& types) const {
  checkUnique("topics", topics);
  checkSameLength("topics", topics.size(), "topic_types", topic_types.size());
  checkSameLength("topics", topics.size(), "topic_qos", topic_qos.size());
  checkTypes("topic_types", topic_types, types);
  for (const std::string& q : topic_qos) {
    try {
      topicQosFromString(q);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("topic_qos: ") + e.what());
    }
  }
  checkUnique("client_publish_topics", client_publish_topics);
  checkSameLength("client_publish_topics", client_publish_topics.size(), "client_publish_types",
                  client_publish_types.size());
  checkTypes("client_publish_types", client_publish_types, types);
  checkUnique("trigger_services", trigger_services);
  if (max_message_bytes < kMinMessageBytes || max_message_bytes > kMaxMessageBytes) {
    throw std::invalid_argument("max_message_bytes: " + std::to_string(max_message_bytes) +
                                " is outside [1024, 268435456]");
  }
}

Catalog::Catalog(const BridgeParameters& p, const msgs::TypeRegistry& types)
    : max_message_bytes_(p.max_message_bytes), types_(&types) {
  p.validate(types);
  for (std::size_t i = 0; i < p.topics.size(); ++i) {
    ChannelInfo c{static_cast<std::uint32_t>(i + 1), p.topics[i], p.topic_types[i],
                  foxgloveRos2msgSchema(types, p.topic_types[i])};
    topics_.push_back({c, topicQosFromString(p.topic_qos[i])});
  }
  for (std::size_t i = 0; i < p.client_publish_topics.size(); ++i) {
    publishable_.push_back({p.client_publish_topics[i], p.client_publish_types[i]});
  }
  for (std::size_t i = 0; i < p.trigger_services.size(); ++i) {
    services_.push_back({static_cast<std::uint32_t>(i + 1), p.trigger_services[i], kTrigger,
                         foxgloveRos2msgSchema(types, std::string(kTrigger) + "_Request"),
                         foxgloveRos2msgSchema(types, std::string(kTrigger) + "_Response")});
  }
}

std::vector<ChannelInfo> Catalog::channels() const {
  std::vector<ChannelInfo> out;
  for (const RelayedTopic& t : topics_) out.push_back(t.channel);
  return out;
}

const RelayedTopic* Catalog::topicByChannel(std::uint32_t channel_id) const {
  if (channel_id == 0 || channel_id > topics_.size()) return nullptr;
  return &topics_[channel_id - 1];
}

std::optional<std::size_t> Catalog::publishableIndex(const std::string& topic) const {
  for (std::size_t i = 0; i < publishable_.size(); ++i) {
    if (publishable_[i].topic == topic) return i;
  }
  return std::nullopt;
}

std::optional<std::size_t> Catalog::serviceIndex(std::uint32_t service_id) const {
  if (service_id == 0 || service_id > services_.size()) return std::nullopt;
  return service_id - 1;
}

}  // namespace orchard_nav::bridge
