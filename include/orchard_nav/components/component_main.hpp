// main() of node executables: the same component class runs alone (orchard_nav_<node>) or
// with others in one process sharing one DomainParticipant (orchard_nav_container), as
// rclcpp_components does. Handles --ros-args, SIGINT/SIGTERM and parameter errors (exit code 2,
// before anything reaches the wire).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "orchard_nav/ros/node.hpp"

namespace orchard_nav::components {

/// Exit codes of node executables.
constexpr int kExitOk = 0;
constexpr int kExitRuntimeError = 1;
constexpr int kExitBadParameters = 2;

/// A running component of any type.
class AnyComponent {
 public:
  virtual ~AnyComponent() = default;
  /// Called after the executor stops, before entities are deleted (e.g. a zero Twist).
  virtual void onShutdown() = 0;
};

/// How to make one component: its default node name and a factory.
struct ComponentSpec {
  std::string default_name;
  std::function<std::unique_ptr<AnyComponent>(ros::Context&, const ros::NodeOptions&)> make;
};

/// `Component` must be constructible from (ros::Context&, ros::NodeOptions) and define
/// `void onShutdown()`.
template <typename Component>
ComponentSpec componentSpec(const std::string& default_name) {
  struct Holder : AnyComponent {
    Holder(ros::Context& c, const ros::NodeOptions& o) : component(c, o) {}
    void onShutdown() override { component.onShutdown(); }
    Component component;
  };
  return {default_name, [](ros::Context& c, const ros::NodeOptions& o) {
            return std::unique_ptr<AnyComponent>(std::make_unique<Holder>(c, o));
          }};
}

/// How the components of one process share threads.
enum class Threading {
  /// Every callback of every node on the main thread, one at a time (rclcpp's
  /// component_container with its SingleThreadedExecutor).
  kSingleThread,
  /// An executor and thread per node (rclcpp's component_container_isolated): the callbacks of
  /// one node still run one at a time, as in a node's default mutually exclusive callback
  /// group, but a scan that arrives while the planner plans no longer waits for it.
  kThreadPerNode,
};

/// Constructs every component in one Context (in order), spins until SIGINT/SIGTERM, then calls
/// each onShutdown() in reverse order. `args` are the process's --ros-args (a rule prefixed with
/// a node name, `node:from:=to`, applies to that node only). Returns an exit code.
int runComponents(const std::string& process_name, const std::vector<ComponentSpec>& specs,
                  const ros::RosArgs& args, Threading threading = Threading::kSingleThread);

/// Prints a command-line error and returns kExitBadParameters.
int reportBadArguments(const std::string& process_name, const std::string& message);

/// main() of a single-node executable.
template <typename Component>
int runComponent(int argc, char** argv, const std::string& default_name) {
  ros::RosArgs args;
  try {
    args = ros::parseRosArgs(argc, argv);
  } catch (const std::invalid_argument& e) {
    return reportBadArguments(default_name, e.what());
  }
  if (!args.unparsed.empty()) {
    return reportBadArguments(default_name, "unexpected argument '" + args.unparsed.front() +
                                                "' (node arguments go after --ros-args)");
  }
  return runComponents(default_name, {componentSpec<Component>(default_name)}, args);
}

}  // namespace orchard_nav::components
