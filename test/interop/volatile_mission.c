/* orchard_nav_test_volatile_mission: a mission sent the way `ros2 topic pub` or a plain rclcpp
 * node sends it, from another DDS vendor (Cyclone DDS, C99): /waypoints (geometry_msgs/PoseArray)
 * and /waypoint_speeds (std_msgs/Float32MultiArray) on VOLATILE writers, reliable, keep last 10
 * (rmw_qos_profile_default). Usage: orchard_nav_test_volatile_mission X Y SPEED — one waypoint at
 * (X, Y) in odom with SPEED m/s, then a stop waypoint 0.5 m further along x (speed 0).
 *
 * A volatile sample reaches only readers matched when it is written, so it waits until both
 * writers have matched a reader, writes each array once, waits for the acknowledgments and
 * prints "SENT". Ends on SIGTERM/SIGINT (exit 0) or after 60 s; exits 1 when a DDS call fails,
 * 2 for a bad ROS_DOMAIN_ID and 3 for bad arguments or when no reader matched in 30 s. */
#define _POSIX_C_SOURCE 200809L

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dds/dds.h"

#define CYCLONE_PROGRAM_NAME "volatile_mission"
#include "cyclone_program.h"
#include "geometry_msgs/msg/PoseArray.h"
#include "std_msgs/msg/Float32MultiArray.h"

static int matched(dds_entity_t writer) {
  dds_publication_matched_status_t status;
  check(dds_get_publication_matched_status(writer, &status), "matched status");
  return status.current_count > 0;
}

int main(int argc, char** argv) {
  if (argc != 4) {
    fprintf(stderr, "usage: %s X Y SPEED\n", argv[0]);
    return 3;
  }
  const double x = atof(argv[1]), y = atof(argv[2]);
  const float speed = (float)atof(argv[3]);
  install_stop_signals();

  const dds_entity_t participant =
      check(dds_create_participant(parse_domain(), NULL, NULL), "participant");
  dds_qos_t* qos = create_ros_qos(DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_VOLATILE, 10);
  const dds_entity_t poses_writer =
      create_ros_writer(participant, &geometry_msgs_msg_dds__PoseArray__desc, "rt/waypoints", qos);
  const dds_entity_t speeds_writer = create_ros_writer(
      participant, &std_msgs_msg_dds__Float32MultiArray__desc, "rt/waypoint_speeds", qos);
  dds_delete_qos(qos);

  const dds_time_t match_deadline = dds_time() + DDS_SECS(30);
  while (!stop_requested && !(matched(poses_writer) && matched(speeds_writer))) {
    if (dds_time() > match_deadline) {
      fprintf(stderr, "volatile_mission: no reader matched in 30 s\n");
      return 3;
    }
    dds_sleepfor(DDS_MSECS(20));
  }

  geometry_msgs_msg_dds__Pose_ poses[2];
  memset(poses, 0, sizeof poses);
  poses[0].position.x = x;
  poses[0].position.y = y;
  poses[1].position.x = x + 0.5;
  poses[1].position.y = y;
  poses[0].orientation.w = poses[1].orientation.w = 1.0;
  geometry_msgs_msg_dds__PoseArray_ pose_array;
  memset(&pose_array, 0, sizeof pose_array);
  pose_array.header.frame_id = "odom";
  pose_array.poses._buffer = poses;
  pose_array.poses._length = pose_array.poses._maximum = 2;

  float speeds[2] = {speed, 0.0f};
  std_msgs_msg_dds__Float32MultiArray_ speed_array;
  memset(&speed_array, 0, sizeof speed_array);
  speed_array.data._buffer = speeds;
  speed_array.data._length = speed_array.data._maximum = 2;

  check(dds_write(speeds_writer, &speed_array), "waypoint_speeds write");
  check(dds_write(poses_writer, &pose_array), "waypoints write");
  dds_wait_for_acks(speeds_writer, DDS_SECS(2));
  dds_wait_for_acks(poses_writer, DDS_SECS(2));
  printf("SENT\n");
  fflush(stdout);

  const dds_time_t deadline = dds_time() + DDS_SECS(60);
  while (!stop_requested && dds_time() < deadline) dds_sleepfor(DDS_MSECS(50));
  dds_delete(participant);
  return 0;
}
