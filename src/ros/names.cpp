#include "orchard_nav/ros/names.hpp"

#include <cctype>
#include <stdexcept>

namespace orchard_nav::ros {
namespace {

bool isTokenChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

void checkTokens(const std::string& name, const std::string& what) {
  std::size_t start = 0;
  while (start <= name.size()) {
    const auto slash = name.find('/', start);
    const std::string token =
        name.substr(start, slash == std::string::npos ? slash : slash - start);
    if (start != 0 || !token.empty()) {
      if (token.empty() || std::isdigit(static_cast<unsigned char>(token[0]))) {
        throw std::invalid_argument("invalid " + what + " '" + name + "'");
      }
      for (const char c : token) {
        if (!isTokenChar(c)) throw std::invalid_argument("invalid " + what + " '" + name + "'");
      }
    }
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
}

}  // namespace

bool isValidNodeName(const std::string& name) {
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) return false;
  for (const char c : name) {
    if (!isTokenChar(c)) return false;
  }
  return true;
}

std::string normaliseNamespace(const std::string& ns) {
  std::string out = ns.empty() || ns[0] != '/' ? "/" + ns : ns;
  while (out.size() > 1 && out.back() == '/') out.pop_back();
  if (out != "/") checkTokens(out, "namespace");
  return out;
}

std::string resolveName(const std::string& name, const std::string& node_namespace,
                        const std::string& node_name) {
  if (name.empty()) throw std::invalid_argument("empty topic or service name");
  std::string resolved;
  const std::string ns = node_namespace == "/" ? "" : node_namespace;
  if (name[0] == '/') {
    resolved = name;
  } else if (name == "~") {
    resolved = ns + "/" + node_name;
  } else if (name.rfind("~/", 0) == 0) {
    resolved = ns + "/" + node_name + name.substr(1);
  } else {
    resolved = ns + "/" + name;
  }
  if (resolved.size() > 1 && resolved.back() == '/') {
    throw std::invalid_argument("name '" + name + "' ends with '/'");
  }
  checkTokens(resolved, "name");
  return resolved;
}

std::string remapName(const std::string& resolved, const std::vector<RemapRule>& rules,
                      const std::string& node_namespace, const std::string& node_name) {
  for (const RemapRule& rule : rules) {
    if (rule.from == "__node" || rule.from == "__ns") continue;
    if (!rule.node.empty() && rule.node != node_name) continue;
    if (resolveName(rule.from, node_namespace, node_name) == resolved) {
      return resolveName(rule.to, node_namespace, node_name);
    }
  }
  return resolved;
}

}  // namespace orchard_nav::ros
