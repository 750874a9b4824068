// Number formatting for the nodes' log lines.
#pragma once

#include <ios>
#include <sstream>
#include <string>

namespace orchard_nav::components::text_format {

/// `value` in fixed notation with `digits` decimals, rounded as iostreams round
/// (fixed(3.14159, 2) == "3.14", fixed(2.0, 1) == "2.0").
inline std::string fixed(double value, int digits = 2) {
  std::ostringstream out;
  out.precision(digits);
  out << std::fixed << value;
  return out.str();
}

}  // namespace orchard_nav::components::text_format
