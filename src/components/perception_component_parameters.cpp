// PerceptionComponent::declareParameters: every perception::Parameters and
// PoseBuffer::Parameters field 1:1 (same name with `.` for nesting, same default and range),
// plus the node's own status_period. params/perception.yaml lists them all.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "orchard_nav/components/perception_component.hpp"

namespace orchard_nav::components {
namespace {

/// A core validate() message ("perception.voxel_size must be ...") as one naming the parameter
/// ("/perception: parameter 'voxel_size' must be ..."). `core_prefix` is how the core names
/// the struct, `parameter_prefix` how the parameters of that struct are named.
std::string parameterMessage(const std::string& node, std::string what,
                             const std::string& core_prefix, const std::string& parameter_prefix) {
  if (what.rfind(core_prefix, 0) != 0) return node + ": " + what;
  what = what.substr(core_prefix.size());
  const std::size_t space = what.find(' ');
  const std::string field = what.substr(0, space);
  const std::string rest = space == std::string::npos ? "" : what.substr(space);
  return node + ": parameter '" + parameter_prefix + field + "'" + rest;
}

}  // namespace

void PerceptionComponent::declareParameters() {
  auto& p = node_.parameters();
  const perception::Parameters d;  // the core's defaults
  perception::Parameters& c = params_;
  const auto real = [&p](const std::string& name, double value, const char* description,
                         std::optional<double> lo = std::nullopt,
                         std::optional<double> hi = std::nullopt) {
    return p.declare<double>(name, value, description, lo, hi);
  };
  const auto integer = [&p](const std::string& name, std::int64_t value, const char* description,
                            double lo, double hi) {
    return p.declare<std::int64_t>(name, value, description, lo, hi);
  };
  constexpr double kPi = 3.14159265358979323846;
  // Open lower bounds (> 0) are declared as >= 0 here and refused by validate() below.
  c.sensor_frame = p.declare<std::string>(
      "sensor_frame", d.sensor_frame,
      "frame_id the mounting pose belongs to; clouds in another frame are rejected, '' = any");
  c.mounting.x = real("mounting.x", d.mounting.x, "sensor x in base_link [m], finite");
  c.mounting.y = real("mounting.y", d.mounting.y, "sensor y in base_link [m], finite");
  c.mounting.z = real("mounting.z", d.mounting.z, "sensor z in base_link [m], finite");
  c.mounting.roll =
      real("mounting.roll", d.mounting.roll, "sensor roll in base_link [rad]", -kPi, kPi);
  c.mounting.pitch = real("mounting.pitch", d.mounting.pitch,
                          "sensor pitch in base_link [rad], + = nose down", -kPi / 2, kPi / 2);
  c.mounting.yaw = real("mounting.yaw", d.mounting.yaw, "sensor yaw in base_link [rad]", -kPi, kPi);
  const auto box = [&real](const std::string& name, perception::AxisBox& out,
                           const perception::AxisBox& value, const char* what) {
    const std::string text = std::string(what) + " [m], finite, min < max";
    out.min_x = real(name + ".min_x", value.min_x, text.c_str());
    out.max_x = real(name + ".max_x", value.max_x, text.c_str());
    out.min_y = real(name + ".min_y", value.min_y, text.c_str());
    out.max_y = real(name + ".max_y", value.max_y, text.c_str());
    out.min_z = real(name + ".min_z", value.min_z, text.c_str());
    out.max_z = real(name + ".max_z", value.max_z, text.c_str());
  };
  box("crop", c.crop, d.crop, "region of interest in base_link, also the ground grid's extent");
  c.min_range = real("min_range", d.min_range,
                     "returns closer than this to the sensor are dropped [m]", 0.0, 10.0);
  box("self_filter", c.self_filter, d.self_filter,
      "returns inside this base_link box (the robot) are dropped; all 0 = off");
  c.ground.cell_size =
      real("ground.cell_size", d.ground.cell_size, "ground grid cell edge [m]", 0.05, 5.0);
  c.ground.max_slope = real("ground.max_slope", d.ground.max_slope,
                            "steepest ground slope followed [rad], (0, 1.2]", 0.0, 1.2);
  c.ground.obstacle_height =
      real("ground.obstacle_height", d.ground.obstacle_height,
           "points higher than this above the ground estimate are obstacles [m], (0, 2]", 0.0, 2.0);
  c.ground.rank = static_cast<int>(integer(
      "ground.rank", d.ground.rank, "k: the k-th lowest point of a cell is its ground", 1, 64));
  c.predecimation_size =
      real("predecimation_size", d.predecimation_size,
           "scan-line thinning spacing before ground removal [m], 0 off or [0.01, voxel_size]", 0.0,
           2.0);
  c.voxel_size = real("voxel_size", d.voxel_size, "voxel grid edge [m]", 0.02, 2.0);
  c.outlier_radius = real("outlier_radius", d.outlier_radius,
                          "radius of the isolated-return test [m], (0, 5]", 0.0, 5.0);
  c.outlier_min_neighbors = static_cast<int>(
      integer("outlier_min_neighbors", d.outlier_min_neighbors,
              "a voxel needs this many others within outlier_radius, 0 = stage off", 0, 100));
  c.decode.max_points = static_cast<std::uint64_t>(
      integer("max_input_points", static_cast<std::int64_t>(d.decode.max_points),
              "clouds with more points (width x height) are rejected", 1, 2147483648.0));
  c.max_output_points = static_cast<std::size_t>(
      integer("max_output_points", static_cast<std::int64_t>(d.max_output_points),
              "cap on published points, uniformly subsampled above it", 1, 1e7));
  c.pose_tolerance_s =
      real("pose_tolerance_s", d.pose_tolerance_s,
           "a cloud with no odometry pose this close to its stamp is dropped [s]", 0.0, 10.0);

  const perception::PoseBuffer::Parameters b;
  pose_buffer_params_.history_s =
      real("pose_buffer.history_s", b.history_s,
           "odometry history kept behind the newest pose [s], (0, 3600]", 0.0, 3600.0);
  pose_buffer_params_.max_poses = static_cast<std::size_t>(
      integer("pose_buffer.max_poses", static_cast<std::int64_t>(b.max_poses),
              "cap on buffered odometry poses", 2, 1e6));

  settings_.status_period = real(
      "status_period", settings_.status_period,
      "period of the status line (counts, p50 time) on the node clock [s], (0, 3600]", 0.0, 3600.0);
  settings_.mounting_from_tf_static =
      p.declare<bool>("mounting_from_tf_static", settings_.mounting_from_tf_static,
                      "take base_link -> sensor_frame from /tf_static instead of mounting.*");
  const std::string node = node_.fullyQualifiedName();
  if (settings_.mounting_from_tf_static && params_.sensor_frame.empty()) {
    throw ros::ParameterError(node +
                              ": parameter 'mounting_from_tf_static' needs a sensor_frame (the "
                              "child frame to look up on /tf_static)");
  }
  if (!(settings_.status_period > 0.0)) {
    throw ros::ParameterError(node + ": parameter 'status_period' must be > 0 s (got " +
                              std::to_string(settings_.status_period) + ")");
  }
  try {
    params_.validate();
  } catch (const std::invalid_argument& e) {
    throw ros::ParameterError(parameterMessage(node, e.what(), "perception.", ""));
  }
  try {
    pose_buffer_params_.validate();
  } catch (const std::invalid_argument& e) {
    throw ros::ParameterError(
        parameterMessage(node, e.what(), "PoseBuffer::Parameters::", "pose_buffer."));
  }
}

}  // namespace orchard_nav::components
