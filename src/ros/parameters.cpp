#include "orchard_nav/ros/parameters.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <sstream>

namespace orchard_nav::ros {
namespace {

std::string nodeNameOf(const std::string& fq) { return fq.substr(fq.rfind('/') + 1); }

// YAML scalar → typed value, following YAML 1.2 core-schema resolution as ROS 2 does;
// quoted scalars are always strings.
ParameterValue scalarValue(const YAML::Node& node) {
  const std::string text = node.Scalar();
  if (node.Tag() == "!") return text;
  static const std::regex kInt(R"([-+]?[0-9]+)");
  static const std::regex kFloat(R"([-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?)");
  if (text == "true" || text == "True" || text == "TRUE") return true;
  if (text == "false" || text == "False" || text == "FALSE") return false;
  if (std::regex_match(text, kInt)) {
    try {
      return static_cast<std::int64_t>(std::stoll(text));
    } catch (const std::out_of_range&) {
      return text;
    }
  }
  if (std::regex_match(text, kFloat)) return std::stod(text);
  return text;
}

struct Parsed {
  ParameterValue value;
  bool empty_array = false;
};

Parsed yamlValue(const YAML::Node& node, const std::string& where) {
  if (node.IsScalar()) return {scalarValue(node)};
  if (!node.IsSequence()) {
    throw ParameterError(where + ": expected a scalar or a list");
  }
  if (node.size() == 0) return {std::vector<std::string>{}, true};
  std::vector<ParameterValue> items;
  for (const auto& item : node) {
    if (!item.IsScalar()) throw ParameterError(where + ": lists may only hold scalars");
    items.push_back(scalarValue(item));
  }
  const auto all = [&](auto pred) {
    for (const auto& v : items) {
      if (!pred(v)) return false;
    }
    return true;
  };
  const auto is_int = [](const ParameterValue& v) {
    return std::holds_alternative<std::int64_t>(v);
  };
  const auto is_number = [](const ParameterValue& v) {
    return std::holds_alternative<std::int64_t>(v) || std::holds_alternative<double>(v);
  };
  if (all(is_int)) {
    std::vector<std::int64_t> out;
    for (const auto& v : items) out.push_back(std::get<std::int64_t>(v));
    return {out};
  }
  if (all(is_number)) {
    std::vector<double> out;
    for (const auto& v : items) {
      out.push_back(is_int(v) ? static_cast<double>(std::get<std::int64_t>(v))
                              : std::get<double>(v));
    }
    return {out};
  }
  if (all([](const ParameterValue& v) { return std::holds_alternative<std::string>(v); })) {
    std::vector<std::string> out;
    for (const auto& v : items) out.push_back(std::get<std::string>(v));
    return {out};
  }
  throw ParameterError(where + ": a list must hold values of one type");
}

void flatten(const YAML::Node& map, const std::string& prefix, const std::string& origin,
             std::map<std::string, Parsed>& out) {
  for (const auto& entry : map) {
    if (!entry.first.IsScalar()) {
      throw ParameterError(
          origin + ": expected parameter names (strings) as keys under '" +
          (prefix.empty() ? std::string("ros__parameters") : prefix.substr(0, prefix.size() - 1)) +
          "'");
    }
    const std::string key = prefix + entry.first.as<std::string>();
    if (entry.second.IsMap()) {
      flatten(entry.second, key + ".", origin, out);
    } else if (entry.second.IsNull()) {
      throw ParameterError(origin + ": parameter '" + key + "' has no value");
    } else {
      out[key] = yamlValue(entry.second, origin + ": parameter '" + key + "'");
    }
  }
}

bool isNumber(const ParameterValue& v) {
  return std::holds_alternative<std::int64_t>(v) || std::holds_alternative<double>(v) ||
         std::holds_alternative<std::vector<std::int64_t>>(v) ||
         std::holds_alternative<std::vector<double>>(v);
}

// " in (0, 5]", " of 3 elements, each finite", " (one of 'a' 'b')", ", each one of 'a' 'b'":
// what follows the type name in a refusal.
std::string rangeText(const ParameterDescriptor& d) {
  const bool array = d.default_value.index() >= 4;
  std::string text;
  if (array && d.size) text += " of " + std::to_string(*d.size) + " elements";
  if (isNumber(d.default_value) && (d.min || d.max || d.zero_allowed)) {
    text += (array ? ", each " : " ") + rangeOf(d).text();
  }
  if (!d.choices.empty()) {
    text += array ? ", each one of" : " (one of";
    for (const auto& c : d.choices) text += " '" + c + "'";
    text += array ? "" : ")";
  }
  return text;
}

// Converts a given value to the declared type where that loses nothing (integer → double).
std::optional<ParameterValue> coerce(const ParameterValue& given, bool empty_array,
                                     const ParameterValue& declared) {
  if (given.index() == declared.index()) return given;
  if (std::holds_alternative<double>(declared) && std::holds_alternative<std::int64_t>(given)) {
    return static_cast<double>(std::get<std::int64_t>(given));
  }
  if (std::holds_alternative<std::vector<double>>(declared) &&
      std::holds_alternative<std::vector<std::int64_t>>(given)) {
    const auto& ints = std::get<std::vector<std::int64_t>>(given);
    return std::vector<double>(ints.begin(), ints.end());
  }
  if (empty_array) {
    if (std::holds_alternative<std::vector<double>>(declared)) return std::vector<double>{};
    if (std::holds_alternative<std::vector<std::int64_t>>(declared)) {
      return std::vector<std::int64_t>{};
    }
    if (std::holds_alternative<std::vector<std::string>>(declared)) {
      return std::vector<std::string>{};
    }
  }
  return std::nullopt;
}

bool chosen(const std::string& s, const ParameterDescriptor& d) {
  if (d.choices.empty()) return true;
  for (const auto& c : d.choices) {
    if (c == s) return true;
  }
  return false;
}

bool valueInRange(const ParameterValue& v, const ParameterDescriptor& d) {
  const parameters::Range range = rangeOf(d);
  if (const auto* i = std::get_if<std::int64_t>(&v)) return range.contains(static_cast<double>(*i));
  if (const auto* x = std::get_if<double>(&v)) return range.contains(*x);
  if (const auto* s = std::get_if<std::string>(&v)) return chosen(*s, d);
  const auto sized = [&d](std::size_t n) { return !d.size || n == *d.size; };
  if (const auto* xs = std::get_if<std::vector<double>>(&v)) {
    return sized(xs->size()) &&
           std::all_of(xs->begin(), xs->end(), [&](double x) { return range.contains(x); });
  }
  if (const auto* is = std::get_if<std::vector<std::int64_t>>(&v)) {
    return sized(is->size()) && std::all_of(is->begin(), is->end(), [&](std::int64_t i) {
             return range.contains(static_cast<double>(i));
           });
  }
  if (const auto* ss = std::get_if<std::vector<std::string>>(&v)) {
    return sized(ss->size()) &&
           std::all_of(ss->begin(), ss->end(), [&](const std::string& s) { return chosen(s, d); });
  }
  return true;
}

}  // namespace

parameters::Range rangeOf(const ParameterDescriptor& d) {
  parameters::Range range;
  range.lo = d.min;
  range.hi = d.max;
  range.lo_open = d.min_open;
  range.hi_open = d.max_open;
  range.zero_allowed = d.zero_allowed;
  return range;
}

std::string additionalConstraints(const ParameterDescriptor& d) {
  std::vector<std::string> parts;
  const bool array = d.default_value.index() >= 4;
  if (isNumber(d.default_value) && (d.min_open || d.max_open || d.zero_allowed)) {
    parts.push_back((array ? "each " : "") + rangeOf(d).text());
  }
  if (!d.choices.empty()) {
    std::string text = array ? "each one of:" : "one of:";
    for (const auto& c : d.choices) text += " " + c;
    parts.push_back(text);
  }
  if (array && d.size) parts.push_back(std::to_string(*d.size) + " elements");
  std::string text;
  for (const auto& part : parts) text += (text.empty() ? "" : "; ") + part;
  return text;
}

std::string typeName(const ParameterValue& value) {
  static const char* kNames[] = {"bool",          "integer",      "double",      "string",
                                 "integer array", "double array", "string array"};
  return kNames[value.index()];
}

std::string toYaml(const ParameterValue& value) {
  std::ostringstream out;
  std::visit(
      [&out](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) {
          out << (v ? "true" : "false");
        } else if constexpr (std::is_same_v<T, std::string>) {
          out << '"' << v << '"';
        } else if constexpr (std::is_same_v<T, std::int64_t> || std::is_same_v<T, double>) {
          out << v;
        } else {
          out << '[';
          for (std::size_t i = 0; i < v.size(); ++i) {
            out << (i ? ", " : "");
            if constexpr (std::is_same_v<T, std::vector<std::string>>) {
              out << '"' << v[i] << '"';
            } else {
              out << v[i];
            }
          }
          out << ']';
        }
      },
      value);
  return out.str();
}

