#include "yaml_section.hpp"

#include <cmath>
#include <stdexcept>

namespace orchard_nav::sim::detail {
namespace {

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Null:
      return "nothing (null)";
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
    default:
      return "an undefined node";
  }
}

[[noreturn]] void fail(const std::string& key_path, const char* expected, const YAML::Node& got) {
  std::string where;
  if (got.Mark().line >= 0) {
    where = " (line " + std::to_string(got.Mark().line + 1) + ")";
  }
  throw std::invalid_argument(key_path + ": expected " + expected + ", got " + describe(got) +
                              where);
}

}  // namespace

YamlSection::YamlSection(const YAML::Node& node, std::string path) : path_(std::move(path)) {
  if (!node || node.IsNull()) {
    return;
  }
  if (!node.IsMap()) {
    fail(path_, "a map", node);
  }
  for (const auto& kv : node) {
    if (!kv.first.IsScalar()) {
      fail(path_, "scalar keys", kv.first);
    }
    entries_.push_back({kv.first.Scalar(), kv.second, false});
  }
}

YamlSection::YamlSection(std::vector<Entry> entries, std::string path)
    : entries_(std::move(entries)), path_(std::move(path)) {}

std::string YamlSection::keyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

const YAML::Node* YamlSection::scalar(const std::string& key, const char* expected) {
  known_.push_back(key);
  const YAML::Node* found = nullptr;
  for (Entry& e : entries_) {
    if (e.key == key) {
      if (found != nullptr) {
        throw std::invalid_argument(keyPath(key) + ": given more than once");
      }
      e.used = true;
      found = &e.value;
    }
  }
  if (found != nullptr && !found->IsScalar()) {
    fail(keyPath(key), expected, *found);
  }
  return found;
}

void YamlSection::read(const std::string& key, double* out) {
  const char* expected = "a finite number";
  const YAML::Node* n = scalar(key, expected);
  if (n == nullptr) {
    return;
  }
  double v = 0.0;
  if (!YAML::convert<double>::decode(*n, v) || !std::isfinite(v)) {
    fail(keyPath(key), expected, *n);
  }
  *out = v;
}

void YamlSection::read(const std::string& key, int* out) {
  const char* expected = "an integer";
  const YAML::Node* n = scalar(key, expected);
  if (n == nullptr) {
    return;
  }
  int v = 0;
  if (!YAML::convert<int>::decode(*n, v)) {
    fail(keyPath(key), expected, *n);
  }
  *out = v;
}

void YamlSection::read(const std::string& key, bool* out) {
  const char* expected = "true or false";
  const YAML::Node* n = scalar(key, expected);
  if (n == nullptr) {
    return;
  }
  bool v = false;
  if (!YAML::convert<bool>::decode(*n, v)) {
    fail(keyPath(key), expected, *n);
  }
  *out = v;
}

void YamlSection::read(const std::string& key, std::string* out) {
  const YAML::Node* n = scalar(key, "a string");
  if (n != nullptr) {
    *out = n->Scalar();
  }
}

YamlSection YamlSection::section(const std::string& key) {
  known_.push_back(key);
  const std::string prefix = key + ".";
  std::vector<Entry> merged;
  for (Entry& e : entries_) {
    if (e.key == key) {
      e.used = true;
      YamlSection nested(e.value, keyPath(key));
      for (Entry& inner : nested.entries_) {
        merged.push_back(std::move(inner));
      }
    } else if (e.key.compare(0, prefix.size(), prefix) == 0) {
      e.used = true;
      merged.push_back({e.key.substr(prefix.size()), e.value, false});
    }
  }
  return YamlSection(std::move(merged), keyPath(key));
}

std::optional<std::vector<YamlSection>> YamlSection::list(const std::string& key) {
  known_.push_back(key);
  std::optional<std::vector<YamlSection>> out;
  for (Entry& e : entries_) {
    if (e.key != key) {
      continue;
    }
    if (e.used) {
      throw std::invalid_argument(keyPath(key) + ": given more than once");
    }
    e.used = true;
    out.emplace();
    if (e.value.IsNull()) {
      continue;
    }
    if (!e.value.IsSequence()) {
      fail(keyPath(key), "a list", e.value);
    }
    for (std::size_t i = 0; i < e.value.size(); ++i) {
      const std::string element = keyPath(key) + "[" + std::to_string(i) + "]";
      if (!e.value[i].IsMap()) {
        fail(element, "a map", e.value[i]);
      }
      out->emplace_back(e.value[i], element);
    }
  }
  return out;
}

void YamlSection::finish() const {
  for (const Entry& e : entries_) {
    if (e.used) {
      continue;
    }
    std::string expected;
    for (const std::string& k : known_) {
      expected += (expected.empty() ? "" : ", ") + k;
    }
    throw std::invalid_argument((path_.empty() ? std::string("yaml") : path_) + ": unknown key '" +
                                e.key + "' (expected one of: " + expected + ")");
  }
}

}  // namespace orchard_nav::sim::detail
