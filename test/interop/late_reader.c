/* orchard_nav_test_late_reader: a reader that joins late, from another DDS vendor (Cyclone DDS,
 * C99), with the QoS the Jazzy tools use for the topic, printing every sample it gets:
 *
 *   orchard_nav_test_late_reader rosout     rt/rosout, rcl_interfaces/Log, reliable, transient
 *                                           local, keep last 1000 (rqt_console, ros2 bag)
 *       prints "LOG <level> <name> <line> <msg>"
 *   orchard_nav_test_late_reader tf_static  rt/tf_static, tf2_msgs/TFMessage, reliable,
 *                                           transient local, keep last 100 (tf2_ros
 *                                           StaticListenerQoS)
 *       prints "TF <parent> <child> <x> <y> <z> <qx> <qy> <qz> <qw>" for each transform
 *
 * Ends on SIGTERM/SIGINT (exit 0) or after 60 s; exits 1 when a DDS call fails, 2 for a bad
 * ROS_DOMAIN_ID and 3 for a bad argument. */
#define _POSIX_C_SOURCE 200809L

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dds/dds.h"

#define CYCLONE_PROGRAM_NAME "late_reader"
#include "cyclone_program.h"
#include "rcl_interfaces/msg/Log.h"
#include "tf2_msgs/msg/TFMessage.h"

static void print_log(const void* sample) {
  const rcl_interfaces_msg_dds__Log_* m = sample;
  printf("LOG %u %s %u %s\n", (unsigned)m->level, m->name, (unsigned)m->line, m->msg);
}

static void print_tf(const void* sample) {
  const tf2_msgs_msg_dds__TFMessage_* m = sample;
  for (uint32_t i = 0; i < m->transforms._length; ++i) {
    const geometry_msgs_msg_dds__TransformStamped_* t = &m->transforms._buffer[i];
    const geometry_msgs_msg_dds__Vector3_* p = &t->transform.translation;
    const geometry_msgs_msg_dds__Quaternion_* q = &t->transform.rotation;
    printf("TF %s %s %.3f %.3f %.3f %.3f %.3f %.3f %.3f\n", t->header.frame_id, t->child_frame_id,
           p->x, p->y, p->z, q->x, q->y, q->z, q->w);
  }
}

int main(int argc, char** argv) {
  if (argc != 2 || (strcmp(argv[1], "rosout") != 0 && strcmp(argv[1], "tf_static") != 0)) {
    fprintf(stderr, "usage: %s rosout|tf_static\n", argv[0]);
    return 3;
  }
  const int rosout = strcmp(argv[1], "rosout") == 0;
  install_stop_signals();

  const dds_entity_t participant =
      check(dds_create_participant(parse_domain(), NULL, NULL), "participant");
  dds_qos_t* qos =
      create_ros_qos(DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_TRANSIENT_LOCAL, rosout ? 1000 : 100);
  const dds_topic_descriptor_t* type =
      rosout ? &rcl_interfaces_msg_dds__Log__desc : &tf2_msgs_msg_dds__TFMessage__desc;
  const char* name = rosout ? "rt/rosout" : "rt/tf_static";
  const dds_entity_t reader = create_ros_reader(participant, type, name, qos);
  dds_delete_qos(qos);

  const dds_time_t deadline = dds_time() + DDS_SECS(60);
  while (!stop_requested && dds_time() < deadline) {
    void* samples[1] = {NULL};
    dds_sample_info_t info;
    while (dds_take(reader, samples, &info, 1, 1) > 0) {
      if (info.valid_data) (rosout ? print_log : print_tf)(samples[0]);
      dds_return_loan(reader, samples, 1);
    }
    fflush(stdout);
    dds_sleepfor(DDS_MSECS(20));
  }
  dds_delete(participant);
  return 0;
}
