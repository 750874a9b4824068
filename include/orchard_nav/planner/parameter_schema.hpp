// The schema of planner::Parameters (one row per parameter: ROS name, member, range, unit,
// description, dynamic or read-only; see orchard_nav/parameters/schema.hpp).
#pragma once

#include "orchard_nav/parameters/schema.hpp"
#include "orchard_nav/planner/parameters.hpp"

namespace orchard_nav::planner {

/// The rows in the order the planner node declares them.
const parameters::Schema<Parameters>& parameterSchema();

}  // namespace orchard_nav::planner
