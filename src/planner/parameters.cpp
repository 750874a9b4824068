#include "orchard_nav/planner/parameters.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace orchard_nav::planner {
namespace {

void require(bool ok, const char* field, const std::string& expected, double value) {
  if (!ok) {
    throw std::invalid_argument("planner parameter '" + std::string(field) + "' must be " +
                                expected + " (got " + std::to_string(value) + ")");
  }
}

void requireRange(double v, const char* field, double lo, double hi, bool lo_open) {
  const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi;
  require(ok, field,
          std::string("in ") + (lo_open ? "(" : "[") + std::to_string(lo) + ", " +
              std::to_string(hi) + "]",
          v);
}

void requirePositive(double v, const char* field) {
  require(std::isfinite(v) && v > 0.0, field, "finite and > 0", v);
}

void requireNonNegative(double v, const char* field) {
  require(std::isfinite(v) && v >= 0.0, field, "finite and >= 0", v);
}

}  // namespace

double Parameters::circumscribedRadius() const {
  return std::hypot(0.5 * robot_length, 0.5 * robot_width);
}

double Parameters::safeDistance() const { return circumscribedRadius() + safety_buffer; }

Eigen::Vector3d Parameters::sensorOrigin(const Pose2D& pose) const {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  return {pose.x + c * sensor_x - s * sensor_y, pose.y + s * sensor_x + c * sensor_y, sensor_z};
}

void Parameters::validate() const {
  requirePositive(robot_length, "robot_length");
  requirePositive(robot_width, "robot_width");
  requireNonNegative(safety_buffer, "safety_buffer");
  require(spline_degree >= 2 && spline_degree <= 5, "spline_degree", "an integer in [2, 5]",
          spline_degree);
  requireRange(knot_interval, "knot_interval", 0.0, 5.0, true);
  requireRange(horizon, "horizon", 0.0, 100.0, true);
  requirePositive(max_speed, "max_speed");
  requireRange(nominal_speed, "nominal_speed", 0.0, max_speed, true);
  requirePositive(lambda_smoothness, "lambda_smoothness");
  requirePositive(lambda_collision, "lambda_collision");
  requireNonNegative(lambda_feasibility, "lambda_feasibility");
  requireNonNegative(lambda_velocity, "lambda_velocity");
  requireNonNegative(lambda_acceleration, "lambda_acceleration");
  requireNonNegative(lambda_curvature, "lambda_curvature");
  requireNonNegative(lambda_path, "lambda_path");
  requireNonNegative(lambda_clearance, "lambda_clearance");
  requirePositive(curvature_max, "curvature_max");
  requirePositive(max_acceleration, "max_acceleration");
  requireRange(astar_resolution, "astar_resolution", 0.02, 1.0, false);
  requireRange(clearance_margin, "clearance_margin", 0.0, 1.0, false);
  requireRange(rejoin_length_per_offset, "rejoin_length_per_offset", 0.5, 20.0, false);
  requireRange(window_margin, "window_margin", 0.5, 50.0, false);
  requireRange(map_window_radius, "map_window_radius", 1.0, 1000.0, false);
  require(map_window_radius >= horizon + window_margin + 1.0, "map_window_radius",
          ">= horizon + window_margin + 1 = " + std::to_string(horizon + window_margin + 1.0),
          map_window_radius);
  require(map_prob_hit > 0.5 && map_prob_hit < 1.0, "map_prob_hit", "in (0.5, 1)", map_prob_hit);
  require(map_prob_miss > 0.0 && map_prob_miss < 0.5, "map_prob_miss", "in (0, 0.5)",
          map_prob_miss);
  require(map_clamp_min > 0.0 && map_clamp_min < 0.5, "map_clamp_min", "in (0, 0.5)",
          map_clamp_min);
  require(map_clamp_max > 0.5 && map_clamp_max < 1.0, "map_clamp_max", "in (0.5, 1)",
          map_clamp_max);
  requireRange(map_point_spacing, "map_point_spacing", 0.0, astar_resolution, true);
  requireNonNegative(map_miss_height_tolerance, "map_miss_height_tolerance");
  require(std::isfinite(sensor_x), "sensor_x", "finite", sensor_x);
  require(std::isfinite(sensor_y), "sensor_y", "finite", sensor_y);
  require(std::isfinite(sensor_z), "sensor_z", "finite", sensor_z);
  require(max_iterations >= 1 && max_iterations <= 100000, "max_iterations",
          "an integer in [1, 100000]", max_iterations);
  requireRange(max_solve_time, "max_solve_time", 0.0, 10.0, true);
  require(std::isfinite(gradient_tolerance) && gradient_tolerance > 0.0 && gradient_tolerance < 1.0,
          "gradient_tolerance", "in (0, 1)", gradient_tolerance);
  require(std::isfinite(relative_cost_tolerance) && relative_cost_tolerance >= 0.0 &&
              relative_cost_tolerance < 1.0,
          "relative_cost_tolerance", "in [0, 1)", relative_cost_tolerance);
  require(max_retries >= 0 && max_retries <= 10, "max_retries", "an integer in [0, 10]",
          max_retries);
  requireRange(retry_collision_gain, "retry_collision_gain", 1.0, 100.0, false);
  requireRange(check_min_step, "check_min_step", 0.0, 0.5, true);
  requirePositive(hot_start_max_deviation, "hot_start_max_deviation");
  requireRange(output_spacing, "output_spacing", 0.01, 2.0, false);
  require(max_obstacle_points >= 1, "max_obstacle_points", ">= 1", max_obstacle_points);
  require(max_path_points >= 2, "max_path_points", ">= 2", max_path_points);
}

}  // namespace orchard_nav::planner
