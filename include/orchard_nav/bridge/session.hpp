// One client connection's protocol state: its subscriptions and advertised client channels.
// It turns each client message into replies and into requests on SessionActions (subscribe a
// channel, publish bytes, call a service), and answers every bad message with a status message
// instead of throwing. Single-threaded: the server calls it from its network thread only.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "orchard_nav/bridge/catalog.hpp"

namespace orchard_nav::bridge {

/// What a session asks of the server around it.
class SessionActions {
 public:
  virtual ~SessionActions() = default;
  virtual void sendText(const std::string& text) = 0;
  virtual void sendBinary(std::vector<std::uint8_t> frame) = 0;
  /// This session now wants (or no longer wants) the messages of a relayed channel; called
  /// once per change, so the server can count sessions per channel.
  virtual void channelWanted(std::uint32_t channel_id) = 0;
  virtual void channelReleased(std::uint32_t channel_id) = 0;
  /// Publishes CDR bytes (with their encapsulation header) on Catalog::publishable()[index].
  /// @return false if the middleware refused the sample.
  virtual bool publish(std::size_t publishable_index, const std::vector<std::uint8_t>& cdr) = 0;
  /// Calls a service; the server later answers with serviceCallResponseFrame() or
  /// serviceCallFailureJson() through this session's sendBinary()/sendText().
  virtual void callService(std::uint32_t service_id, std::uint32_t call_id,
                           const std::vector<std::uint8_t>& request_cdr) = 0;
};

class ClientSession {
 public:
  /// @pre `catalog` and `actions` outlive the session.
  ClientSession(const Catalog& catalog, SessionActions& actions);

  /// Sends serverInfo, advertise (every relayed topic) and advertiseServices.
  void start(const std::string& server_name, const std::string& session_id);
  /// Handles one client message. Never throws for bad client input: it replies with a status
  /// (level error) naming what was wrong. A refused subscribe or advertise changes nothing (all
  /// entries or none); an unsubscribe or unadvertise applies its known ids and reports the first
  /// unknown one. A bad service call gets a serviceCallFailure with its ids instead.
  void onText(const std::string& text);
  void onBinary(const std::uint8_t* data, std::size_t size);
  /// Releases every channel this session holds (the connection closed).
  void close();

  /// The client's subscription id on a relayed channel, if it is subscribed.
  std::optional<std::uint32_t> subscriptionFor(std::uint32_t channel_id) const;
  /// Client messages refused so far (each answered with an error status).
  std::uint64_t refusedMessages() const { return refused_; }
  /// Why the last refused message was refused.
  const std::string& lastRefusal() const { return last_refusal_; }

 private:
  void refuse(const std::string& why);
  void handle(const Subscribe& m);
  void handle(const Unsubscribe& m);
  void handle(const ClientAdvertise& m);
  void handle(const ClientUnadvertise& m);
  void handle(const UnsupportedOp& m);
  void handle(const ClientMessageData& m);
  void handle(const ServiceCallRequest& m);

  struct ClientChannel {
    std::string topic;
    std::size_t publishable_index;
  };

  const Catalog& catalog_;
  SessionActions& actions_;
  std::map<std::uint32_t, std::uint32_t> subscriptions_;  ///< subscription id → channel id
  std::map<std::uint32_t, std::uint32_t> by_channel_;     ///< channel id → subscription id
  std::map<std::uint32_t, ClientChannel> client_channels_;
  std::uint64_t refused_ = 0;
  std::string last_refusal_;
};

}  // namespace orchard_nav::bridge
