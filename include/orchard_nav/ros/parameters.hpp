// ROS 2 parameters: YAML parameter files (`node:` or `/**:` → `ros__parameters:`) and
// `-p name:=value` overrides, checked against declarations that carry a type, a default, a
// range and a one-line description. Anything that does not fit is a ParameterError naming
// where it came from, the key and what was expected.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "orchard_nav/parameters/schema.hpp"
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
  /// The bound itself is refused (x > min, x < max): served as the closed range
  /// floating_point_range with the open side stated in additional_constraints (e.g. "> 0"),
  /// since rcl's ranges are closed.
  bool min_open = false;
  bool max_open = false;
  bool zero_allowed = false;         ///< 0 is also accepted ("0 = off"), outside [min, max]
  std::vector<std::string> choices;  ///< strings (each element of a string array), empty = any
  std::optional<std::size_t> size;   ///< arrays: the number of elements, absent = any
  /// Whether set_parameters may change it while the node runs (between cycles); otherwise it
  /// is read_only in its rcl_interfaces descriptor.
  bool dynamic = false;
};

/// A proposed change of parameter values: name and new value, in request order.
using ParameterChanges = std::vector<std::pair<std::string, ParameterValue>>;

/// The outcome of a set request, as rcl_interfaces/msg/SetParametersResult carries it.
struct SetParametersOutcome {
  bool successful = false;
  std::string reason;  ///< names the parameter and what was expected when not successful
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
    ParameterDescriptor d;
    d.name = name;
    d.default_value = ParameterValue(std::move(default_value));
    d.description = description;
    d.min = min;
    d.max = max;
    return std::get<T>(declare(d));
  }
  std::string declareChoice(const std::string& name, const std::string& default_value,
                            const std::vector<std::string>& choices,
                            const std::string& description);

  /// @throws ParameterError naming the first given parameter that no declaration claimed.
  void checkAllDeclared() const;

  /// Marks declared parameters as changeable at run time.
  /// @throws ParameterError for a name that is not declared.
  void setDynamic(const std::vector<std::string>& names);

  /// Called with every change that passed the per-parameter checks, before it is committed.
  /// Returns an empty string to accept (the node then applies the values between cycles), or
  /// the reason to refuse the whole change (e.g. the core's cross-field validation).
  using ChangeHandler = std::function<std::string(const ParameterChanges&)>;
  void setChangeHandler(ChangeHandler handler) { change_handler_ = std::move(handler); }

  /// The declaration and current value of `name`, or nullptr.
  const std::pair<ParameterDescriptor, ParameterValue>* find(const std::string& name) const;

  /// Checks one proposed value: declared, dynamic, of the declared type (an integer is taken
  /// for a double) and in range. Returns the value to store, or the reason it is refused.
  std::variant<ParameterValue, std::string> check(const std::string& name,
                                                  const ParameterValue& value) const;

  /// Applies all of `changes` or none: each is checked, then the change handler sees them all.
  /// A refused request changes nothing.
  SetParametersOutcome set(const ParameterChanges& changes);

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
  ChangeHandler change_handler_;
};

/// The values `d` accepts for a number (or each element of a number array), as the schema
/// writes ranges: its text ("in (0, 5]", "> 0") and membership test.
parameters::Range rangeOf(const ParameterDescriptor& d);

/// What describe_parameters states in additional_constraints: the open side of a range or the
/// 0 also allowed ("> 0", "in (0, 5]", "0 or in [0.01, 1]"), the choices and an array's size;
/// "" when the ranges and type say it all.
std::string additionalConstraints(const ParameterDescriptor& d);

/// Whether a parameter-file node key (`/**`, `planner`, `/ns/planner`, `/**/planner`) applies
/// to the node with this fully qualified name.
bool parameterKeyMatches(const std::string& key, const std::string& fully_qualified_name);

}  // namespace orchard_nav::ros
