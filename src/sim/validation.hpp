// Private helpers for the Parameters::validate() functions of the sim library.
#pragma once

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace orchard_nav::sim::detail {

/// Throws std::invalid_argument("<owner>: <field> = <value>, expected <expected>") unless ok.
template <class T>
void require(bool ok, const char* owner, const std::string& field, const T& value,
             const char* expected) {
  if (ok) {
    return;
  }
  std::ostringstream msg;
  msg << owner << ": " << field << " = " << value << ", expected " << expected;
  throw std::invalid_argument(msg.str());
}

/// A finite value in [lo, hi].
inline void requireRange(const char* owner, const std::string& field, double value, double lo,
                         double hi, const char* expected) {
  require(std::isfinite(value) && value >= lo && value <= hi, owner, field, value, expected);
}

/// A finite value > 0.
inline void requirePositive(const char* owner, const std::string& field, double value) {
  require(std::isfinite(value) && value > 0.0, owner, field, value, "a finite value > 0");
}

/// A finite value ≥ 0.
inline void requireNonNegative(const char* owner, const std::string& field, double value) {
  require(std::isfinite(value) && value >= 0.0, owner, field, value, "a finite value >= 0");
}

/// Any finite value.
inline void requireFinite(const char* owner, const std::string& field, double value) {
  require(std::isfinite(value), owner, field, value, "a finite value");
}

}  // namespace orchard_nav::sim::detail
