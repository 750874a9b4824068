// The pieces of the network side that do not depend on the transport (ws:// or wss://): one
// client's Connection (its Foxglove session and send state) talking to its ConnectionHost (the
// server engine), and the Mailbox through which other threads post work to the network thread.
#pragma once

#include <asio/io_context.hpp>
#include <asio/post.hpp>
#include <websocketpp/common/connection_hdl.hpp>

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "orchard_nav/bridge/session.hpp"

namespace orchard_nav::bridge {

struct Connection;

/// What a connection needs from the server engine. Called on the network thread.
class ConnectionHost {
 public:
  virtual ~ConnectionHost() = default;
  virtual void send(const websocketpp::connection_hdl& hdl, const std::string& payload,
                    bool binary) = 0;
  virtual void want(Connection& connection, std::uint32_t channel_id) = 0;
  virtual void release(std::uint32_t channel_id) = 0;
  virtual bool publish(std::size_t index, const std::vector<std::uint8_t>& cdr) = 0;
  virtual void callService(const websocketpp::connection_hdl& hdl, std::uint32_t service_id,
                           std::uint32_t call_id, const std::vector<std::uint8_t>& request) = 0;
};

/// One WebSocket client: its session's actions go to the host.
struct Connection : SessionActions {
  Connection(ConnectionHost& h, const Catalog& catalog, websocketpp::connection_hdl handle)
      : host(h), hdl(std::move(handle)), session(catalog, *this) {}
  void sendText(const std::string& text) override { host.send(hdl, text, false); }
  void sendBinary(std::vector<std::uint8_t> frame) override {
    host.send(hdl, std::string(frame.begin(), frame.end()), true);
  }
  void channelWanted(std::uint32_t channel_id) override { host.want(*this, channel_id); }
  void channelReleased(std::uint32_t channel_id) override { host.release(channel_id); }
  bool publish(std::size_t index, const std::vector<std::uint8_t>& cdr) override {
    return host.publish(index, cdr);
  }
  void callService(std::uint32_t service_id, std::uint32_t call_id,
                   const std::vector<std::uint8_t>& request) override {
    host.callService(hdl, service_id, call_id, request);
  }

  ConnectionHost& host;
  websocketpp::connection_hdl hdl;
  ClientSession session;
  bool dropping = false;  ///< dropping message data since the send buffer is over its limit
  std::uint64_t dropped = 0;
  std::string peer;
};

/// Lets other threads post work to the network thread between open() and close().
class Mailbox {
 public:
  void open(asio::io_context& io) {
    std::lock_guard<std::mutex> lock(mutex_);
    io_ = &io;
  }
  void close() {
    std::lock_guard<std::mutex> lock(mutex_);
    io_ = nullptr;
  }
  template <typename F>
  void post(F&& work) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (io_ != nullptr) asio::post(*io_, std::forward<F>(work));
  }

 private:
  std::mutex mutex_;
  asio::io_context* io_ = nullptr;
};

}  // namespace orchard_nav::bridge
