// A core's parameter schema (orchard_nav/parameters/schema.hpp) as ROS 2 parameters: each row
// becomes a declaration whose descriptor (range, description, read_only) describe_parameters
// serves, and a set_parameters change is written into the core struct through the same row.
#pragma once

#include <string>
#include <vector>

#include "orchard_nav/parameters/schema.hpp"
#include "orchard_nav/ros/parameters.hpp"

namespace orchard_nav::ros {

/// The schema value as a ROS parameter value, and back (the same seven types).
ParameterValue toParameterValue(const parameters::Value& value);
parameters::Value fromParameterValue(const ParameterValue& value);

/// The descriptor of `field` with `default_value`: its description reads
/// "<description> [<unit>], <range or choices>"; min/max and their openness are the row's range
/// (each element's for an array), so the store refuses an open bound itself and
/// describe_parameters states it in additional_constraints.
template <class Struct>
ParameterDescriptor descriptorOf(const parameters::Field<Struct>& field,
                                 const parameters::Value& default_value) {
  ParameterDescriptor d;
  d.name = field.name;
  d.default_value = toParameterValue(default_value);
  d.description = field.description;
  if (*field.unit != '\0') d.description += std::string(" [") + field.unit + "]";
  if (parameters::isNumeric(field.type)) {
    d.description +=
        std::string(", ") + (parameters::isArray(field.type) ? "each " : "") + field.range.text();
    d.min = field.range.lo;
    d.max = field.range.hi;
    d.min_open = field.range.lo_open;
    d.max_open = field.range.hi_open;
    d.zero_allowed = field.range.zero_allowed;
  }
  d.choices = field.choices;
  d.size = field.size;
  d.dynamic = field.dynamic();
  return d;
}

/// Declares every row of `schema` in `store`, with the current `values` as defaults, and writes
/// the declared values (given by parameter files and -p, else the defaults) into `values`.
/// Call the core's validate() afterwards for the cross-field rules.
/// @throws ParameterError as ParameterStore::declare.
template <class Struct>
void declareSchema(ParameterStore& store, const parameters::Schema<Struct>& schema,
                   Struct& values) {
  for (const auto& field : schema.fields) {
    field.set(values, fromParameterValue(store.declare(descriptorOf(field, field.get(values)))));
  }
}

/// The names of the schema's dynamic rows (for ParameterStore::setDynamic).
template <class Struct>
std::vector<std::string> dynamicNames(const parameters::Schema<Struct>& schema) {
  std::vector<std::string> names;
  for (const auto& field : schema.fields) {
    if (field.dynamic()) names.push_back(field.name);
  }
  return names;
}

/// Writes the change `name` = `value` into `values` if `name` is a row of `schema`.
/// @pre the store has checked the value against the row's declaration (type, range, size).
/// @return whether `name` is a row of `schema`.
template <class Struct>
bool applyChange(const parameters::Schema<Struct>& schema, Struct& values, const std::string& name,
                 const ParameterValue& value) {
  const auto* field = schema.find(name);
  if (field == nullptr) return false;
  field->set(values, fromParameterValue(value));
  return true;
}

}  // namespace orchard_nav::ros
