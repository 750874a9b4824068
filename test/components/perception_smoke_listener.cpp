// By-hand smoke check of sim + perception (not a CTest): subscribes /obstacle_points for a few
// seconds and tells, for every point, what of the simulator's default world (the sim core's
// orchard, world_seed 1) it lies on: a trunk (within 0.25 m of its surface in the plane), a
// canopy (inside the ellipsoid grown by 0.25 m), or nothing. Run with the sim and perception
// nodes on the same ROS_DOMAIN_ID:
//   orchard_nav_sim & orchard_nav_perception --ros-args --params-file params/perception.yaml &
//   perception_smoke_listener [seconds]
#include <Eigen/Core>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iostream>
#include <memory>
#include <set>
#include <string>

#include "orchard_nav/ros/node.hpp"
#include "orchard_nav/sim/world.hpp"
#include "sim_world_file.hpp"

using namespace orchard_nav;

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::stod(argv[1]) : 5.0;
  const sim::World world(components::loadSimWorldFile("").world, 1);
  constexpr double kTolerance = 0.25;  // m; odometry noise and voxel centroids
  ros::Context context;
  ros::Node node(context, ros::NodeOptions{"perception_smoke_listener", "/", {}});
  node.finishParameters();
  std::size_t messages = 0, points = 0, on_trunk = 0, on_canopy = 0, unexplained = 0;
  std::set<std::size_t> trunks_seen;
  std::string frame;
  auto sub = node.createSubscription<sensor_msgs::msg::PointCloud2>(
      "/obstacle_points", ros::Qos::defaults(1),
      [&](const std::shared_ptr<const sensor_msgs::msg::PointCloud2>& m) {
        ++messages;
        frame = m->header().frame_id();
        for (std::size_t i = 0; i + 12 <= m->data().size(); i += m->point_step()) {
          float p[3];
          std::memcpy(p, m->data().data() + i, 12);
          ++points;
          bool explained = false;
          for (std::size_t t = 0; t < world.trees().size(); ++t) {
            const auto& tree = world.trees()[t];
            const double d = std::hypot(p[0] - tree.trunk.cx, p[1] - tree.trunk.cy);
            if (d <= tree.trunk.radius + kTolerance && p[2] <= tree.trunk.z_max + kTolerance) {
              ++on_trunk;
              trunks_seen.insert(t);
              explained = true;
              break;
            }
            if (tree.canopy) {
              const auto& c = *tree.canopy;
              const Eigen::Vector3d q = (Eigen::Vector3d(p[0], p[1], p[2]) - c.center)
                                            .cwiseQuotient((c.radii.array() + kTolerance).matrix());
              const double u = q.x(), v = q.y(), w = q.z();
              if (u * u + v * v + w * w <= 1.0) {
                ++on_canopy;
                explained = true;
                break;
              }
            }
          }
          if (!explained) {
            if (++unexplained <= 5) {
              std::cout << "unexplained point (" << p[0] << ", " << p[1] << ", " << p[2] << ")\n";
            }
          }
        }
      });
  context.executor().spinUntil([] { return false; },
                               std::chrono::milliseconds(static_cast<long>(seconds * 1000)));
  std::cout << messages << " /obstacle_points messages (frame '" << frame << "'), " << points
            << " points: " << on_trunk << " on a trunk (" << trunks_seen.size()
            << " distinct trunks), " << on_canopy << " in a canopy, " << unexplained
            << " elsewhere\n";
  return messages > 0 && on_trunk > 0 ? 0 : 1;
}
