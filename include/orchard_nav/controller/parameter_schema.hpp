// The schema of controller::Parameters (one row per parameter: ROS name, member, range, unit,
// description, dynamic or read-only; see orchard_nav/parameters/schema.hpp).
#pragma once

#include "orchard_nav/controller/parameters.hpp"
#include "orchard_nav/parameters/schema.hpp"

namespace orchard_nav::controller {

/// The rows in the order the track controller node declares them. control_rate_hz is
/// `rate_hz` on the wire.
const parameters::Schema<Parameters>& parameterSchema();

/// The row of a Mode member of any struct (a string parameter, the three spellings as choices).
template <auto Member,
          class Struct = typename parameters::detail::MemberOf<decltype(Member)>::Class>
parameters::Field<Struct> modeField(const char* name, parameters::Mutability mutability,
                                    const char* description) {
  parameters::Field<Struct> row{{name,
                                 parameters::Type::kString,
                                 "",
                                 parameters::Range{},
                                 {"clipped_p2p", "unclipped_p2p", "pure_pursuit"},
                                 mutability,
                                 description,
                                 std::nullopt},
                                nullptr,
                                nullptr};
  row.get = [](const Struct& p) -> parameters::Value { return toString(p.*Member); };
  row.set = [](Struct& p, const parameters::Value& v) {
    p.*Member = modeFromString(std::get<std::string>(v));
  };
  return row;
}

}  // namespace orchard_nav::controller
