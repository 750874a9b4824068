#include "orchard_nav/controller/patterns.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace orchard_nav::controller {
namespace {

void requirePositive(const char* what, double value) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw std::invalid_argument(std::string("pattern: ") + what + " must be finite and > 0, got " +
                                std::to_string(value));
  }
}

// Number of equal intervals of at most `spacing` over `length`; the 1e-9 keeps an exact
// multiple (10 m / 0.5 m) from rounding up to one interval more.
std::size_t intervals(double length, double spacing) {
  const double n = std::ceil(length / spacing - 1e-9);
  if (n > static_cast<double>(kMaxWaypoints)) {
    throw std::invalid_argument("pattern: spacing too small for the pattern length");
  }
  return static_cast<std::size_t>(std::max(n, 1.0));
}

}  // namespace

std::string toString(Pattern pattern) {
  switch (pattern) {
    case Pattern::kStraight:
      return "straight";
    case Pattern::kCurved:
      return "curved";
    case Pattern::kZigZag:
      return "zigzag";
  }
  return "unknown";
}

Pattern patternFromString(const std::string& name) {
  if (name == "straight") return Pattern::kStraight;
  if (name == "curved") return Pattern::kCurved;
  if (name == "zigzag") return Pattern::kZigZag;
  throw std::invalid_argument("pattern '" + name + "': expected straight, curved or zigzag");
}

Mission straightPattern(double length, double spacing, double speed) {
  requirePositive("length", length);
  requirePositive("spacing", spacing);
  requirePositive("speed", speed);
  const std::size_t n = intervals(length, spacing);
  std::vector<Waypoint> w;
  for (std::size_t k = 0; k <= n; ++k) {
    w.push_back({{length * static_cast<double>(k) / static_cast<double>(n), 0.0, 0.0}, speed});
  }
  return Mission(std::move(w));
}

Mission curvedPattern(double radius, double length, double spacing, double speed) {
  requirePositive("radius", radius);
  requirePositive("length", length);
  requirePositive("spacing", spacing);
  requirePositive("speed", speed);
  const std::size_t n = intervals(length, spacing);
  std::vector<Waypoint> w;
  for (std::size_t k = 0; k <= n; ++k) {
    // Arc of the circle centred at (0, radius): angle phi swept from the start.
    const double phi = length * static_cast<double>(k) / static_cast<double>(n) / radius;
    w.push_back({{radius * std::sin(phi), radius * (1.0 - std::cos(phi)), phi}, speed});
  }
  return Mission(std::move(w));
}

Mission zigzagPattern(double leg_length, double leg_angle, std::size_t legs, double spacing,
                      double speed) {
  requirePositive("leg_length", leg_length);
  requirePositive("spacing", spacing);
  requirePositive("speed", speed);
  if (!(leg_angle > 0.0 && leg_angle < M_PI / 2.0)) {
    throw std::invalid_argument("pattern: zig-zag leg_angle must be in (0, pi/2)");
  }
  if (legs == 0) throw std::invalid_argument("pattern: zig-zag needs at least one leg");
  const std::size_t n = intervals(leg_length, spacing);
  std::vector<Waypoint> w;
  double x = 0.0;
  double y = 0.0;
  w.push_back({{x, y, leg_angle}, speed});
  for (std::size_t leg = 0; leg < legs; ++leg) {
    const double heading = leg % 2 == 0 ? leg_angle : -leg_angle;
    for (std::size_t k = 1; k <= n; ++k) {
      const double s = leg_length * static_cast<double>(k) / static_cast<double>(n);
      // Inner points take the leg heading; the corner takes the bisector (0 for +a/-a legs).
      const bool corner = k == n && leg + 1 < legs;
      w.push_back(
          {{x + s * std::cos(heading), y + s * std::sin(heading), corner ? 0.0 : heading}, speed});
    }
    x += leg_length * std::cos(heading);
    y += leg_length * std::sin(heading);
  }
  return Mission(std::move(w));
}

Mission makePattern(Pattern pattern, double spacing, double speed,
                    const PatternGeometry& geometry) {
  switch (pattern) {
    case Pattern::kStraight:
      return straightPattern(geometry.straight_length, spacing, speed);
    case Pattern::kCurved:
      return curvedPattern(geometry.curve_radius, geometry.curve_length, spacing, speed);
    case Pattern::kZigZag:
      return zigzagPattern(geometry.zigzag_leg_length, geometry.zigzag_leg_angle,
                           geometry.zigzag_legs, spacing, speed);
  }
  throw std::invalid_argument("pattern: unknown enumerator");
}

}  // namespace orchard_nav::controller
