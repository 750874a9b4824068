// The side-by-side table of an orchard_avoidance scenario's variants (the ablation).
#pragma once

#include <string>
#include <vector>

#include "orchard_nav/runner/scenario_runner.hpp"

namespace orchard_nav::runner {

/// One row per variant (in `variants` order): trials, goal rate, collisions, and the Table 1
/// metrics (0.2 s samples, mean ± std over its evaluated trials), both spans of the manoeuvre.
std::string variantsTable(const std::vector<TrialRecord>& trials,
                          const std::vector<std::string>& variants);

}  // namespace orchard_nav::runner
