// The ROS 2 command line: everything between `--ros-args` and `--` (or the end).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "orchard_nav/ros/logger.hpp"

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
  std::vector<std::string> unparsed;  ///< arguments outside `--ros-args` (the app's own)
  /// `--log-level LEVEL`: every logger's threshold (default: Logger::defaultThreshold()).
  std::optional<LogLevel> log_level;
  /// `--log-level NAME:=LEVEL`: one logger's threshold (a node's logger is named `ns.name`).
  std::map<std::string, LogLevel> logger_levels;
  bool rosout_logs = true;  ///< `--disable-rosout-logs` / `--enable-rosout-logs`
  bool stdout_logs = true;  ///< `--disable-stdout-logs` / `--enable-stdout-logs` (console)
  /// `-e`/`--enclave`: the SROS2 enclave (e.g. `/orchard/planner`); empty: the root `/`.
  std::string enclave;
};

/// Parses argv (without argv[0]). Supports `-r`/`--remap`, `-p`/`--param`, `--params-file`,
/// `--log-level [NAME:=]LEVEL`, `--enable-`/`--disable-rosout-logs`, `--enable-`/
/// `--disable-stdout-logs`, `--enable-`/`--disable-external-lib-logs` (accepted: there is no
/// external logging library), `-e`/`--enclave`, and several `--ros-args` sections.
/// @throws std::invalid_argument with the offending argument for anything else.
RosArgs parseRosArgs(const std::vector<std::string>& args);
RosArgs parseRosArgs(int argc, const char* const* argv);

}  // namespace orchard_nav::ros
