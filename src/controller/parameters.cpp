#include "orchard_nav/controller/parameters.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace orchard_nav::controller {
namespace {

// Throws unless lo < value <= hi (or lo <= value <= hi with `closed_low`), naming the field.
void requireRange(const char* field, double value, double lo, double hi, bool closed_low) {
  const bool ok = std::isfinite(value) && (closed_low ? value >= lo : value > lo) && value <= hi;
  if (!ok) {
    std::ostringstream msg;
    msg << "controller parameter '" << field << "' = " << value << ": expected a value in "
        << (closed_low ? "[" : "(") << lo << ", " << hi << "]";
    throw std::invalid_argument(msg.str());
  }
}

}  // namespace

std::string toString(Mode mode) {
  switch (mode) {
    case Mode::kClippedP2P:
      return "clipped_p2p";
    case Mode::kUnclippedP2P:
      return "unclipped_p2p";
    case Mode::kPurePursuit:
      return "pure_pursuit";
  }
  return "unknown";
}

Mode modeFromString(const std::string& name) {
  if (name == "clipped_p2p") return Mode::kClippedP2P;
  if (name == "unclipped_p2p") return Mode::kUnclippedP2P;
  if (name == "pure_pursuit") return Mode::kPurePursuit;
  throw std::invalid_argument("controller parameter 'mode' = '" + name +
                              "': expected one of clipped_p2p, unclipped_p2p, pure_pursuit");
}

void Parameters::validate() const {
  requireRange("control_rate_hz", control_rate_hz, 0.0, 1000.0, false);
  requireRange("max_speed", max_speed, 0.0, 10.0, false);
  requireRange("v_nom", v_nom, 0.0, max_speed, false);
  requireRange("v_align", v_align, 0.0, max_speed, false);
  requireRange("v_min", v_min, 0.0, v_nom, false);
  requireRange("reach_radius", reach_radius, 0.0, 10.0, false);
  requireRange("heading_tolerance", heading_tolerance, 0.0, M_PI, false);
  if (heading_tolerance >= M_PI) {
    throw std::invalid_argument(
        "controller parameter 'heading_tolerance' must be below pi, or Align never triggers");
  }
  requireRange("distance_regularizer", distance_regularizer, 0.0, 10.0, false);
  requireRange("min_turning_radius", min_turning_radius, 0.0, 1000.0, false);
  requireRange("tangent_blending_radius", tangent_blending_radius, 0.0, 100.0, true);
  requireRange("goal_slowdown_distance", goal_slowdown_distance, 0.0, 100.0, true);
  requireRange("pause_duration", pause_duration, 0.0, 3600.0, true);
  requireRange("lookahead_distance", lookahead_distance, 0.0, 100.0, false);
  if (resample_spacing != 0.0) {
    requireRange("resample_spacing", resample_spacing, 0.01, 100.0, true);
  }
  if (mode != Mode::kClippedP2P && mode != Mode::kUnclippedP2P && mode != Mode::kPurePursuit) {
    throw std::invalid_argument("controller parameter 'mode' holds an unknown enumerator");
  }
}

}  // namespace orchard_nav::controller
