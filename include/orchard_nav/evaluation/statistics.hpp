// Aggregation of a metric over trials.
#pragma once

#include <cstddef>
#include <vector>

namespace orchard_nav::evaluation {

/// Summary of the finite values of a metric over trials.
struct SummaryStatistics {
  /// Number of finite values used, and of values left out (NaN: e.g. no avoidance detected).
  std::size_t count = 0;
  std::size_t missing = 0;
  /// Mean x̄ = (1/n) Σ x_i; NaN when count == 0.
  double mean = 0.0;
  /// SAMPLE standard deviation s = sqrt(Σ (x_i − x̄)² / (n − 1)) (Bessel's correction, as the
  /// papers' "Std. Dev." over N = 10 trials is read); NaN when count < 2.
  double stddev = 0.0;
  /// Extremes of the finite values; NaN when count == 0.
  double min = 0.0;
  double max = 0.0;
};

/// Summarises `values`, skipping non-finite entries (counted in `missing`). +/-inf counts as
/// missing too.
SummaryStatistics summarize(const std::vector<double>& values);

}  // namespace orchard_nav::evaluation
