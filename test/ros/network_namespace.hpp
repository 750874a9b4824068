// Network namespaces for the discovery tests: each test builds the network it needs (a
// namespace with only loopback, where multicast has no route; or two namespaces joined by a veth
// pair, with multicast routed over it) and removes it when it ends, so the behaviour checked does
// not depend on the machine's interfaces and no other test's participants can be seen.
// Needs root and iproute2 (CI runs as root on Debian 12); available() says whether they are here.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace orchard_nav::test {

/// Runs a shell command; @throws std::runtime_error when it fails.
inline void runOrThrow(const std::string& command) {
  if (std::system((command + " >/dev/null 2>&1").c_str()) != 0) {
    throw std::runtime_error("failed: " + command);
  }
}

class NetworkNamespace {
 public:
  /// Whether this process may create namespaces (root with a working `ip netns`).
  static bool available() {
    return ::geteuid() == 0 && std::system("ip netns list >/dev/null 2>&1") == 0;
  }

  /// A namespace named `on<pid>_<tag>` with loopback up and no other interface.
  explicit NetworkNamespace(const std::string& tag)
      : name_("on" + std::to_string(::getpid()) + "_" + tag) {
    std::system(("ip netns delete " + name_ + " >/dev/null 2>&1").c_str());  // a stale one
    runOrThrow("ip netns add " + name_);
    runOrThrow("ip -n " + name_ + " link set lo up");
  }
  ~NetworkNamespace() { std::system(("ip netns delete " + name_ + " >/dev/null 2>&1").c_str()); }
  NetworkNamespace(const NetworkNamespace&) = delete;
  NetworkNamespace& operator=(const NetworkNamespace&) = delete;

  const std::string& name() const { return name_; }

  /// argv that runs `command` (a shell command line) inside the namespace; `exec` keeps the
  /// process that a ChildProcess signals the program itself.
  std::vector<std::string> shell(const std::string& command) const {
    return {"/usr/sbin/ip", "netns", "exec", name_, "/bin/sh", "-c", "exec " + command};
  }

  /// Joins `a` and `b` with a veth pair, `a` at 10.<subnet>.0.1/24 and `b` at 10.<subnet>.0.2/24,
  /// multicast (224.0.0.0/4) routed over it in both.
  static void link(const NetworkNamespace& a, const NetworkNamespace& b, int subnet) {
    const std::string va = "v" + std::to_string(::getpid()) + "a" + std::to_string(subnet);
    const std::string vb = "v" + std::to_string(::getpid()) + "b" + std::to_string(subnet);
    runOrThrow("ip link add " + va + " netns " + a.name_ + " type veth peer name " + vb +
               " netns " + b.name_);
    int host = 1;
    for (const auto& [ns, dev] : {std::pair{&a, va}, std::pair{&b, vb}}) {
      const std::string ip = "ip -n " + ns->name_ + " ";
      runOrThrow(ip + "addr add 10." + std::to_string(subnet) + ".0." + std::to_string(host++) +
                 "/24 dev " + dev);
      runOrThrow(ip + "link set " + dev + " up");
      runOrThrow(ip + "route add 224.0.0.0/4 dev " + dev);
    }
  }

 private:
  std::string name_;
};

}  // namespace orchard_nav::test
