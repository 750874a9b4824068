#include "orchard_nav/evaluation/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace orchard_nav::evaluation {

SummaryStatistics summarize(const std::vector<double>& values) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  SummaryStatistics s;
  std::vector<double> finite;
  for (double v : values) {
    if (std::isfinite(v)) {
      finite.push_back(v);
    } else {
      ++s.missing;
    }
  }
  s.count = finite.size();
  if (finite.empty()) {
    s.mean = s.stddev = s.min = s.max = kNaN;
    return s;
  }
  double sum = 0.0;
  for (double v : finite) sum += v;
  s.mean = sum / static_cast<double>(s.count);
  double ss = 0.0;
  for (double v : finite) ss += (v - s.mean) * (v - s.mean);
  s.stddev = s.count < 2 ? kNaN : std::sqrt(ss / static_cast<double>(s.count - 1));
  const auto [lo, hi] = std::minmax_element(finite.begin(), finite.end());
  s.min = *lo;
  s.max = *hi;
  return s;
}

}  // namespace orchard_nav::evaluation
