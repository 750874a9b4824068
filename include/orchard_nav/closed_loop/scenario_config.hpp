// An orchard_avoidance scenario file as a closed-loop configuration: the same world, seeds,
// footprint, task path and timeout as `orchard_nav run` uses, with each node's core parameters
// at their defaults (which are the values of params/<node>.yaml) plus the scenario's
// `nodes.<node>.<key>` overrides.
#pragma once

#include <cstdint>

#include "orchard_nav/closed_loop/closed_loop.hpp"
#include "orchard_nav/runner/scenario.hpp"

namespace orchard_nav::closed_loop {

/// The configuration of trial `trial` (0-based; its noise seed as the runner picks it).
/// Node overrides are supported for the keys the closed loop maps onto core parameters
/// (perception crop.*, planner cost weights, margins and horizon, the controller's
/// local_plan_mode and local_plan_lookahead); any other override throws std::invalid_argument
/// naming the key, so a scenario is never silently run with different parameters than the nodes
/// would get.
/// `variant` names one of the scenario's `variants:`, whose overrides apply after the scenario's;
/// empty runs the scenario's overrides alone.
/// @pre scenario.kind == kOrchardAvoidance (throws std::invalid_argument otherwise, and for an
///      unknown variant).
ClosedLoopConfig configFromScenario(const runner::Scenario& scenario, int trial,
                                    const std::string& variant = "");

}  // namespace orchard_nav::closed_loop
