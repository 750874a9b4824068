// The schemas of perception::Parameters and PoseBuffer::Parameters (one row per parameter: ROS
// name with `.` for nesting, member, range, unit, description, dynamic or read-only; see
// orchard_nav/parameters/schema.hpp).
#pragma once

#include "orchard_nav/parameters/schema.hpp"
#include "orchard_nav/perception/parameters.hpp"
#include "orchard_nav/perception/pose_buffer.hpp"

namespace orchard_nav::perception {

/// The pipeline's rows in the order the perception node declares them. decode.max_points is
/// `max_input_points` on the wire.
const parameters::Schema<Parameters>& parameterSchema();

/// The pose buffer's rows (`pose_buffer.history_s`, `pose_buffer.max_poses`).
const parameters::Schema<PoseBuffer::Parameters>& poseBufferSchema();

}  // namespace orchard_nav::perception