bool parameterKeyMatches(const std::string& key, const std::string& fq) {
  if (key == "/**") return true;
  if (key.rfind("/**/", 0) == 0) return key.substr(4) == nodeNameOf(fq);
  const std::string absolute = key[0] == '/' ? key : "/" + key;
  return absolute == fq;
}

ParameterStore::ParameterStore(const std::string& fq, const RosArgs& args) : node_(fq) {
  for (const std::string& file : args.params_files) {
    YAML::Node root;
    try {
      root = YAML::LoadFile(file);
    } catch (const YAML::BadFile&) {
      throw ParameterError(file + ": cannot open parameter file");
    } catch (const YAML::Exception& e) {
      throw ParameterError(file + ": not valid YAML: " + e.what());
    }
    if (!root.IsMap()) {
      throw ParameterError(file + ": expected a map of node names to 'ros__parameters'");
    }
    for (const auto& entry : root) {
      if (!entry.first.IsScalar()) {
        throw ParameterError(file + ": expected node names (strings) as top-level keys");
      }
      const std::string key = entry.first.as<std::string>();
      if (!parameterKeyMatches(key, fq)) continue;
      // IsMap() first: operator[] on a scalar or sequence throws a YAML exception.
      const YAML::Node params =
          entry.second.IsMap() ? entry.second["ros__parameters"] : YAML::Node();
      if (!entry.second.IsMap() || !params || !params.IsMap() || entry.second.size() != 1) {
        throw ParameterError(file + ": node '" + key +
                             "' must hold exactly one map 'ros__parameters'");
      }
      std::map<std::string, Parsed> values;
      flatten(params, "", file, values);
      for (auto& [name, parsed] : values) {
        given_[name] = Given{parsed.value, file, parsed.empty_array};
      }
    }
  }
  const std::string node_name = nodeNameOf(fq);
  for (const ParameterOverride& p : args.params) {
    if (!p.node.empty() && p.node != node_name) continue;
    const std::string origin = "command line '-p " + p.name + ":=" + p.yaml_value + "'";
    YAML::Node node;
    try {
      node = YAML::Load(p.yaml_value);
    } catch (const YAML::Exception& e) {
      throw ParameterError(origin + ": not valid YAML: " + e.what());
    }
    const Parsed parsed = yamlValue(node, origin);
    given_[p.name] = Given{parsed.value, origin, parsed.empty_array};
  }
}

