// ROS 2 parameters: YAML parameter files (`node:` or `/**:` → `ros__parameters:`) and
// `-p name:=value` overrides, checked against declarations that carry a type, a default, a
// range and a one-line description. Anything that does not fit is a ParameterError naming
// where it came from, the key and what was expected.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "orchard_nav/ros/ros_args.hpp"

namespace orchard_nav::ros {

using ParameterValue =
    std::variant<bool, std::int64_t, double, std::string, std::vector<std::int64_t>,
                 std::vector<double>, std::vector<std::string>>;

/// "bool", "integer", "double", "string", "integer array", "double array", "string array".
std::string typeName(const ParameterValue& value);
/// The value as YAML text, e.g. `0.6`, `[1, 2]`, `"text"`.
std::string toYaml(const ParameterValue& value);

class ParameterError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What a node accepts for one parameter.
struct ParameterDescriptor {
  std::string name;
  ParameterValue default_value;
  std::string description;
  std::optional<double> min;  ///< numbers (and each element of numeric arrays)
  std::optional<double> max;
  std::vector<std::string> choices;  ///< strings: allowed values, empty = any
};

/// The parameters of one node: the values given for it, and its declarations.
class ParameterStore {
 public:
  /// Reads every `--params-file` (in order) and `-p` override (later ones win) that applies to
  /// the node `fully_qualified_name` (e.g. `/planner` or `/robot1/planner`).
  /// @throws ParameterError for a missing or malformed file, naming the file.
  ParameterStore(const std::string& fully_qualified_name, const RosArgs& args);

  /// Declares a parameter and returns its value: the given one if any, else the default.
  /// @throws ParameterError if the given value has the wrong type or is out of range.
  ParameterValue declare(const ParameterDescriptor& descriptor);

  template <typename T>
  T declare(const std::string& name, T default_value, const std::string& description,
            std::optional<double> min = std::nullopt, std::optional<double> max = std::nullopt) {
    return std::get<T>(declare(ParameterDescriptor{
        name, ParameterValue(std::move(default_value)), description, min, max, {}}));
  }
  std::string declareChoice(const std::string& name, const std::string& default_value,
                            const std::vector<std::string>& choices,
                            const std::string& description);

  /// @throws ParameterError naming the first given parameter that no declaration claimed.
  void checkAllDeclared() const;

  /// The declared parameters with their values, in declaration order.
  const std::vector<std::pair<ParameterDescriptor, ParameterValue>>& declared() const {
    return declared_;
  }

 private:
  struct Given {
    ParameterValue value;
    std::string origin;        ///< file path or "command line"
    bool empty_array = false;  ///< `[]`, which fits every array type
  };
  std::string node_;
  std::map<std::string, Given> given_;
  std::vector<std::pair<ParameterDescriptor, ParameterValue>> declared_;
};

/// Whether a parameter-file node key (`/**`, `planner`, `/ns/planner`, `/**/planner`) applies
/// to the node with this fully qualified name.
bool parameterKeyMatches(const std::string& key, const std::string& fully_qualified_name);

}  // namespace orchard_nav::ros
