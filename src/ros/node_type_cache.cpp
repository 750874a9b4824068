#include "orchard_nav/ros/node_type_cache.hpp"

#include "orchard_nav/msgs/type_registry.hpp"

namespace orchard_nav::ros {

void NodeTypeCache::add(const std::string& type_name) {
  const std::string hash = msgs::builtinTypes().typeHash(type_name);
  std::lock_guard<std::mutex> lock(mutex_);
  by_hash_.emplace(hash, type_name);
}

std::string NodeTypeCache::find(const std::string& type_hash) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = by_hash_.find(type_hash);
  return it == by_hash_.end() ? std::string() : it->second;
}

}  // namespace orchard_nav::ros
