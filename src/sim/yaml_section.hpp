// Private: a strict reader over one YAML map for sim_yaml.cpp. Every key must be read (as a
// scalar of the right type, a sub-section or a list) or finish() reports it as unknown.
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

namespace orchard_nav::sim::detail {

class YamlSection {
 public:
  /// `node` must be a map or null (empty section); `path` names it in messages.
  YamlSection(const YAML::Node& node, std::string path);

  /// Reads `key` into *out if present; leaves *out unchanged otherwise.
  void read(const std::string& key, double* out);
  void read(const std::string& key, int* out);
  void read(const std::string& key, bool* out);
  void read(const std::string& key, std::string* out);

  /// The sub-section `key`: the map under `key` merged with the dotted keys "key.*".
  YamlSection section(const std::string& key);

  /// The elements of the sequence under `key` (each must be a map); nothing if the key is
  /// absent, an empty list for `key: []` or `key:` (null).
  std::optional<std::vector<YamlSection>> list(const std::string& key);

  /// Throws if any key was not consumed, listing the keys this section accepts.
  void finish() const;

  const std::string& path() const { return path_; }

 private:
  struct Entry {
    std::string key;
    YAML::Node value;
    bool used = false;
  };
  YamlSection(std::vector<Entry> entries, std::string path);
  const YAML::Node* scalar(const std::string& key, const char* expected);
  std::string keyPath(const std::string& key) const;

  std::vector<Entry> entries_;
  std::string path_;
  std::vector<std::string> known_;
};

}  // namespace orchard_nav::sim::detail
