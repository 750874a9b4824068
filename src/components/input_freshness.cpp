#include "orchard_nav/components/input_freshness.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace orchard_nav::components {
namespace {

// Weight of the newest interval in T̂: about the last ten intervals count.
constexpr double kPeriodWeight = 0.1;

}  // namespace

InputFreshness::InputFreshness(double watchdog_period) : watchdog_period_(watchdog_period) {
  if (!(std::isfinite(watchdog_period) && watchdog_period > 0.0)) {
    throw std::invalid_argument("InputFreshness: watchdog_period must be positive and finite");
  }
}

void InputFreshness::received(double t) {
  if (last_receipt_ && t > *last_receipt_) {
    const double interval = t - *last_receipt_;
    period_ = period_ ? *period_ + kPeriodWeight * (interval - *period_) : interval;
  }
  last_receipt_ = t;
  own_stall_ = 0.0;
}

void InputFreshness::noteRunning(double t) {
  if (last_run_ && last_receipt_) {
    // Only the part of the gap after the last receipt: a stall the sample ended is over.
    const double since = std::max(*last_run_, *last_receipt_);
    const double gap = t - since;
    if (gap > 2.0 * watchdog_period_) own_stall_ += gap - watchdog_period_;
  }
  last_run_ = t;
}

double InputFreshness::grace() const { return std::min(own_stall_, measuredPeriod()); }

}  // namespace orchard_nav::components
