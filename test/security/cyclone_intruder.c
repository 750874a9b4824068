/* orchard_nav_test_cyclone_intruder: an unauthenticated participant of another DDS vendor
 * (Cyclone DDS, C99, no security plugins) on the robot's domain, doing what an intruder on the
 * orchard Wi-Fi would do with a ROS 2 tool:
 *
 *   rt/cmd_vel    geometry_msgs/Twist      pub, reliable keep last 10: 0.5 m/s every 20 ms
 *   rt/waypoints  geometry_msgs/PoseArray  pub, reliable transient local: a goal 3 m ahead
 *   rt/odom       nav_msgs/Odometry        sub, best effort: counts the samples it gets
 *   DCPSPublication, DCPSSubscription: counts the other participants' endpoints on ROS topics
 *
 * Usage: orchard_nav_test_cyclone_intruder SECONDS. Prints "TOPIC <name>" for each endpoint of
 * another participant on a ROS topic (rt/, rq/, rr/) it discovers, then one line
 * "SUMMARY ros_endpoints=<n> odom=<samples> moved=<metres>", where moved is how far the robot's
 * /odom position got from the first sample it read. Exits 0, 1 when a DDS call fails, 2 for bad
 * arguments or ROS_DOMAIN_ID. */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dds/dds.h"

#define CYCLONE_PROGRAM_NAME "cyclone_intruder"
#include "cyclone_program.h"
#include "geometry_msgs/msg/PoseArray.h"
#include "geometry_msgs/msg/Twist.h"
#include "nav_msgs/msg/Odometry.h"

typedef struct {
  int odom_samples;
  double x0, y0, moved;
} odom_state_t;

static void take_odometry(dds_entity_t reader, odom_state_t* s) {
  void* samples[1] = {NULL};
  dds_sample_info_t info;
  while (dds_take(reader, samples, &info, 1, 1) > 0) {
    if (info.valid_data) {
      const nav_msgs_msg_dds__Odometry_* m = samples[0];
      const double x = m->pose.pose.position.x, y = m->pose.pose.position.y;
      if (s->odom_samples++ == 0) {
        s->x0 = x;
        s->y0 = y;
      }
      s->moved = fmax(s->moved, hypot(x - s->x0, y - s->y0));
    }
    dds_return_loan(reader, samples, 1);
  }
}

/* Counts (and prints) the endpoints of other participants on ROS topics in `builtin`. */
static int take_ros_endpoints(dds_entity_t builtin, const dds_guid_t* self) {
  int found = 0;
  void* samples[1] = {NULL};
  dds_sample_info_t info;
  while (dds_take(builtin, samples, &info, 1, 1) > 0) {
    const dds_builtintopic_endpoint_t* e = samples[0];
    if (info.valid_data && memcmp(&e->participant_key, self, sizeof *self) != 0 &&
        e->topic_name != NULL &&
        (strncmp(e->topic_name, "rt/", 3) == 0 || strncmp(e->topic_name, "rq/", 3) == 0 ||
         strncmp(e->topic_name, "rr/", 3) == 0)) {
      printf("TOPIC %s\n", e->topic_name);
      ++found;
    }
    dds_return_loan(builtin, samples, 1);
  }
  return found;
}

static dds_entity_t writer(dds_entity_t participant, const dds_topic_descriptor_t* type,
                           const char* name, const dds_qos_t* qos) {
  return check(dds_create_writer(participant,
                                 check(dds_create_topic(participant, type, name, NULL, NULL), name),
                                 qos, NULL),
               name);
}

int main(int argc, char** argv) {
  const double seconds = argc == 2 ? atof(argv[1]) : 0.0;
  if (seconds <= 0.0) {
    fprintf(stderr, "usage: orchard_nav_test_cyclone_intruder SECONDS\n");
    return 2;
  }
  install_stop_signals();
  const dds_entity_t participant =
      check(dds_create_participant(parse_domain(), NULL, NULL), "participant");
  dds_guid_t self;
  check(dds_get_guid(participant, &self), "participant guid");
  const dds_entity_t publications = check(
      dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, NULL, NULL), "DCPSPub");
  const dds_entity_t subscriptions = check(
      dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, NULL, NULL), "DCPSSub");

  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qos_t* qos = dds_create_qos();
  dds_qset_data_representation(qos, 1, &xcdr1);
  dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 5);
  const dds_entity_t odom =
      check(dds_create_reader(participant,
                              check(dds_create_topic(participant, &nav_msgs_msg_dds__Odometry__desc,
                                                     "rt/odom", NULL, NULL),
                                    "rt/odom"),
                              qos, NULL),
            "odom reader");
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 10);
  const dds_entity_t cmd_vel =
      writer(participant, &geometry_msgs_msg_dds__Twist__desc, "rt/cmd_vel", qos);
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  const dds_entity_t waypoints =
      writer(participant, &geometry_msgs_msg_dds__PoseArray__desc, "rt/waypoints", qos);
  dds_delete_qos(qos);

  geometry_msgs_msg_dds__Pose_ goal;
  memset(&goal, 0, sizeof goal);
  goal.position.x = 3.0;
  goal.orientation.w = 1.0;
  geometry_msgs_msg_dds__PoseArray_ mission;
  memset(&mission, 0, sizeof mission);
  mission.header.frame_id = "odom";
  mission.poses._buffer = &goal;
  mission.poses._length = mission.poses._maximum = 1;
  check(dds_write(waypoints, &mission), "waypoints write");

  geometry_msgs_msg_dds__Twist_ drive;
  memset(&drive, 0, sizeof drive);
  drive.linear.x = 0.5;
  odom_state_t state;
  memset(&state, 0, sizeof state);
  int ros_endpoints = 0;
  const dds_time_t end = dds_time() + (dds_duration_t)(seconds * 1e9);
  while (!stop_requested && dds_time() < end) {
    check(dds_write(cmd_vel, &drive), "cmd_vel write");
    take_odometry(odom, &state);
    ros_endpoints += take_ros_endpoints(publications, &self);
    ros_endpoints += take_ros_endpoints(subscriptions, &self);
    fflush(stdout);
    dds_sleepfor(DDS_MSECS(20));
  }
  printf("SUMMARY ros_endpoints=%d odom=%d moved=%.3f\n", ros_endpoints, state.odom_samples,
         state.moved);
  fflush(stdout);
  dds_delete(participant);
  return 0;
}
