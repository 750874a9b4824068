// Real-time pacing of the simulator: how many physics steps a wall-clock tick takes, so that
// sim time follows real_time_factor × wall time while the sim keeps up, and a sim that falls
// behind (a stalled process, a slow LiDAR scan on a loaded machine) slows its world instead of
// catching up in a burst.
//
// Gazebo (gz-sim's SimulationRunner) paces the same way: it sleeps when ahead of the real-time
// factor and, when behind, simply runs the next step at once; time it could not compute is
// lost, never replayed as a burst of steps with old stamps. A real robot's sensors behave alike:
// a driver that was starved publishes its next sample late, not ten samples at once. Bursts are
// what trip consumers' fail-safes: odometry and clouds arrive back to back while sim time races
// ahead of the planner and controller processes, starved alongside the sim, so their outputs
// age by sim time they were never given wall time to compute.
//
// The schedule: target(w) = s₀ + real_time_factor · (w − w₀). At a tick at wall time w with the
// sim at s, the debt is d = target(w) − s. When d exceeds
//   lag_bound = real_time_factor · tick_period + max_catch_up
// (a tick's own share plus what the sim may make up), the anchor s₀ is moved so that
// d = lag_bound: the excess is forgiven (forgivenSeconds()), i.e. sim time advances by what the
// sim really computed. The tick then takes n = ⌊d / physics_dt + ½⌋ steps, at most
// ⌊max_tick_advance / physics_dt + ½⌋ (a tick far faster than real time still returns to the
// executor, which applies new commands, every max_tick_advance of sim time).
// No DDS and no clock inside: the caller passes wall time, so tests run a stalled sim on a fake
// clock.
#pragma once

#include <cstdint>

namespace orchard_nav::sim {

struct PacingParameters {
  double real_time_factor = 1.0;  ///< sim seconds per wall second, (0, 100]
  double physics_dt = 0.01;       ///< sim time per physics step [s], (0, 0.1]
  double tick_period = 0.01;      ///< wall time between ticks [s], (0, 60]
  /// Sim time [s] the sim may be behind its schedule beyond one tick's share, and make up in
  /// the following ticks: absorbs timer jitter without losing time, bounds every catch-up.
  /// [0, 1]; the default is one step, so a tick after a stall takes at most one step more than
  /// a normal tick.
  double max_catch_up = 0.01;
  /// Most sim time [s] one tick advances, [physics_dt, 10].
  double max_tick_advance = 0.05;

  /// Throws std::invalid_argument naming the first field out of range.
  void validate() const;
};

class RealTimePacer {
 public:
  /// Throws std::invalid_argument if the parameters do not validate.
  explicit RealTimePacer(const PacingParameters& parameters);

  /// The number of physics steps to take now, at wall time `wall_now` [s, any monotonic origin,
  /// non-decreasing between calls] with the simulation at `sim_time` [s]. The first call anchors
  /// the schedule (and returns 0). Forgives any debt beyond lag_bound (see the file comment).
  /// Never more than maxStepsPerTick().
  std::int64_t stepsDue(double wall_now, double sim_time);

  /// The most steps one tick takes: ⌊min(lag_bound, max_tick_advance) / physics_dt + ½⌋.
  std::int64_t maxStepsPerTick() const { return max_steps_; }
  /// Sim time [s] forgiven so far: how far the sim fell behind real_time_factor in total.
  double forgivenSeconds() const { return forgiven_; }
  /// Whether the last stepsDue() call forgave time (the sim could not keep its real-time factor).
  bool fellBehind() const { return fell_behind_; }

  const PacingParameters& parameters() const { return parameters_; }

 private:
  PacingParameters parameters_;
  double lag_bound_ = 0.0;
  std::int64_t max_steps_ = 0;
  bool anchored_ = false;
  double wall_anchor_ = 0.0;
  double sim_anchor_ = 0.0;
  double forgiven_ = 0.0;
  bool fell_behind_ = false;
};

}  // namespace orchard_nav::sim
