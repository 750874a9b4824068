#include "sim_frames.hpp"

#include "orchard_nav/sim/sim_yaml.hpp"
#include "orchard_nav/sim/simulator.hpp"

namespace orchard_nav::bench {

std::vector<SimFrame> simulatedFrames(const std::string& world_file, int columns, int count,
                                      perception::Parameters& parameters) {
  const YAML::Node file = sim::loadYamlFile(world_file);
  sim::SimulatorParameters sim_parameters = sim::simulatorParametersFromYaml(file["sim"]);
  sim_parameters.lidar.columns = columns;
  sim::Simulator simulator(sim::World(sim::worldDescriptionFromYaml(file["world"]), 1),
                           sim_parameters, 1);
  const sim::LidarParameters& lidar = sim_parameters.lidar;
  parameters.sensor_frame = lidar.frame_id;
  parameters.mounting =
      perception::MountingPose{lidar.mount_x,    lidar.mount_y,     lidar.mount_z,
                               lidar.mount_roll, lidar.mount_pitch, lidar.mount_yaw};
  simulator.scan();  // the t = 0 scan: the first frame is one second in
  std::vector<SimFrame> frames;
  const sim::VelocityCommand drive{0.6, 0.0};
  while (static_cast<int>(frames.size()) < count) {
    simulator.step(drive, 1.0);
    std::optional<sim::LidarScan> scan = simulator.scan();
    if (!scan) {
      throw std::invalid_argument(world_file + ": the sim gave no scan (LiDAR disabled?)");
    }
    SimFrame frame;
    frame.cloud = std::move(scan->cloud);
    const Eigen::Isometry3d base = simulator.trueBasePose3d();
    perception::StampedPose pose;
    pose.stamp_ns = perception::toNanoseconds(frame.cloud.stamp_sec, frame.cloud.stamp_nanosec);
    pose.position = base.translation();
    pose.orientation = Eigen::Quaterniond(base.linear());
    frame.poses.insert(pose);
    frames.push_back(std::move(frame));
  }
  return frames;
}

}  // namespace orchard_nav::bench
