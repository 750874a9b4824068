#include "orchard_nav/ros/schema_parameters.hpp"

namespace orchard_nav::ros {

ParameterValue toParameterValue(const parameters::Value& value) {
  return std::visit([](const auto& x) { return ParameterValue(x); }, value);
}

parameters::Value fromParameterValue(const ParameterValue& value) {
  return std::visit([](const auto& x) { return parameters::Value(x); }, value);
}

}  // namespace orchard_nav::ros
