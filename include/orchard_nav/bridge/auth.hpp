// Authentication of the bridge's clients (no sockets here): a shared token, presented as
// `Authorization: Bearer <token>`, as the `token` query parameter of the WebSocket URL
// (the Foxglove app cannot set headers: `ws://robot:8765/?token=…`), or as the
// `orchard_nav_token` cookie the mission page's login sets. Tokens are compared in constant
// time; failed attempts are counted per client address and, past a limit, refused without
// being checked until a lockout expires.
#pragma once

#include <chrono>
#include <cstddef>
#include <map>
#include <optional>
#include <string>

namespace orchard_nav::bridge {

/// Compares two strings in time that depends on their lengths only, not on where they differ.
bool constantTimeEqual(const std::string& a, const std::string& b);

/// The credential a request carries, from (in this order) its Authorization header, the
/// `token` query parameter of `resource` (percent-decoded), or the `orchard_nav_token` cookie.
std::optional<std::string> presentedToken(const std::string& authorization_header,
                                          const std::string& resource,
                                          const std::string& cookie_header);

/// The token of a `token=…` form body (application/x-www-form-urlencoded), decoded.
std::optional<std::string> formToken(const std::string& body);

struct AuthPolicy {
  /// Failed attempts from one address within `window` after which it is locked out.
  int max_failures = 5;
  std::chrono::seconds window{60};
  /// How long a locked-out address is refused without its credential being checked.
  std::chrono::seconds lockout{60};
};

class Authenticator {
 public:
  enum class Verdict { kAccepted, kRejected, kLockedOut };
  using Clock = std::chrono::steady_clock;

  /// `token` empty: authentication off (every request accepted).
  /// @pre a non-empty token has at least 16 characters (checked by the node's parameters).
  Authenticator(std::string token, AuthPolicy policy = {});

  bool enabled() const { return !token_.empty(); }
  /// Checks one attempt from `peer_address`; a missing credential is rejected without
  /// counting as a failed attempt (the address only, no port: reconnecting from
  /// another port must not reset the count). Not thread-safe: the bridge's network thread
  /// calls it.
  Verdict check(const std::string& peer_address, const std::optional<std::string>& presented,
                Clock::time_point now = Clock::now());
  /// Failed attempts from this address in the current window.
  int failures(const std::string& peer_address) const;

 private:
  struct Record {
    int failures = 0;
    Clock::time_point window_start;
    Clock::time_point locked_until;
  };
  /// Addresses remembered at most (beyond, stale ones are forgotten first), so that guesses
  /// from many addresses cannot grow the bridge's memory without bound.
  static constexpr std::size_t kMaxRecords = 4096;
  void forgetOld(Clock::time_point now);

  std::string token_;
  AuthPolicy policy_;
  std::map<std::string, Record> records_;
};

/// "1.2.3.4" from websocketpp's remote endpoint text ("1.2.3.4:5678", "[::1]:5678").
std::string peerAddress(const std::string& remote_endpoint);

}  // namespace orchard_nav::bridge
