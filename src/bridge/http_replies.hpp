// What the bridge answers to plain HTTP requests (the mission page's files and its login) and to
// requests that lack valid credentials, as data: the websocketpp server (server_engine.hpp)
// copies a reply onto its connection. No sockets here, so the same code serves http:// and
// https://.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "orchard_nav/bridge/auth.hpp"
#include "websocket_server.hpp"

namespace orchard_nav::bridge {

struct HttpReply {
  int status = 200;
  std::vector<std::pair<std::string, std::string>> headers;
  std::string body;
};

/// The parts of one request (an upgrade or a plain GET/POST) the replies depend on.
struct HttpRequest {
  std::string peer;  ///< client address without the port (peerAddress())
  std::string method;
  std::string resource;  ///< path with the query
  std::string authorization;
  std::string cookie;
  std::string body;
};

/// nullopt when `request` may proceed (authentication off, or the right token); otherwise the
/// refusal: 401, or 429 while its address is locked out. A wrong token is logged (throttled per
/// address) with the address's failure count.
std::optional<HttpReply> refusal(Authenticator& authenticator, const HttpRequest& request,
                                 Backend& backend);

/// The answer to a request that is not a WebSocket upgrade: `POST /login` (with authentication
/// on), the public login page and its style, or a file of `options.web_root` for an authorised
/// client. `secure_cookie`: the login's cookie gets the Secure attribute (the bridge serves
/// https://), so a browser never sends it over plain http.
HttpReply pageReply(Authenticator& authenticator, const HttpRequest& request,
                    const ServerOptions& options, bool secure_cookie, Backend& backend);

}  // namespace orchard_nav::bridge
