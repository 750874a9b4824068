#include "orchard_nav/sim/real_time_pacer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace orchard_nav::sim {
namespace {

void requireIn(const char* name, double value, double low, bool low_open, double high) {
  const bool ok = std::isfinite(value) && (low_open ? value > low : value >= low) && value <= high;
  if (!ok) {
    throw std::invalid_argument(std::string("pacing.") + name + ": expected a value in " +
                                (low_open ? "(" : "[") + std::to_string(low) + ", " +
                                std::to_string(high) + "], got " + std::to_string(value));
  }
}

// Steps that reach `sim_seconds` to within half a step, as the tick loop counts them.
std::int64_t roundedSteps(double sim_seconds, double physics_dt) {
  return static_cast<std::int64_t>(std::floor(sim_seconds / physics_dt + 0.5));
}

}  // namespace

void PacingParameters::validate() const {
  requireIn("real_time_factor", real_time_factor, 0.0, true, 100.0);
  requireIn("physics_dt", physics_dt, 0.0, true, 0.1);
  requireIn("tick_period", tick_period, 0.0, true, 60.0);
  requireIn("max_catch_up", max_catch_up, 0.0, false, 1.0);
  requireIn("max_tick_advance", max_tick_advance, physics_dt, false, 10.0);
}

RealTimePacer::RealTimePacer(const PacingParameters& parameters) : parameters_(parameters) {
  parameters_.validate();
  lag_bound_ = parameters_.real_time_factor * parameters_.tick_period + parameters_.max_catch_up;
  max_steps_ = std::max<std::int64_t>(
      1, roundedSteps(std::min(lag_bound_, parameters_.max_tick_advance), parameters_.physics_dt));
}

std::int64_t RealTimePacer::stepsDue(double wall_now, double sim_time) {
  fell_behind_ = false;
  if (!anchored_) {
    anchored_ = true;
    wall_anchor_ = wall_now;
    sim_anchor_ = sim_time;
    return 0;
  }
  const double target = sim_anchor_ + parameters_.real_time_factor * (wall_now - wall_anchor_);
  double debt = target - sim_time;
  if (debt > lag_bound_) {
    // Re-anchor at now, lag_bound behind: the schedule continues from where the sim is.
    forgiven_ += debt - lag_bound_;
    fell_behind_ = true;
    wall_anchor_ = wall_now;
    sim_anchor_ = sim_time + lag_bound_;
    debt = lag_bound_;
  }
  return std::clamp<std::int64_t>(roundedSteps(debt, parameters_.physics_dt), 0, max_steps_);
}

}  // namespace orchard_nav::sim
