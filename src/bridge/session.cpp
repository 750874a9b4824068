#include "orchard_nav/bridge/session.hpp"

#include <set>

#include "orchard_nav/bridge/cdr_check.hpp"

namespace orchard_nav::bridge {

namespace {

/// `pkg/Name` (ROS 1 style, as some clients name ROS 2 types) → `pkg/msg/Name`.
std::string withMsgNamespace(const std::string& type) {
  const auto first = type.find('/');
  if (first == std::string::npos || type.find('/', first + 1) != std::string::npos) return type;
  return type.substr(0, first) + "/msg" + type.substr(first);
}

}  // namespace

ClientSession::ClientSession(const Catalog& catalog, SessionActions& actions)
    : catalog_(catalog), actions_(actions) {}

void ClientSession::start(const std::string& server_name, const std::string& session_id) {
  actions_.sendText(serverInfoJson(server_name, session_id));
  actions_.sendText(advertiseJson(catalog_.channels()));
  actions_.sendText(advertiseServicesJson(catalog_.services()));
}

void ClientSession::refuse(const std::string& why) {
  ++refused_;
  last_refusal_ = why;
  actions_.sendText(statusJson(StatusLevel::kError, why));
}

void ClientSession::onText(const std::string& text) {
  if (text.size() > catalog_.maxMessageBytes()) {
    refuse("text message of " + std::to_string(text.size()) + " bytes exceeds max_message_bytes " +
           std::to_string(catalog_.maxMessageBytes()) + ": ignored");
    return;
  }
  try {
    std::visit([this](const auto& m) { handle(m); }, parseClientText(text));
  } catch (const ProtocolError& e) {
    refuse(e.what());
  }
}

void ClientSession::onBinary(const std::uint8_t* data, std::size_t size) {
  if (size > catalog_.maxMessageBytes()) {
    refuse("binary message of " + std::to_string(size) + " bytes exceeds max_message_bytes " +
           std::to_string(catalog_.maxMessageBytes()) + ": ignored");
    return;
  }
  try {
    std::visit([this](const auto& m) { handle(m); }, parseClientBinary(data, size));
  } catch (const ProtocolError& e) {
    refuse(e.what());
  }
}

void ClientSession::handle(const Subscribe& m) {
  // All or nothing: check every entry before changing anything.
  std::set<std::uint32_t> new_ids, new_channels;
  for (const auto& s : m.subscriptions) {
    if (catalog_.topicByChannel(s.channel_id) == nullptr) {
      throw ProtocolError("subscribe: unknown channel id " + std::to_string(s.channel_id));
    }
    if (subscriptions_.count(s.subscription_id) != 0 || !new_ids.insert(s.subscription_id).second) {
      throw ProtocolError("subscribe: subscription id " + std::to_string(s.subscription_id) +
                          " is already in use");
    }
    if (by_channel_.count(s.channel_id) != 0 || !new_channels.insert(s.channel_id).second) {
      throw ProtocolError("subscribe: already subscribed to channel " +
                          std::to_string(s.channel_id) + " (one subscription per channel)");
    }
  }
  for (const auto& s : m.subscriptions) {
    subscriptions_[s.subscription_id] = s.channel_id;
    by_channel_[s.channel_id] = s.subscription_id;
    actions_.channelWanted(s.channel_id);
  }
}

void ClientSession::handle(const Unsubscribe& m) {
  std::vector<std::uint32_t> unknown;
  for (const std::uint32_t id : m.subscription_ids) {
    const auto it = subscriptions_.find(id);
    if (it == subscriptions_.end()) {
      unknown.push_back(id);
      continue;
    }
    const std::uint32_t channel = it->second;
    subscriptions_.erase(it);
    by_channel_.erase(channel);
    actions_.channelReleased(channel);
  }
  if (!unknown.empty()) {
    throw ProtocolError("unsubscribe: unknown subscription id " + std::to_string(unknown.front()));
  }
}

void ClientSession::handle(const ClientAdvertise& m) {
  std::map<std::uint32_t, ClientChannel> accepted;
  for (const auto& c : m.channels) {
    if (client_channels_.count(c.channel_id) != 0 || accepted.count(c.channel_id) != 0) {
      throw ProtocolError("advertise: client channel id " + std::to_string(c.channel_id) +
                          " is already advertised");
    }
    const auto index = catalog_.publishableIndex(c.topic);
    if (!index) {
      throw ProtocolError("advertise: clients may not publish " + c.topic +
                          " (see client_publish_topics)");
    }
    const PublishableTopic& allowed = catalog_.publishable()[*index];
    if (c.encoding != "cdr") {
      throw ProtocolError("advertise: " + c.topic + ": encoding '" + c.encoding +
                          "' is not supported (expected cdr)");
    }
    if (withMsgNamespace(c.schema_name) != allowed.type) {
      throw ProtocolError("advertise: " + c.topic + " has type " + allowed.type + ", not '" +
                          c.schema_name + "'");
    }
    accepted[c.channel_id] = {c.topic, *index};
  }
  client_channels_.insert(accepted.begin(), accepted.end());
}

void ClientSession::handle(const ClientUnadvertise& m) {
  std::vector<std::uint32_t> unknown;
  for (const std::uint32_t id : m.channel_ids) {
    if (client_channels_.erase(id) == 0) unknown.push_back(id);
  }
  if (!unknown.empty()) {
    throw ProtocolError("unadvertise: unknown client channel id " +
                        std::to_string(unknown.front()));
  }
}

void ClientSession::handle(const UnsupportedOp& m) {
  throw ProtocolError("unsupported op '" + m.op +
                      "' (this server implements subscribe, unsubscribe, advertise, unadvertise "
                      "and service calls)");
}

void ClientSession::handle(const ClientMessageData& m) {
  const auto it = client_channels_.find(m.channel_id);
  if (it == client_channels_.end()) {
    throw ProtocolError("message data on client channel " + std::to_string(m.channel_id) +
                        ", which was not advertised");
  }
  const std::string& type = catalog_.publishable()[it->second.publishable_index].type;
  if (const std::string problem =
          cdrProblem(catalog_.types(), type, m.payload.data(), m.payload.size());
      !problem.empty()) {
    throw ProtocolError("message data for " + it->second.topic + " is not a valid " + type + ": " +
                        problem);
  }
  if (!actions_.publish(it->second.publishable_index, m.payload)) {
    actions_.sendText(
        statusJson(StatusLevel::kWarning, "publishing on " + it->second.topic + " failed in DDS"));
  }
}

void ClientSession::handle(const ServiceCallRequest& m) {
  if (!catalog_.serviceIndex(m.service_id)) {
    actions_.sendText(serviceCallFailureJson(m.service_id, m.call_id,
                                             "unknown service id " + std::to_string(m.service_id)));
    ++refused_;
    return;
  }
  if (m.encoding != "cdr") {
    last_refusal_ = "encoding '" + m.encoding + "' is not supported (expected cdr)";
    actions_.sendText(serviceCallFailureJson(m.service_id, m.call_id, last_refusal_));
    ++refused_;
    return;
  }
  actions_.callService(m.service_id, m.call_id, m.payload);
}

void ClientSession::close() {
  for (const auto& [subscription, channel] : subscriptions_) actions_.channelReleased(channel);
  subscriptions_.clear();
  by_channel_.clear();
  client_channels_.clear();
}

std::optional<std::uint32_t> ClientSession::subscriptionFor(std::uint32_t channel_id) const {
  const auto it = by_channel_.find(channel_id);
  if (it == by_channel_.end()) return std::nullopt;
  return it->second;
}

}  // namespace orchard_nav::bridge