ParameterValue ParameterStore::declare(const ParameterDescriptor& d) {
  for (const auto& [existing, value] : declared_) {
    if (existing.name == d.name) {
      throw ParameterError("parameter '" + d.name + "' of node '" + node_ + "' declared twice");
    }
  }
  ParameterValue value = d.default_value;
  const auto it = given_.find(d.name);
  if (it != given_.end()) {
    const auto coerced = coerce(it->second.value, it->second.empty_array, d.default_value);
    if (!coerced) {
      throw ParameterError(it->second.origin + ": parameter '" + d.name + "' of node '" + node_ +
                           "': expected " + typeName(d.default_value) + rangeText(d) + ", got " +
                           typeName(it->second.value) + " " + toYaml(it->second.value));
    }
    value = *coerced;
  }
  if (!valueInRange(value, d)) {
    const std::string origin = it != given_.end() ? it->second.origin : "default";
    throw ParameterError(origin + ": parameter '" + d.name + "' of node '" + node_ +
                         "': expected " + typeName(d.default_value) + rangeText(d) + ", got " +
                         toYaml(value));
  }
  declared_.emplace_back(d, value);
  return value;
}

std::string ParameterStore::declareChoice(const std::string& name, const std::string& default_value,
                                          const std::vector<std::string>& choices,
                                          const std::string& description) {
  ParameterDescriptor d;
  d.name = name;
  d.default_value = default_value;
  d.description = description;
  d.choices = choices;
  return std::get<std::string>(declare(d));
}

