#include "orchard_nav/components/component_main.hpp"

#include <atomic>
#include <iostream>
#include <optional>
#include <thread>

#include "orchard_nav/ros/signal_watcher.hpp"

namespace orchard_nav::components {

int reportBadArguments(const std::string& process_name, const std::string& message) {
  std::cerr << "[ERROR] [" << process_name << "]: " << message << "\n";
  return kExitBadParameters;
}

int runComponents(const std::string& process_name, const std::vector<ComponentSpec>& specs,
                  const ros::RosArgs& args, Threading threading) {
  // First, before any thread exists, so that every thread inherits the blocked signals. It
  // reaches the executor only through `binding` below, which goes before the context on every
  // path (signal_watcher.hpp: race-free by construction).
  ros::SignalWatcher signals;
  try {
    ros::ContextOptions options;
    options.enclave = args.enclave;
    ros::Context context(options);
    const ros::ShutdownBinding binding(signals, context.executor());
    // Declared before the components, so that they outlive every entity registered with them.
    std::vector<std::unique_ptr<ros::Executor>> node_executors;
    std::vector<std::unique_ptr<AnyComponent>> components;
    for (const ComponentSpec& spec : specs) {
      try {
        std::optional<ros::ExecutorScope> scope;
        if (threading == Threading::kThreadPerNode) {
          node_executors.push_back(std::make_unique<ros::Executor>());
          scope.emplace(context, *node_executors.back());
        }
        components.push_back(spec.make(context, ros::NodeOptions{spec.default_name, "/", args}));
      } catch (const ros::ParameterError& e) {
        std::cerr << "[ERROR] [" << spec.default_name << "]: bad parameters: " << e.what() << "\n";
        return kExitBadParameters;
      }
    }
    // A node thread that throws stops the process as the main thread's exception would.
    ros::Executor& main_executor = context.executor();  // no scope on this thread
    std::atomic<bool> node_failed{false};
    std::vector<std::thread> node_threads;
    const auto stop_node_threads = [&] {
      for (const auto& executor : node_executors) executor->shutdown();
      for (std::thread& thread : node_threads) thread.join();
      node_threads.clear();
    };
    for (const auto& executor : node_executors) {
      node_threads.emplace_back([&, &executor = *executor] {
        const ros::ExecutorScope scope(context, executor);
        try {
          executor.spin();
        } catch (const std::exception& e) {
          std::cerr << "[FATAL] [" << process_name << "]: " << e.what() << "\n";
          node_failed = true;
          main_executor.shutdown();
        }
      });
    }
    try {
      main_executor.spin();  // until SIGINT/SIGTERM; also serves what no node owns
    } catch (...) {
      stop_node_threads();
      throw;
    }
    stop_node_threads();
    for (auto it = components.rbegin(); it != components.rend(); ++it) (*it)->onShutdown();
    components.clear();  // entities go before the context, in reverse order of creation
    return node_failed ? kExitRuntimeError : kExitOk;
  } catch (const std::invalid_argument& e) {
    return reportBadArguments(process_name, e.what());
  } catch (const std::exception& e) {
    std::cerr << "[FATAL] [" << process_name << "]: " << e.what() << "\n";
    return kExitRuntimeError;
  }
}

}  // namespace orchard_nav::components
