#include "http_replies.hpp"

#include <fstream>
#include <sstream>

namespace orchard_nav::bridge {
namespace {

std::string contentType(const std::string& path) {
  const auto ends = [&](const char* ext) {
    const std::string e = ext;
    return path.size() >= e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
  };
  if (ends(".html")) return "text/html; charset=utf-8";
  if (ends(".js") || ends(".mjs")) return "text/javascript; charset=utf-8";
  if (ends(".css")) return "text/css; charset=utf-8";
  if (ends(".json")) return "application/json";
  if (ends(".svg")) return "image/svg+xml";
  if (ends(".png")) return "image/png";
  return "application/octet-stream";
}

/// A request path that names a file below the web root: `/`, letters, digits, `_-.`, no `..`.
bool safePath(const std::string& path) {
  if (path.empty() || path[0] != '/' || path.find("..") != std::string::npos) return false;
  for (const char c : path) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '/' || c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

HttpReply text(int status, std::string body) {
  return {status, {{"Content-Type", "text/plain"}}, std::move(body)};
}

// POST /login with `token=…`: the mission page's login. On success the token becomes an
// HttpOnly, SameSite=Strict cookie, which the browser then sends with every page request and
// with the page's WebSocket upgrade (same origin).
HttpReply login(Authenticator& authenticator, const HttpRequest& request, bool secure_cookie,
                Backend& backend) {
  const auto token = formToken(request.body);
  const auto verdict =
      authenticator.check(request.peer, token ? token : std::optional<std::string>(""));
  if (verdict == Authenticator::Verdict::kAccepted) {
    backend.log(false, "mission page login from " + request.peer);
    return {303,
            {{"Location", "/"},
             {"Set-Cookie", "orchard_nav_token=" + *token + "; Path=/; HttpOnly; SameSite=Strict" +
                                (secure_cookie ? "; Secure" : "")}},
            ""};
  }
  backend.log(true,
              "mission page login refused for " + request.peer + " (" +
                  std::to_string(authenticator.failures(request.peer)) + " failed attempts)",
              "auth " + request.peer);
  return {verdict == Authenticator::Verdict::kLockedOut ? 429 : 303,
          {{"Location", "/login.html?failed=1"}},
          ""};
}

}  // namespace

std::optional<HttpReply> refusal(Authenticator& authenticator, const HttpRequest& request,
                                 Backend& backend) {
  if (!authenticator.enabled()) return std::nullopt;
  const auto presented = presentedToken(request.authorization, request.resource, request.cookie);
  const auto verdict = authenticator.check(request.peer, presented);
  if (verdict == Authenticator::Verdict::kAccepted) return std::nullopt;
  if (verdict == Authenticator::Verdict::kLockedOut) {
    backend.log(true, "refused " + request.peer + ": locked out after repeated wrong tokens",
                "lockout " + request.peer);
    return text(429, "too many failed attempts; try again later\n");
  }
  if (presented) {
    backend.log(true,
                "refused " + request.peer + ": wrong token (" +
                    std::to_string(authenticator.failures(request.peer)) + " failed attempts)",
                "auth " + request.peer);
  }
  HttpReply reply = text(401, presented ? "wrong token\n" : "a token is needed\n");
  reply.headers.emplace_back("WWW-Authenticate", "Bearer");
  return reply;
}

HttpReply pageReply(Authenticator& authenticator, const HttpRequest& request,
                    const ServerOptions& options, bool secure_cookie, Backend& backend) {
  std::string path = request.resource.substr(0, request.resource.find('?'));
  if (authenticator.enabled() && path == "/login" && request.method == "POST") {
    return login(authenticator, request, secure_cookie, backend);
  }
  // The login page and what it needs are public; everything else needs the token.
  const bool is_public = path == "/login.html" || path == "/style.css" || path == "/favicon.svg";
  if (!is_public) {
    if (auto refused = refusal(authenticator, request, backend)) {
      if (path == "/" || path == "/index.html") return {303, {{"Location", "/login.html"}}, ""};
      return *refused;
    }
  }
  if (path == "/") path = "/index.html";
  std::ifstream file;
  if (!options.web_root.empty() && safePath(path)) {
    file.open(options.web_root + path, std::ios::binary);
  }
  if (!file) return text(404, "not found: " + path + "\n");
  std::ostringstream body;
  body << file.rdbuf();
  return {200, {{"Content-Type", contentType(path)}, {"Cache-Control", "no-cache"}}, body.str()};
}

}  // namespace orchard_nav::bridge