void ParameterStore::checkAllDeclared() const {
  for (const auto& [name, given] : given_) {
    bool known = false;
    for (const auto& [d, value] : declared_) known = known || d.name == name;
    if (!known) {
      std::string names;
      for (const auto& [d, value] : declared_) names += (names.empty() ? "" : ", ") + d.name;
      throw ParameterError(given.origin + ": unknown parameter '" + name + "' for node '" + node_ +
                           "' (known: " + names + ")");
    }
  }
}

void ParameterStore::setDynamic(const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    bool found = false;
    for (auto& [d, value] : declared_) {
      if (d.name == name) {
        d.dynamic = true;
        found = true;
      }
    }
    if (!found) {
      throw ParameterError("node '" + node_ + "': dynamic parameter '" + name +
                           "' is not declared");
    }
  }
}

const std::pair<ParameterDescriptor, ParameterValue>* ParameterStore::find(
    const std::string& name) const {
  for (const auto& entry : declared_) {
    if (entry.first.name == name) return &entry;
  }
  return nullptr;
}

std::variant<ParameterValue, std::string> ParameterStore::check(const std::string& name,
                                                                const ParameterValue& value) const {
  const auto* entry = find(name);
  if (entry == nullptr) return "parameter '" + name + "' is not declared by node '" + node_ + "'";
  const ParameterDescriptor& d = entry->first;
  if (!d.dynamic) {
    return "parameter '" + name + "' is read-only: it cannot change while the node runs";
  }
  const auto coerced = coerce(value, false, d.default_value);
  if (!coerced || !valueInRange(*coerced, d)) {
    return "parameter '" + name + "': expected " + typeName(d.default_value) + rangeText(d) +
           ", got " + typeName(value) + " " + toYaml(value);
  }
  return *coerced;
}

SetParametersOutcome ParameterStore::set(const ParameterChanges& changes) {
  ParameterChanges accepted;
  for (const auto& [name, value] : changes) {
    auto checked = check(name, value);
    if (const auto* reason = std::get_if<std::string>(&checked)) return {false, *reason};
    accepted.emplace_back(name, std::get<ParameterValue>(std::move(checked)));
  }
  if (change_handler_) {
    const std::string reason = change_handler_(accepted);
    if (!reason.empty()) return {false, reason};
  }
  for (const auto& [name, value] : accepted) {
    for (auto& entry : declared_) {
      if (entry.first.name == name) entry.second = value;
    }
  }
  return {true, ""};
}

}  // namespace orchard_nav::ros
