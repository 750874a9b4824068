#include "orchard_nav/ros/parameter_services.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "orchard_nav/ros/node.hpp"
#include "orchard_nav/ros/parameter_messages.hpp"

namespace orchard_nav::ros {
namespace {

namespace msg = rcl_interfaces::msg;

// rcl_interfaces/msg/ParameterType.
constexpr std::uint8_t kNotSet = 0, kBool = 1, kInteger = 2, kDouble = 3, kString = 4,
                       kByteArray = 5, kBoolArray = 6, kIntegerArray = 7, kDoubleArray = 8,
                       kStringArray = 9;

std::uint8_t wireType(const ParameterValue& value) {
  static const std::uint8_t kTypes[] = {kBool,         kInteger,     kDouble,     kString,
                                        kIntegerArray, kDoubleArray, kStringArray};
  return kTypes[value.index()];
}

msg::ParameterValue toMessage(const ParameterValue& value) {
  msg::ParameterValue out;
  out.type(wireType(value));
  std::visit(
      [&out](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) out.bool_value(v);
        if constexpr (std::is_same_v<T, std::int64_t>) out.integer_value(v);
        if constexpr (std::is_same_v<T, double>) out.double_value(v);
        if constexpr (std::is_same_v<T, std::string>) out.string_value(v);
        if constexpr (std::is_same_v<T, std::vector<std::int64_t>>) out.integer_array_value(v);
        if constexpr (std::is_same_v<T, std::vector<double>>) out.double_array_value(v);
        if constexpr (std::is_same_v<T, std::vector<std::string>>) out.string_array_value(v);
      },
      value);
  return out;
}

// The value a request carries, or the reason it cannot be one of ours.
std::variant<ParameterValue, std::string> fromMessage(const std::string& name,
                                                      const msg::ParameterValue& value) {
  switch (value.type()) {
    case kBool:
      return ParameterValue(value.bool_value());
    case kInteger:
      return ParameterValue(static_cast<std::int64_t>(value.integer_value()));
    case kDouble:
      return ParameterValue(value.double_value());
    case kString:
      return ParameterValue(value.string_value());
    case kIntegerArray:
      return ParameterValue(std::vector<std::int64_t>(value.integer_array_value().begin(),
                                                      value.integer_array_value().end()));
    case kDoubleArray:
      return ParameterValue(value.double_array_value());
    case kStringArray:
      return ParameterValue(value.string_array_value());
    case kNotSet:
      return "parameter '" + name + "' cannot be undeclared (it has a static type)";
    case kByteArray:
    case kBoolArray:
      return "parameter '" + name + "': no parameter of this node is a byte or bool array";
    default:
      return "parameter '" + name + "': unknown ParameterType " + std::to_string(value.type());
  }
}

msg::ParameterDescriptor describe(const ParameterDescriptor& d) {
  msg::ParameterDescriptor out;
  out.name(d.name);
  out.type(wireType(d.default_value));
  out.description(d.description);
  out.read_only(!d.dynamic);
  out.additional_constraints(additionalConstraints(d));
  const bool real = std::holds_alternative<double>(d.default_value) ||
                    std::holds_alternative<std::vector<double>>(d.default_value);
  const bool integer = std::holds_alternative<std::int64_t>(d.default_value) ||
                       std::holds_alternative<std::vector<std::int64_t>>(d.default_value);
  // rcl's ranges are closed: an open bound is served as the bound (its refusal is stated in
  // additional_constraints, as rclcpp users write "> 0"), and a "0 = off" value widens the range.
  std::optional<double> lo = d.min;
  std::optional<double> hi = d.max;
  if (d.zero_allowed && lo && *lo > 0.0) lo = 0.0;
  if (d.zero_allowed && hi && *hi < 0.0) hi = 0.0;
  if ((lo || hi) && real) {
    msg::FloatingPointRange range;
    range.from_value(lo.value_or(std::numeric_limits<double>::lowest()));
    range.to_value(hi.value_or(std::numeric_limits<double>::max()));
    range.step(0.0);
    out.floating_point_range().push_back(range);
  } else if ((lo || hi) && integer) {
    // An integer range is exact: an open bound is the next integer inside it.
    constexpr auto kLowest = std::numeric_limits<std::int64_t>::lowest();
    constexpr auto kMax = std::numeric_limits<std::int64_t>::max();
    const bool lo_open = d.min_open && !(d.zero_allowed && lo != d.min);
    const bool hi_open = d.max_open && !(d.zero_allowed && hi != d.max);
    msg::IntegerRange range;
    range.from_value(!lo       ? kLowest
                     : lo_open ? static_cast<std::int64_t>(std::floor(*lo)) + 1
                               : static_cast<std::int64_t>(std::ceil(*lo)));
    range.to_value(!hi || *hi >= 9.2e18 ? kMax
                   : hi_open            ? static_cast<std::int64_t>(std::ceil(*hi)) - 1
                                        : static_cast<std::int64_t>(std::floor(*hi)));
    range.step(0);
    out.integer_range().push_back(range);
  }
  return out;
}

// rclcpp's list rule: a name is listed when no prefix is given and it is within `depth`
// (0 = any) dots, or when it is a prefix or lies under one within `depth` further levels.
bool listed(const std::string& name, const std::vector<std::string>& prefixes,
            std::uint64_t depth) {
  const auto dots = [](const std::string& s) {
    return static_cast<std::uint64_t>(std::count(s.begin(), s.end(), '.'));
  };
  if (prefixes.empty()) return depth == 0 || dots(name) < depth;
  for (const std::string& prefix : prefixes) {
    if (name == prefix) return true;
    if (name.rfind(prefix + ".", 0) == 0) {
      if (depth == 0 || dots(name.substr(prefix.size() + 1)) < depth) return true;
    }
  }
  return false;
}

}  // namespace

