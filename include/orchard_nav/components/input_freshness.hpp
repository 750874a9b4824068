// When a consumer declares a wire input lost (the planner's /obstacle_points, the track
// controller's /local_plan and /odom): judged on the node's own clock of receipt and the
// stream's measured period, not on one fixed age alone.
//
// The input is lost at node time t when
//   t − t_r > timeout + grace,  grace = min(S, T̂)
// where t_r is the receipt of the last valid sample (node clock: sim time with use_sim_time),
// T̂ the stream's measured period (an exponential average of the intervals between receipts)
// and S how long this node itself did not run since t_r: the part of every gap between two
// noteRunning() calls (the owner's watchdog, due every watchdog_period) beyond one period.
//
// Why: a consumer that was starved (its process got no CPU on a loaded machine) wakes with its
// clock moved on, and its executor first takes whatever samples wait in its readers, so a
// sample that arrived meanwhile is never mistaken for a loss. What it cannot take is a sample
// its producer, starved alongside it on the same cores, has not sent yet: the grace lets that
// sample be up to one stream period late, and only by as long as the consumer itself was
// stalled. A real loss (a killed producer) while the consumer runs normally has S = 0 and
// stops the robot exactly as a fixed timeout would, within timeout + watchdog_period; one
// during a stall of the consumer stops it at most one period later. No DDS and no clock inside
// (the owner passes node time), so it is tested on its own
// (test/components/input_freshness_test.cpp).
#pragma once

#include <optional>

namespace orchard_nav::components {

class InputFreshness {
 public:
  /// watchdog_period [s] > 0: how often the owner calls noteRunning() (its watchdog timer).
  /// @throws std::invalid_argument if it is not positive and finite.
  explicit InputFreshness(double watchdog_period);

  /// A valid sample was taken at node time t [s].
  void received(double t);
  /// The owner ran at node time t [s] (call it from the watchdog, every watchdog_period).
  void noteRunning(double t);

  /// Whether any valid sample was received.
  bool everReceived() const { return last_receipt_.has_value(); }
  /// t − t_r [s]. @pre everReceived().
  double age(double t) const { return t - *last_receipt_; }
  /// min(S, T̂) [s] (0 before two samples).
  double grace() const;
  /// The node time after which the input is lost: t_r + timeout + grace(). @pre everReceived().
  double staleAt(double timeout) const { return *last_receipt_ + timeout + grace(); }
  /// Whether the input is lost at t for `timeout` [s]; true if no sample was ever received.
  bool stale(double t, double timeout) const { return !everReceived() || t > staleAt(timeout); }
  /// T̂ [s], 0 before two samples.
  double measuredPeriod() const { return period_.value_or(0.0); }
  /// S [s]: how long this node did not run since the last receipt.
  double ownStall() const { return own_stall_; }

 private:
  double watchdog_period_;
  std::optional<double> last_receipt_;
  std::optional<double> last_run_;
  std::optional<double> period_;
  double own_stall_ = 0.0;
};

}  // namespace orchard_nav::components
