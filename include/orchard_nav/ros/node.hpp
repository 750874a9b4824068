// A ROS-style node: name and namespace (remappable), logger, clock, parameters, and factories
// for publishers, subscriptions, timers and services on the process's shared Context.
//
// Life cycle, as a component uses it:
//   Node node(context, options);            // reads parameter files and overrides
//   auto v = node.parameters().declare<double>(…);  // every parameter, once
//   node.finishParameters();                // unknown keys → ParameterError; joins the graph
//   auto pub = node.createPublisher<Twist>("/cmd_vel", Qos::defaults());
// Nothing reaches the wire before finishParameters(), so bad parameters fail first.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include "orchard_nav/ros/any_durability_subscription.hpp"
#include "orchard_nav/ros/context.hpp"
#include "orchard_nav/ros/endpoint.hpp"
#include "orchard_nav/ros/logger.hpp"
#include "orchard_nav/ros/names.hpp"
#include "orchard_nav/ros/node_type_cache.hpp"
#include "orchard_nav/ros/parameters.hpp"
#include "orchard_nav/ros/ros_args.hpp"
#include "orchard_nav/ros/rosout.hpp"
#include "orchard_nav/ros/service.hpp"

namespace orchard_nav::ros {

struct NodeOptions {
  std::string name;      ///< default node name; `-r __node:=…` replaces it
  std::string ns = "/";  ///< default namespace; `-r __ns:=…` replaces it
  RosArgs args;          ///< remaps, parameter files and overrides
};

/// A repeating callback on the node's clock; stops when destroyed.
class Timer {
 public:
  Timer(Executor& executor, Executor::TimerId id) : executor_(executor), id_(id) {}
  ~Timer() { executor_.removeTimer(id_); }
  Timer(const Timer&) = delete;
  Timer& operator=(const Timer&) = delete;

 private:
  Executor& executor_;
  Executor::TimerId id_;
};

class ParameterServices;
class TypeDescriptionService;

class Node {
 public:
  /// @throws ParameterError for unreadable parameter files; std::invalid_argument for an
  /// invalid name or namespace.
  Node(Context& context, NodeOptions options);
  ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  const std::string& name() const { return name_; }
  const std::string& ns() const { return ns_; }
  std::string fullyQualifiedName() const { return ns_ == "/" ? "/" + name_ : ns_ + "/" + name_; }
  Logger& logger() { return logger_; }
  const Clock& clock() const { return *clock_; }
  Context& context() { return context_; }
  /// The executor serving this node: context.executor() when the node was constructed.
  Executor& executor() { return executor_; }
  ParameterStore& parameters() { return parameters_; }

  /// Checks that every given parameter was declared, then announces the node, starts its
  /// /rosout publisher (unless `--disable-rosout-logs`), serves the six parameter services and
  /// /parameter_events and `~/get_type_description`, and subscribes /clock with use_sim_time.
  /// @throws ParameterError naming the file and key.
  void finishParameters();

  /// The resolved, remapped ROS name for a topic or service name.
  std::string resolve(const std::string& name) const;

  template <typename Message>
  std::shared_ptr<Publisher<Message>> createPublisher(const std::string& topic, const Qos& qos) {
    requireFinished();
    types_.add(MessageTraits<Message>::kName);
    return std::make_shared<Publisher<Message>>(context_, ns_, name_, topicToDds(resolve(topic)),
                                                qos);
  }

  template <typename Message>
  std::shared_ptr<Subscription<Message>> createSubscription(
      const std::string& topic, const Qos& qos, typename Subscription<Message>::Callback callback,
      Delivery delivery = Delivery::kEverySample) {
    requireFinished();
    types_.add(MessageTraits<Message>::kName);
    return std::make_shared<Subscription<Message>>(context_, ns_, name_, topicToDds(resolve(topic)),
                                                   qos, std::move(callback), delivery);
  }

  /// A reliable subscription that hears volatile and transient-local publishers alike, with
  /// the latched sample of an earlier transient-local publisher (see
  /// any_durability_subscription.hpp): /plan, /waypoints, /waypoint_speeds.
  template <typename Message>
  std::shared_ptr<AnyDurabilitySubscription<Message>> createAnyDurabilitySubscription(
      const std::string& topic, std::int32_t depth,
      typename AnyDurabilitySubscription<Message>::Callback callback) {
    requireFinished();
    types_.add(MessageTraits<Message>::kName);
    return std::make_shared<AnyDurabilitySubscription<Message>>(
        context_, ns_, name_, topicToDds(resolve(topic)), depth, std::move(callback));
  }

  template <typename Service>
  std::shared_ptr<ServiceServer<Service>> createService(
      const std::string& name, typename ServiceServer<Service>::Handler handler,
      const Qos& qos = Qos::services()) {
    requireFinished();
    types_.add(Service::kName);
    return std::make_shared<ServiceServer<Service>>(context_, ns_, name_, resolve(name),
                                                    std::move(handler), qos);
  }

  template <typename Service>
  std::shared_ptr<ServiceClient<Service>> createClient(const std::string& name) {
    requireFinished();
    types_.add(Service::kName);
    return std::make_shared<ServiceClient<Service>>(context_, ns_, name_, resolve(name));
  }

  /// The types of every endpoint the node has created (`~/get_type_description` serves them);
  /// code that creates endpoints outside the factories above adds their types here.
  NodeTypeCache& types() { return types_; }

  /// A timer on the node's clock (sim time when use_sim_time is true).
  std::unique_ptr<Timer> createTimer(std::chrono::nanoseconds period,
                                     std::function<void()> callback);

 private:
  void requireFinished() const;

  Context& context_;
  Executor& executor_;
  NodeOptions options_;
  std::string name_;
  std::string ns_;
  Logger logger_;
  ParameterStore parameters_;
  std::unique_ptr<Clock> clock_;
  bool finished_ = false;
  std::shared_ptr<Subscription<rosgraph_msgs::msg::Clock>> clock_subscription_;
  NodeTypeCache types_;
  std::unique_ptr<ParameterServices> parameter_services_;
  std::unique_ptr<TypeDescriptionService> type_description_service_;
  std::shared_ptr<LogSink> rosout_;  ///< the /rosout publisher, unless --disable-rosout-logs
};

}  // namespace orchard_nav::ros
