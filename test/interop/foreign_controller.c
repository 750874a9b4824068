/* orchard_nav_test_foreign_controller: a stand-in for orchard_nav_track_controller written
 * against another DDS vendor (Cyclone DDS, C99), for the node-swap test. It speaks only the
 * wire contract of docs/design.md section 2, with the QoS a ROS 2 node would use:
 *
 *   /odom       nav_msgs/Odometry        sub, best effort keep last 1
 *   /waypoints  geometry_msgs/PoseArray  sub, reliable transient local depth 1 (the goal is the
 *                                        first pose of the latest array)
 *   /cmd_vel    geometry_msgs/Twist      pub, reliable keep last 10, every 20 ms of wall time
 *
 * Control law (a plain proportional "go to goal", deliberately not ours): with d the distance
 * to the goal and e the heading error towards it, wrapped to (-pi, pi],
 *   omega = clamp(kOmegaGain * e, +-kOmegaMax)
 *   v = clamp(kSpeedGain * d, 0, kSpeedMax) * max(0, cos e)
 * and v = omega = 0 once d < kGoalTolerance, before a goal and odometry arrived, or when the
 * odometry is older than kOdomTimeout (wall time).
 *
 * Prints one line per event for the test: "GOAL x y" when a goal arrives, "ARRIVED x y" the
 * first time the goal is reached. Ends on SIGTERM/SIGINT after writing a zero Twist (exit 0) or
 * after 60 s; exits 1 when a DDS call fails and 2 for a bad ROS_DOMAIN_ID. */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dds/dds.h"

#define CYCLONE_PROGRAM_NAME "foreign_controller"
#include "cyclone_program.h"
#include "geometry_msgs/msg/PoseArray.h"
#include "geometry_msgs/msg/Twist.h"
#include "nav_msgs/msg/Odometry.h"

static const double kSpeedGain = 0.8;     /* [1/s] */
static const double kSpeedMax = 0.5;      /* [m/s] */
static const double kOmegaGain = 1.5;     /* [1/s] */
static const double kOmegaMax = 1.0;      /* [rad/s] */
static const double kGoalTolerance = 0.1; /* [m] */
static const dds_duration_t kOdomTimeout = DDS_MSECS(500);
static const dds_duration_t kPeriod = DDS_MSECS(20);

static double clamp(double x, double lo, double hi) { return x < lo ? lo : (x > hi ? hi : x); }

static double wrap(double a) {
  const double pi = 3.14159265358979323846;
  while (a > pi) a -= 2.0 * pi;
  while (a <= -pi) a += 2.0 * pi;
  return a;
}

typedef struct {
  int has_pose, has_goal, arrived;
  double x, y, yaw, goal_x, goal_y;
  dds_time_t pose_time;
} state_t;

static void take_odometry(dds_entity_t reader, state_t* s) {
  void* samples[1] = {NULL};
  dds_sample_info_t info;
  while (dds_take(reader, samples, &info, 1, 1) > 0) {
    if (info.valid_data) {
      const nav_msgs_msg_dds__Odometry_* m = samples[0];
      const geometry_msgs_msg_dds__Quaternion_* q = &m->pose.pose.orientation;
      s->x = m->pose.pose.position.x;
      s->y = m->pose.pose.position.y;
      s->yaw = atan2(2.0 * (q->w * q->z + q->x * q->y), 1.0 - 2.0 * (q->y * q->y + q->z * q->z));
      s->has_pose = 1;
      s->pose_time = dds_time();
    }
    dds_return_loan(reader, samples, 1);
  }
}

static void take_waypoints(dds_entity_t reader, state_t* s) {
  void* samples[1] = {NULL};
  dds_sample_info_t info;
  while (dds_take(reader, samples, &info, 1, 1) > 0) {
    const geometry_msgs_msg_dds__PoseArray_* m = samples[0];
    if (info.valid_data && m->poses._length > 0) {
      s->goal_x = m->poses._buffer[0].position.x;
      s->goal_y = m->poses._buffer[0].position.y;
      s->has_goal = 1;
      s->arrived = 0;
      printf("GOAL %.3f %.3f\n", s->goal_x, s->goal_y);
      fflush(stdout);
    }
    dds_return_loan(reader, samples, 1);
  }
}

/* The command for the current state (see the control law above). */
static geometry_msgs_msg_dds__Twist_ command(state_t* s) {
  geometry_msgs_msg_dds__Twist_ cmd;
  memset(&cmd, 0, sizeof cmd);
  if (!s->has_goal || !s->has_pose || dds_time() - s->pose_time > kOdomTimeout) return cmd;
  const double dx = s->goal_x - s->x, dy = s->goal_y - s->y;
  const double d = sqrt(dx * dx + dy * dy);
  if (d < kGoalTolerance) {
    if (!s->arrived) {
      printf("ARRIVED %.3f %.3f\n", s->x, s->y);
      fflush(stdout);
    }
    s->arrived = 1;
    return cmd;
  }
  const double e = wrap(atan2(dy, dx) - s->yaw);
  cmd.angular.z = clamp(kOmegaGain * e, -kOmegaMax, kOmegaMax);
  cmd.linear.x = clamp(kSpeedGain * d, 0.0, kSpeedMax) * fmax(0.0, cos(e));
  return cmd;
}

int main(void) {
  install_stop_signals();

  const dds_entity_t participant =
      check(dds_create_participant(parse_domain(), NULL, NULL), "participant");
  /* The sim's odometry is best effort; the mission is latched (transient local), as a
   * mission publisher sends it; the command is rmw_qos_profile_default. */
  dds_qos_t* qos = create_ros_qos(DDS_RELIABILITY_BEST_EFFORT, DDS_DURABILITY_VOLATILE, 1);
  const dds_entity_t odom =
      create_ros_reader(participant, &nav_msgs_msg_dds__Odometry__desc, "rt/odom", qos);
  dds_delete_qos(qos);
  qos = create_ros_qos(DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_TRANSIENT_LOCAL, 1);
  const dds_entity_t waypoints =
      create_ros_reader(participant, &geometry_msgs_msg_dds__PoseArray__desc, "rt/waypoints", qos);
  dds_delete_qos(qos);
  qos = create_ros_qos(DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_VOLATILE, 10);
  const dds_entity_t cmd_vel =
      create_ros_writer(participant, &geometry_msgs_msg_dds__Twist__desc, "rt/cmd_vel", qos);
  dds_delete_qos(qos);

  state_t state;
  memset(&state, 0, sizeof state);
  const dds_time_t deadline = dds_time() + DDS_SECS(60);
  while (!stop_requested && dds_time() < deadline) {
    take_waypoints(waypoints, &state);
    take_odometry(odom, &state);
    const geometry_msgs_msg_dds__Twist_ cmd = command(&state);
    check(dds_write(cmd_vel, &cmd), "cmd_vel write");
    dds_sleepfor(kPeriod);
  }
  geometry_msgs_msg_dds__Twist_ zero;
  memset(&zero, 0, sizeof zero);
  check(dds_write(cmd_vel, &zero), "cmd_vel write");
  /* Let the reliable zero command reach the sim before the participant goes away. */
  dds_wait_for_acks(cmd_vel, DDS_MSECS(500));
  dds_delete(participant);
  return 0;
}
