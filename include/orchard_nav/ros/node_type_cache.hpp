// The interface types one node uses, keyed by RIHS01 hash: what rcl's node type cache holds and
// `~/get_type_description` (type_description_service.hpp) answers from.
#pragma once

#include <map>
#include <mutex>
#include <string>

namespace orchard_nav::ros {

/// The interface types one node uses, by hash. Thread-safe. Unlike rcl's reference-counted
/// cache, a type stays once added (our nodes keep their endpoints for their lifetime).
class NodeTypeCache {
 public:
  /// @throws std::out_of_range when `type_name` is not in msgs::builtinTypes().
  void add(const std::string& type_name);
  /// The type whose RIHS01 hash string is `type_hash`, or an empty string.
  std::string find(const std::string& type_hash) const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::string> by_hash_;
};

}  // namespace orchard_nav::ros
