#include "orchard_nav/ros/schema_parameters.hpp"

namespace orchard_nav::ros {

ParameterValue toParameterValue(const parameters::Value& value) {
  return std::visit([](const auto& x) { return ParameterValue(x); }, value);
}

parameters::Value fromParameterValue(const ParameterValue& value) {
  if (const auto* b = std::get_if<bool>(&value)) return *b;
  if (const auto* i = std::get_if<std::int64_t>(&value)) return *i;
  if (const auto* d = std::get_if<double>(&value)) return *d;
  if (const auto* s = std::get_if<std::string>(&value)) return *s;
  throw ParameterError("an array value where the schema expects a bool, integer, double or string");
}

}  // namespace orchard_nav::ros
