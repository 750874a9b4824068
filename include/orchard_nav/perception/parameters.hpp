// Parameters of the obstacle-cloud pipeline (params/perception.yaml maps onto these fields).
// Units follow REP 103: metres, radians, seconds.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "orchard_nav/perception/cloud_decoder.hpp"

namespace orchard_nav::perception {

/// Pose of the sensor frame in base_link (T_base_sensor), as a static transform publisher
/// would give it: translation then R = Rz(yaw) Ry(pitch) Rx(roll).
struct MountingPose {
  double x = 0.0;      ///< m, forward of base_link. Default 0. Any finite value.
  double y = 0.0;      ///< m, left of base_link. Default 0. Any finite value.
  double z = 1.0;      ///< m, above base_link. Default 1.0 (mast-mounted Ouster). Finite.
  double roll = 0.0;   ///< rad. Default 0. Range [-pi, pi].
  double pitch = 0.0;  ///< rad. Default 0. Range [-pi/2, pi/2].
  double yaw = 0.0;    ///< rad. Default 0. Range [-pi, pi].
};

/// Axis-aligned box in base_link (min < max on every axis).
struct AxisBox {
  double min_x = 0.0, max_x = 0.0;  ///< m
  double min_y = 0.0, max_y = 0.0;  ///< m
  double min_z = 0.0, max_z = 0.0;  ///< m
};

/// Ground removal by a slope-limited lower envelope on a 2D grid (see ground_filter.hpp).
struct GroundParameters {
  /// Grid cell edge, m. Default 0.5. Range [0.05, 5]. Small enough that the ground is nearly
  /// flat inside a cell (rise = cell * tan(slope): 4 cm at 5 deg), large enough that each cell
  /// near the obstacles of interest holds several ground returns.
  double cell_size = 0.5;
  /// Steepest ground slope the envelope follows, rad. Default 0.26 (15 deg). Range (0, 1.2].
  /// A cell whose low points rise faster than this above its neighbours is an obstacle top.
  double max_slope = 0.26;
  /// Points higher than this above the local ground estimate are obstacles, m. Default 0.15.
  /// Range (0, 2]. Must exceed ground noise + cell_size * tan(actual slope).
  double obstacle_height = 0.15;
  /// The k-th lowest point of a cell is its ground height, so that k-1 spurious low returns
  /// (multipath, noise) do not pull the estimate down. Default 3. Range [1, 64].
  int rank = 3;
};

struct Parameters {
  /// The frame_id the mounting pose belongs to (e.g. "os_sensor"); a cloud in another frame
  /// is rejected, since applying this mounting pose to it would misplace every point.
  /// Default "" (accept any frame_id).
  std::string sensor_frame;
  /// Sensor pose in base_link. Default: 1 m above base_link, level, facing forward.
  MountingPose mounting;
  /// Region of interest in base_link; points outside are dropped first. Default
  /// x [-10, 20], y [-10, 10], z [-2, 3] m. The z range must include the ground where its
  /// slope differs from the robot's (5 deg steeper, 20 m ahead: 1.75 m off base_link's plane),
  /// since ground removal needs ground returns around every obstacle. The ground grid covers
  /// this box's x/y extent.
  AxisBox crop{-10.0, 20.0, -10.0, 10.0, -2.0, 3.0};
  /// Returns closer than this to the sensor origin are dropped, m. Default 0.3. Range
  /// [0, 10]. Drivers report a missing return either as NaN (skipped by the decoder) or as a
  /// point at (or within centimetres of) the sensor origin: this catches the latter.
  double min_range = 0.3;
  /// Returns from the robot itself (base_link box) are dropped. Default x [-0.6, 0.6],
  /// y [-0.5, 0.5], z [-0.2, 1.2] m. Set every bound to 0 to disable.
  AxisBox self_filter{-0.6, 0.6, -0.5, 0.5, -0.2, 1.2};
  GroundParameters ground;
  /// Pre-decimation spacing, m: a point closer than this to the previously kept point of
  /// the scan line is dropped before ground removal and PCL's voxel grid. Default 0.05.
  /// Range 0 (off) or [0.01, voxel_size]. Thins the dense near field (most of a frame) at one
  /// distance test per point.
  double predecimation_size = 0.05;
  /// Edge of PCL's voxel grid (centroid per voxel), m. Default 0.1. Range [0.02, 2].
  double voxel_size = 0.1;
  /// Radius of the isolated-return test, m. Default 0.3. Range (0, 5].
  double outlier_radius = 0.3;
  /// A voxel survives if at least this many other voxels lie within outlier_radius.
  /// Default 2. Range [0, 100]; 0 disables the stage.
  int outlier_min_neighbors = 2;
  /// Decoder limits: decode.max_points (named max_input_points in messages and YAML) is the
  /// largest width*height accepted. Default 4,194,304. Range [1, 2^31].
  DecodeLimits decode;
  /// Cap on output points; above it the output is uniformly subsampled. Default 100,000.
  /// Range [1, 10,000,000].
  std::size_t max_output_points = 100'000;
  /// A cloud is dropped when no odometry pose lies within this of its stamp, s.
  /// Default 0.1 (one 10 Hz scan). Range [0, 10].
  double pose_tolerance_s = 0.1;

  /// Checks every row of parameterSchema() (perception/parameter_schema.hpp) and the
  /// cross-field rules: min < max on each axis of crop and of self_filter (unless all 0),
  /// predecimation_size <= voxel_size, at most 2e9 voxels in the crop box.
  /// @throws parameters::ParameterValueError (a std::invalid_argument) naming the first
  /// parameter out of range by its ROS name (e.g. "perception parameter 'voxel_size' must be a
  /// double in [0.02, 2] (got 0)").
  void validate() const;
};

}  // namespace orchard_nav::perception
