// The ROS 2 command line: everything between `--ros-args` and `--` (or the end).
#pragma once

#include <string>
#include <vector>

namespace orchard_nav::ros {

/// A `-r from:=to` rule, optionally limited to one node (`node:from:=to`).
struct RemapRule {
  std::string node;  ///< empty: applies to every node in the process
  std::string from;
  std::string to;
};

/// A `-p name:=value` override, optionally limited to one node (`node:name:=value`); the
/// value is YAML text, typed by YAML's rules (`true`, `3`, `0.5`, `[1, 2]`, `text`).
struct ParameterOverride {
  std::string node;
  std::string name;
  std::string yaml_value;
};

struct RosArgs {
  std::vector<RemapRule> remaps;  ///< includes `__node` and `__ns` rules
  std::vector<ParameterOverride> params;
  std::vector<std::string> params_files;
  std::string enclave;                ///< `-e`/`--enclave` (empty: not given, rcl's "/")
  std::vector<std::string> unparsed;  ///< arguments outside `--ros-args` (the app's own)
};

/// Parses argv (without argv[0]). Supports `-r`/`--remap`, `-p`/`--param`, `--params-file`,
/// `-e`/`--enclave`,
/// `--log-level` (accepted and ignored) and several `--ros-args` sections.
/// @throws std::invalid_argument with the offending argument for anything else.
RosArgs parseRosArgs(const std::vector<std::string>& args);
RosArgs parseRosArgs(int argc, const char* const* argv);

}  // namespace orchard_nav::ros
