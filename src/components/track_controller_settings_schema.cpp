// The track controller node's own parameters (topics, time-outs, the /local_plan steering),
// in the same schema form as the core's (controller/parameter_schema.hpp).
#include "orchard_nav/components/track_controller_component.hpp"
#include "orchard_nav/controller/parameter_schema.hpp"

namespace orchard_nav::components {

const parameters::Schema<TrackControllerSettings>& trackControllerSettingsSchema() {
  using namespace orchard_nav::parameters;
  using S = TrackControllerSettings;
  constexpr auto kRo = Mutability::kReadOnly;
  constexpr auto kDyn = Mutability::kDynamic;
  static const Schema<S> kSchema{
      "track_controller",
      {
          controller::modeField<&S::local_plan_mode>("local_plan_mode", kRo,
                                                     "steering law for /local_plan"),
          field<&S::local_plan_lookahead>("local_plan_lookahead", "m", openClosed(0, 100), kDyn,
                                          "Pure Pursuit lookahead L for /local_plan"),
          field<&S::local_plan_spacing>(
              "local_plan_spacing", "m", zeroOr(closed(0.05, 100)), kRo,
              "P2P modes on /local_plan: waypoints this far apart along the plan, 0 = every pose"),
          field<&S::control_on_plan>(
              "control_on_plan", "", finite(), kRo,
              "run a control cycle (and publish /cmd_vel) on each new /local_plan too"),
          field<&S::odom_timeout>("odom_timeout", "s", closed(0.001, 60), kDyn,
                                  "odometry older than this stops the robot"),
          field<&S::plan_timeout>("plan_timeout", "s", closed(0.001, 60), kDyn,
                                  "a followed /local_plan older than this stops the robot"),
          field<&S::publish_stamped>(
              "publish_stamped", "", finite(), kRo,
              "publish geometry_msgs/TwistStamped instead of Twist on /cmd_vel"),
          field<&S::robot_base_frame>("robot_base_frame", "", finite(), kRo,
                                      "header.frame_id of a TwistStamped command"),
          field<&S::max_waypoints>("max_waypoints", "",
                                   closed(1, static_cast<double>(controller::kMaxWaypoints)), kRo,
                                   "longer PoseArray / Path / speed arrays are rejected"),
          field<&S::status_period>("status_period", "s", closed(0, 3600), kRo,
                                   "period of the status log line, 0 = off"),
      }};
  return kSchema;
}

}  // namespace orchard_nav::components
