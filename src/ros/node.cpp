#include "orchard_nav/ros/node.hpp"

#include <stdexcept>
#include <string>

#include "orchard_nav/ros/layer_parameters.hpp"
#include "orchard_nav/ros/time.hpp"

#include "orchard_nav/ros/parameter_services.hpp"
#include "orchard_nav/ros/type_description_service.hpp"

namespace orchard_nav::ros {
namespace {

bool startsTypeDescriptionService(const ParameterStore& parameters) {
  for (const auto& [descriptor, value] : parameters.declared()) {
    if (descriptor.name == kStartTypeDescriptionService) return std::get<bool>(value);
  }
  return true;
}

std::string remappedNodeName(const NodeOptions& options) {
  std::string name = options.name;
  for (const RemapRule& r : options.args.remaps) {
    if (r.from == "__node" && (r.node.empty() || r.node == options.name)) name = r.to;
  }
  if (!isValidNodeName(name)) throw std::invalid_argument("invalid node name '" + name + "'");
  return name;
}

std::string remappedNamespace(const NodeOptions& options) {
  std::string ns = options.ns;
  for (const RemapRule& r : options.args.remaps) {
    if (r.from == "__ns" && (r.node.empty() || r.node == options.name)) ns = r.to;
  }
  return normaliseNamespace(ns);
}

std::string loggerName(const std::string& ns, const std::string& name) {
  // rcutils names a node's logger `ns.name` with dots for slashes.
  std::string out = ns == "/" ? name : ns.substr(1) + "/" + name;
  for (char& c : out) c = c == '/' ? '.' : c;
  return out;
}

// rcl: `--log-level NAME:=LEVEL` for this logger, else `--log-level LEVEL`, else the default.
LogLevel loggerThreshold(const RosArgs& args, const std::string& logger_name) {
  const auto it = args.logger_levels.find(logger_name);
  if (it != args.logger_levels.end()) return it->second;
  return args.log_level.value_or(Logger::defaultThreshold());
}

std::string fqName(const std::string& ns, const std::string& name) {
  return ns == "/" ? "/" + name : ns + "/" + name;
}

}  // namespace

Node::Node(Context& context, NodeOptions options)
    : context_(context),
      executor_(context.executor()),
      options_(std::move(options)),
      name_(remappedNodeName(options_)),
      ns_(remappedNamespace(options_)),
      logger_(loggerName(ns_, name_), loggerThreshold(options_.args, loggerName(ns_, name_)),
              options_.args.stdout_logs),
      parameters_(fqName(ns_, name_), options_.args) {
  const bool use_sim_time =
      parameters_.declare<bool>(kUseSimTime, false, "follow /clock instead of the system clock");
  clock_ = std::make_unique<Clock>(use_sim_time);
  // rclcpp's NodeOptions::start_type_description_service, a read-only parameter as in Jazzy.
  parameters_.declare<bool>(kStartTypeDescriptionService, true,
                            "serve ~/get_type_description (read only, as rclcpp declares it)");
}

Node::~Node() {
  type_description_service_.reset();
  parameter_services_.reset();
  clock_subscription_.reset();
  logger_.setSink(nullptr);
  rosout_.reset();
  if (finished_) context_.removeNode(ns_, name_);
}

void Node::finishParameters() {
  if (finished_) return;
  parameters_.checkAllDeclared();
  context_.addNode(ns_, name_);
  finished_ = true;
  if (options_.args.rosout_logs) {
    rosout_ = makeRosoutPublisher(context_, ns_, name_);
    types_.add("rcl_interfaces/msg/Log");
    logger_.setSink(rosout_);
  }
  parameter_services_ = std::make_unique<ParameterServices>(*this, parameters_);
  if (startsTypeDescriptionService(parameters_)) {
    type_description_service_ = std::make_unique<TypeDescriptionService>(*this, types_);
  }
  if (clock_->isSimTime()) {
    clock_subscription_ = createSubscription<rosgraph_msgs::msg::Clock>(
        "/clock", Qos::bestEffortLatest(),
        [this](const std::shared_ptr<const rosgraph_msgs::msg::Clock>& msg) {
          if (!isNormalised(msg->clock())) {
            logger().logThrottled(LogLevel::kWarn, "bad_clock", std::chrono::seconds(1),
                                  "/clock sample ignored: nanosec " +
                                      std::to_string(msg->clock().nanosec()) + " is not below 1e9");
            return;
          }
          clock_->setSimTime(toNanoseconds(msg->clock()));
          executor().wake();
        });
  }
}

std::string Node::resolve(const std::string& name) const {
  return remapName(resolveName(name, ns_, name_), options_.args.remaps, ns_, name_);
}

std::unique_ptr<Timer> Node::createTimer(std::chrono::nanoseconds period,
                                         std::function<void()> callback) {
  return std::make_unique<Timer>(executor(),
                                 executor().addTimer(period, *clock_, std::move(callback)));
}

void Node::requireFinished() const {
  if (!finished_) {
    throw std::logic_error("node " + fqName(ns_, name_) +
                           ": declare parameters and call finishParameters() before creating "
                           "endpoints");
  }
}

}  // namespace orchard_nav::ros
