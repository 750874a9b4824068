#include "orchard_nav/components/component_main.hpp"

#include <iostream>

#include "orchard_nav/ros/signal_watcher.hpp"

namespace orchard_nav::components {

int reportBadArguments(const std::string& process_name, const std::string& message) {
  std::cerr << "[ERROR] [" << process_name << "]: " << message << "\n";
  return kExitBadParameters;
}

int runComponents(const std::string& process_name, const std::vector<ComponentSpec>& specs,
                  const ros::RosArgs& args) {
  // First, before any thread exists, so that every thread inherits the blocked signals. It
  // reaches the executor only through `binding` below, which goes before the context on every
  // path (signal_watcher.hpp: race-free by construction).
  ros::SignalWatcher signals;
  try {
    ros::ContextOptions options;
    options.enclave = args.enclave;
    ros::Context context(options);
    const ros::ShutdownBinding binding(signals, context.executor());
    std::vector<std::unique_ptr<AnyComponent>> components;
    for (const ComponentSpec& spec : specs) {
      try {
        components.push_back(spec.make(context, ros::NodeOptions{spec.default_name, "/", args}));
      } catch (const ros::ParameterError& e) {
        std::cerr << "[ERROR] [" << spec.default_name << "]: bad parameters: " << e.what() << "\n";
        return kExitBadParameters;
      }
    }
    context.executor().spin();
    for (auto it = components.rbegin(); it != components.rend(); ++it) (*it)->onShutdown();
    components.clear();  // entities go before the context, in reverse order of creation
    return kExitOk;
  } catch (const std::invalid_argument& e) {
    return reportBadArguments(process_name, e.what());
  } catch (const std::exception& e) {
    std::cerr << "[FATAL] [" << process_name << "]: " << e.what() << "\n";
    return kExitRuntimeError;
  }
}

}  // namespace orchard_nav::components
