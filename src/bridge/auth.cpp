#include "orchard_nav/bridge/auth.hpp"

#include <cctype>
#include <iterator>
#include <utility>

namespace orchard_nav::bridge {
namespace {

int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// Percent-decoding of a URL query or form value ('+' is a space in both).
std::string urlDecode(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '+') {
      out += ' ';
    } else if (s[i] == '%' && i + 2 < s.size() && hexValue(s[i + 1]) >= 0 &&
               hexValue(s[i + 2]) >= 0) {
      out += static_cast<char>(hexValue(s[i + 1]) * 16 + hexValue(s[i + 2]));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

// The value of `name` in "a=1&name=2" (decoded), if present.
std::optional<std::string> pairValue(const std::string& pairs, const std::string& name,
                                     char separator) {
  std::size_t start = 0;
  while (start <= pairs.size()) {
    std::size_t end = pairs.find(separator, start);
    if (end == std::string::npos) end = pairs.size();
    std::string item = pairs.substr(start, end - start);
    while (!item.empty() && item.front() == ' ') item.erase(0, 1);
    const auto eq = item.find('=');
    if (eq != std::string::npos && item.substr(0, eq) == name) {
      return urlDecode(item.substr(eq + 1));
    }
    start = end + 1;
  }
  return std::nullopt;
}

}  // namespace

bool constantTimeEqual(const std::string& a, const std::string& b) {
  // Every byte of the longer string is visited whatever the contents.
  const std::size_t n = a.size() > b.size() ? a.size() : b.size();
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char x = i < a.size() ? static_cast<unsigned char>(a[i]) : 0;
    const unsigned char y = i < b.size() ? static_cast<unsigned char>(b[i]) : 0;
    diff |= static_cast<unsigned char>(x ^ y);
  }
  return diff == 0;
}

std::optional<std::string> presentedToken(const std::string& authorization_header,
                                          const std::string& resource,
                                          const std::string& cookie_header) {
  const std::string bearer = "Bearer ";
  if (authorization_header.compare(0, bearer.size(), bearer) == 0) {
    return authorization_header.substr(bearer.size());
  }
  const auto q = resource.find('?');
  if (q != std::string::npos) {
    if (auto t = pairValue(resource.substr(q + 1), "token", '&')) return t;
  }
  if (auto t = pairValue(cookie_header, "orchard_nav_token", ';')) return t;
  return std::nullopt;
}

std::optional<std::string> formToken(const std::string& body) {
  return pairValue(body, "token", '&');
}

Authenticator::Authenticator(std::string token, AuthPolicy policy)
    : token_(std::move(token)), policy_(policy) {}

Authenticator::Verdict Authenticator::check(const std::string& peer_address,
                                            const std::optional<std::string>& presented,
                                            Clock::time_point now) {
  if (!enabled()) return Verdict::kAccepted;
  if (records_.size() > kMaxRecords) forgetOld(now);
  Record& r = records_[peer_address];
  if (now < r.locked_until) return Verdict::kLockedOut;
  if (presented && constantTimeEqual(*presented, token_)) {
    records_.erase(peer_address);
    return Verdict::kAccepted;
  }
  // No credential at all (a browser's first visit) is refused but not counted: only guesses
  // are.
  if (!presented) return Verdict::kRejected;
  if (r.failures == 0 || now - r.window_start > policy_.window) {
    r.failures = 0;
    r.window_start = now;
  }
  if (++r.failures >= policy_.max_failures) {
    r.locked_until = now + policy_.lockout;
    r.failures = 0;
  }
  return Verdict::kRejected;
}

void Authenticator::forgetOld(Clock::time_point now) {
  for (auto it = records_.begin(); it != records_.end();) {
    const bool stale =
        now >= it->second.locked_until && now - it->second.window_start > policy_.window;
    it = stale ? records_.erase(it) : std::next(it);
  }
}

int Authenticator::failures(const std::string& peer_address) const {
  const auto it = records_.find(peer_address);
  return it == records_.end() ? 0 : it->second.failures;
}

std::string peerAddress(const std::string& remote_endpoint) {
  if (!remote_endpoint.empty() && remote_endpoint.front() == '[') {
    const auto close = remote_endpoint.find(']');
    return remote_endpoint.substr(1, close == std::string::npos ? std::string::npos : close - 1);
  }
  const auto colon = remote_endpoint.rfind(':');
  return colon == std::string::npos ? remote_endpoint : remote_endpoint.substr(0, colon);
}

}  // namespace orchard_nav::bridge