struct ParameterServices::Endpoints {
  explicit Endpoints(Executor& e) : executor(e) {}
  ~Endpoints() {
    if (startup_timer != 0) executor.removeTimer(startup_timer);
  }
  Executor& executor;
  Clock wall_clock;  // the start-up event waits in wall time, also with use_sim_time
  Executor::TimerId startup_timer = 0;
  int startup_polls = 0;
  std::shared_ptr<Publisher<msg::ParameterEvent>> events;
  std::shared_ptr<ServiceServer<GetParametersService>> get;
  std::shared_ptr<ServiceServer<GetParameterTypesService>> get_types;
  std::shared_ptr<ServiceServer<ListParametersService>> list;
  std::shared_ptr<ServiceServer<DescribeParametersService>> describe;
  std::shared_ptr<ServiceServer<SetParametersService>> set;
  std::shared_ptr<ServiceServer<SetParametersAtomicallyService>> set_atomically;
};

ParameterServices::ParameterServices(Node& node, ParameterStore& store)
    : endpoints_(std::make_unique<Endpoints>(node.executor())) {
  auto& e = *endpoints_;
  const std::string fq_name = node.fullyQualifiedName();
  e.events = node.createPublisher<msg::ParameterEvent>("/parameter_events", Qos::parameterEvents());
  const auto publish = [&node, fq_name, events = e.events](const ParameterChanges& values,
                                                           bool is_new) {
    msg::ParameterEvent event;
    const std::int64_t now = node.clock().nowNs();
    event.stamp().sec(static_cast<std::int32_t>(now / 1000000000));
    event.stamp().nanosec(static_cast<std::uint32_t>(now % 1000000000));
    event.node(fq_name);
    for (const auto& [name, value] : values) {
      msg::Parameter p;
      p.name(name);
      p.value(toMessage(value));
      (is_new ? event.new_parameters() : event.changed_parameters()).push_back(p);
    }
    events->publish(event);
  };
  // Checks and applies a request's parameters as one change.
  const auto apply = [&store, publish](const std::vector<msg::Parameter>& parameters) {
    ParameterChanges changes;
    for (const msg::Parameter& p : parameters) {
      auto value = fromMessage(p.name(), p.value());
      if (const auto* reason = std::get_if<std::string>(&value)) {
        return SetParametersOutcome{false, *reason};
      }
      changes.emplace_back(p.name(), std::get<ParameterValue>(std::move(value)));
    }
    SetParametersOutcome outcome = store.set(changes);
    if (outcome.successful && !changes.empty()) {
      ParameterChanges stored;
      for (const auto& [name, value] : changes) stored.emplace_back(name, store.find(name)->second);
      publish(stored, false);
    }
    return outcome;
  };
  const Qos qos = Qos::parameters();

  e.get = node.createService<GetParametersService>(
      "~/get_parameters",
      [&store](const auto& request, auto& response) {
        // As rclcpp: an undeclared name makes the whole answer empty.
        std::vector<msg::ParameterValue> values;
        for (const std::string& name : request.names()) {
          const auto* entry = store.find(name);
          if (entry == nullptr) return;
          values.push_back(toMessage(entry->second));
        }
        response.values(values);
      },
      qos);
  e.get_types = node.createService<GetParameterTypesService>(
      "~/get_parameter_types",
      [&store](const auto& request, auto& response) {
        std::vector<std::uint8_t> types;
        for (const std::string& name : request.names()) {
          const auto* entry = store.find(name);
          types.push_back(entry == nullptr ? kNotSet : wireType(entry->second));
        }
        response.types(types);
      },
      qos);
  e.list = node.createService<ListParametersService>(
      "~/list_parameters",
      [&store](const auto& request, auto& response) {
        msg::ListParametersResult result;
        for (const auto& [d, value] : store.declared()) {
          if (!listed(d.name, request.prefixes(), request.depth())) continue;
          result.names().push_back(d.name);
          const auto dot = d.name.rfind('.');
          if (dot == std::string::npos) continue;
          const std::string prefix = d.name.substr(0, dot);
          auto& prefixes = result.prefixes();
          if (std::find(prefixes.begin(), prefixes.end(), prefix) == prefixes.end()) {
            prefixes.push_back(prefix);
          }
        }
        response.result(result);
      },
      qos);
  e.describe = node.createService<DescribeParametersService>(
      "~/describe_parameters",
      [&store](const auto& request, auto& response) {
        std::vector<msg::ParameterDescriptor> descriptors;
        for (const std::string& name : request.names()) {
          const auto* entry = store.find(name);
          if (entry == nullptr) return;  // as rclcpp: empty when any name is undeclared
          descriptors.push_back(describe(entry->first));
        }
        response.descriptors(descriptors);
      },
      qos);
  e.set = node.createService<SetParametersService>(
      "~/set_parameters",
      [apply](const auto& request, auto& response) {
        // Each parameter on its own, as rclcpp's set_parameters.
        for (const msg::Parameter& p : request.parameters()) {
          const SetParametersOutcome outcome = apply({p});
          msg::SetParametersResult result;
          result.successful(outcome.successful);
          result.reason(outcome.reason);
          response.results().push_back(result);
        }
      },
      qos);
  e.set_atomically = node.createService<SetParametersAtomicallyService>(
      "~/set_parameters_atomically",
      [apply](const auto& request, auto& response) {
        const SetParametersOutcome outcome = apply(request.parameters());
        response.result().successful(outcome.successful);
        response.result().reason(outcome.reason);
      },
      qos);

  // The start-up event (new_parameters) is volatile: written before any reader has matched it
  // would reach no one, so it waits for the first subscriber, at most kStartupPolls x kStartupPoll
  // (5 s).
  constexpr std::chrono::milliseconds kStartupPoll(50);
  constexpr int kStartupPolls = 100;
  ParameterChanges initial;
  for (const auto& [d, value] : store.declared()) initial.emplace_back(d.name, value);
  e.startup_timer = e.executor.addTimer(kStartupPoll, e.wall_clock, [this, initial, publish] {
    auto& ep = *endpoints_;
    if (ep.events->matchedSubscriptions() == 0 && ++ep.startup_polls < kStartupPolls) return;
    publish(initial, true);
    ep.executor.removeTimer(ep.startup_timer);
    ep.startup_timer = 0;
  });
}

ParameterServices::~ParameterServices() = default;

}  // namespace orchard_nav::ros
