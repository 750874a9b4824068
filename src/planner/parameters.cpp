#include "orchard_nav/planner/parameters.hpp"

#include <cmath>

#include "orchard_nav/planner/parameter_schema.hpp"

namespace orchard_nav::planner {

double Parameters::circumscribedRadius() const {
  return std::hypot(0.5 * robot_length, 0.5 * robot_width);
}

double Parameters::safeDistance() const { return circumscribedRadius() + safety_buffer; }

Eigen::Vector3d Parameters::sensorOrigin(const Pose2D& pose) const {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  return {pose.x + c * sensor_x - s * sensor_y, pose.y + s * sensor_x + c * sensor_y, sensor_z};
}

void Parameters::validate() const {
  const auto& schema = parameterSchema();
  schema.validate(*this);  // every row: type and range
  schema.require(nominal_speed <= max_speed, "nominal_speed",
                 "<= max_speed = " + parameters::format(max_speed), nominal_speed);
  const double window = horizon + window_margin + 1.0;
  schema.require(map_window_radius >= window, "map_window_radius",
                 ">= horizon + window_margin + 1 = " + parameters::format(window),
                 map_window_radius);
  schema.require(map_point_spacing <= astar_resolution, "map_point_spacing",
                 "<= astar_resolution = " + parameters::format(astar_resolution),
                 map_point_spacing);
}

}  // namespace orchard_nav::planner
