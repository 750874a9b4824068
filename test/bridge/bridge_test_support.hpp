// Helpers for the bridge's process tests: a free TCP port, waiting until a server listens,
// a scratch folder, reading the JSON a node client script wrote, and a self-signed TLS
// certificate for 127.0.0.1.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>

namespace orchard_nav::test {

/// A TCP port that was free a moment ago (the kernel's choice for port 0).
inline int freeTcpPort() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t n = sizeof(a);
  if (fd < 0 || bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)) != 0 ||
      getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n) != 0) {
    if (fd >= 0) close(fd);
    throw std::runtime_error("no free TCP port");
  }
  close(fd);
  return ntohs(a.sin_port);
}

/// Whether something accepts TCP connections on 127.0.0.1:port.
inline bool tcpListening(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  const bool ok = connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)) == 0;
  close(fd);
  return ok;
}

inline std::string scratchDir(const std::string& name) {
  std::string dir = "/tmp/orchard_nav_" + name + "_XXXXXX";
  if (mkdtemp(dir.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  return dir;
}

inline std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The JSON object in `path`, or {"error": "..."} when it is missing or malformed.
inline nlohmann::json readJson(const std::string& path) {
  const std::string text = readText(path);
  const auto parsed = nlohmann::json::parse(text, nullptr, false);
  if (parsed.is_discarded()) return {{"error", "no JSON result in " + path + ": '" + text + "'"}};
  return parsed;
}

/// A server certificate (EC P-256, valid one day, subjectAltName IP 127.0.0.1 and localhost) as
/// `dir`/cert.pem with its key `dir`/key.pem, made with the openssl program (Debian's openssl,
/// scripts/install_deps.sh); a client trusts it by taking cert.pem as its CA.
/// @throws std::runtime_error if openssl fails.
inline void makeServerCertificate(const std::string& dir) {
  const std::string command =
      "openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -days 1 "
      "-subj /CN=localhost -addext subjectAltName=IP:127.0.0.1,DNS:localhost -keyout '" +
      dir + "/key.pem' -out '" + dir + "/cert.pem' > '" + dir + "/openssl.log' 2>&1";
  if (std::system(command.c_str()) != 0) {
    throw std::runtime_error("openssl could not make a certificate: " +
                             readText(dir + "/openssl.log"));
  }
}

}  // namespace orchard_nav::test
