// Benchmark frames from the simulator core (no DDS): the sim's LiDAR on an orchard world, as
// the closed loop and the main job see it.
#pragma once

#include <string>
#include <vector>

#include "orchard_nav/geometry/point_cloud_data.hpp"
#include "orchard_nav/perception/parameters.hpp"
#include "orchard_nav/perception/pose_buffer.hpp"

namespace orchard_nav::bench {

/// One scan and the odometry it is placed with.
struct SimFrame {
  PointCloudData cloud;
  perception::PoseBuffer poses;
};

/// `count` scans, one per second, of the sim driving straight down the alley at 0.6 m/s from
/// the world's initial pose, with the LiDAR at `columns` columns (64 beams); each frame's pose
/// buffer holds the true base_link pose at the scan. Sets `parameters`' sensor_frame and
/// mounting to the sim's LiDAR.
/// @param world_file YAML with the sections world: and sim: (sim/sim_yaml.hpp)
/// @throws std::invalid_argument for a bad file
std::vector<SimFrame> simulatedFrames(const std::string& world_file, int columns, int count,
                                      perception::Parameters& parameters);

}  // namespace orchard_nav::bench
