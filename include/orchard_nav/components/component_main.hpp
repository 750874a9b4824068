// main() of a node executable: the same component class runs here alone, or with others in
// orchard_nav_container, as rclcpp_components does. Handles --ros-args, SIGINT/SIGTERM and
// parameter errors (exit code 2, before anything reaches the wire).
#pragma once

#include <iostream>
#include <memory>
#include <string>

#include "orchard_nav/ros/node.hpp"
#include "orchard_nav/ros/signal_watcher.hpp"

namespace orchard_nav::components {

/// Exit codes of node executables.
constexpr int kExitOk = 0;
constexpr int kExitRuntimeError = 1;
constexpr int kExitBadParameters = 2;

/// Runs `Component(context, options)` until SIGINT/SIGTERM. `Component` must be constructible
/// from (ros::Context&, ros::NodeOptions) and define `void onShutdown()`, called after the
/// executor stops and before entities are deleted (e.g. to publish a zero Twist).
template <typename Component>
int runComponent(int argc, char** argv, const std::string& default_name) {
  ros::Context* context_ptr = nullptr;
  ros::SignalWatcher signals([&context_ptr](int) {
    if (context_ptr != nullptr) context_ptr->executor().shutdown();
  });
  try {
    ros::NodeOptions options{default_name, "/", ros::parseRosArgs(argc, argv)};
    if (!options.args.unparsed.empty()) {
      std::cerr << argv[0] << ": unexpected argument '" << options.args.unparsed.front()
                << "' (node arguments go after --ros-args)\n";
      return kExitBadParameters;
    }
    ros::Context context;
    context_ptr = &context;
    std::unique_ptr<Component> component;
    try {
      component = std::make_unique<Component>(context, options);
    } catch (const ros::ParameterError& e) {
      std::cerr << "[ERROR] [" << default_name << "]: bad parameters: " << e.what() << "\n";
      return kExitBadParameters;
    }
    context.executor().spin();
    component->onShutdown();
    context_ptr = nullptr;
    return kExitOk;
  } catch (const std::invalid_argument& e) {
    std::cerr << "[ERROR] [" << default_name << "]: " << e.what() << "\n";
    return kExitBadParameters;
  } catch (const std::exception& e) {
    std::cerr << "[FATAL] [" << default_name << "]: " << e.what() << "\n";
    return kExitRuntimeError;
  }
}

}  // namespace orchard_nav::components
