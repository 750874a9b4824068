#include "orchard_nav/ros/ros_args.hpp"

#include <stdexcept>

namespace orchard_nav::ros {
namespace {

// Splits `[node:]lhs:=rhs`. The node prefix is the part before a single ':' that is not
// part of ':='.
void splitRule(const std::string& text, const std::string& flag, std::string& node,
               std::string& lhs, std::string& rhs) {
  const auto assign = text.find(":=");
  if (assign == std::string::npos || assign == 0) {
    throw std::invalid_argument("'" + flag + " " + text + "': expected NAME:=VALUE");
  }
  lhs = text.substr(0, assign);
  rhs = text.substr(assign + 2);
  const auto colon = lhs.find(':');
  if (colon != std::string::npos) {
    node = lhs.substr(0, colon);
    lhs = lhs.substr(colon + 1);
  }
  if (lhs.empty()) throw std::invalid_argument("'" + flag + " " + text + "': empty name");
}

}  // namespace

RosArgs parseRosArgs(const std::vector<std::string>& args) {
  RosArgs out;
  bool in_ros_args = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--ros-args") {
      in_ros_args = true;
      continue;
    }
    if (!in_ros_args) {
      out.unparsed.push_back(arg);
      continue;
    }
    if (arg == "--") {
      in_ros_args = false;
      continue;
    }
    const auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw std::invalid_argument("'" + arg + "' needs a value");
      return args[++i];
    };
    if (arg == "-r" || arg == "--remap") {
      RemapRule rule;
      splitRule(value(), arg, rule.node, rule.from, rule.to);
      if (rule.to.empty()) throw std::invalid_argument("'" + arg + "': empty remap target");
      out.remaps.push_back(rule);
    } else if (arg == "-p" || arg == "--param") {
      ParameterOverride p;
      splitRule(value(), arg, p.node, p.name, p.yaml_value);
      out.params.push_back(p);
    } else if (arg == "--params-file") {
      out.params_files.push_back(value());
    } else if (arg == "--log-level") {
      const std::string& level = value();
      const auto assign = level.find(":=");
      if (assign == std::string::npos) {
        out.log_level = parseLogLevel(level);
      } else if (assign == 0) {
        throw std::invalid_argument("'--log-level " + level + "': empty logger name");
      } else {
        out.logger_levels[level.substr(0, assign)] = parseLogLevel(level.substr(assign + 2));
      }
    } else if (arg == "--disable-rosout-logs" || arg == "--enable-rosout-logs") {
      out.rosout_logs = arg == "--enable-rosout-logs";
    } else if (arg == "--disable-stdout-logs" || arg == "--enable-stdout-logs") {
      out.stdout_logs = arg == "--enable-stdout-logs";
    } else if (arg == "--disable-external-lib-logs" || arg == "--enable-external-lib-logs") {
      continue;
    } else if (arg == "-e" || arg == "--enclave") {
      out.enclave = value();
      if (out.enclave.empty() || out.enclave.front() != '/') {
        throw std::invalid_argument("'" + arg + " " + out.enclave +
                                    "': an enclave is an absolute name such as /orchard/planner");
      }
    } else {
      throw std::invalid_argument(
          "unknown --ros-args argument '" + arg +
          "' (supported: -r, -p, --params-file, --log-level, --enable-/--disable-rosout-logs, "
          "--enable-/--disable-stdout-logs, --enable-/--disable-external-lib-logs, -e)");
    }
  }
  return out;
}

RosArgs parseRosArgs(int argc, const char* const* argv) {
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
  return parseRosArgs(args);
}

}  // namespace orchard_nav::ros
