#include "peer_print.h"

#include <stdio.h>

static void print_user_data(const dds_qos_t* qos) {
  void* value = NULL;
  size_t size = 0;
  if (qos == NULL || !dds_qget_userdata(qos, &value, &size) || size == 0) {
    fputs("-", stdout);
  } else {
    const unsigned char* bytes = (const unsigned char*)value;
    for (size_t i = 0; i < size; ++i) {
      if (bytes[i] > 32 && bytes[i] < 127 && bytes[i] != '\\') {
        putchar(bytes[i]);
      } else {
        printf("\\x%02x", bytes[i]);
      }
    }
  }
  dds_free(value);
}

static void end_line(void) {
  putchar('\n');
  fflush(stdout);
}

void print_twist(const geometry_msgs_msg_dds__Twist_* m) {
  printf(
      "RECV twist linear.x=%.17g linear.y=%.17g linear.z=%.17g angular.x=%.17g "
      "angular.y=%.17g angular.z=%.17g",
      m->linear.x, m->linear.y, m->linear.z, m->angular.x, m->angular.y, m->angular.z);
  end_line();
}

void print_odometry(const nav_msgs_msg_dds__Odometry_* m) {
  printf(
      "RECV odometry sec=%d nanosec=%u frame=%s child=%s pose.x=%.17g pose.y=%.17g "
      "pose.z=%.17g pose.qx=%.17g pose.qw=%.17g cov0=%.17g cov35=%.17g "
      "twist.linear.x=%.17g twist.angular.z=%.17g twist.cov0=%.17g twist.cov35=%.17g",
      m->header.stamp.sec, m->header.stamp.nanosec, m->header.frame_id, m->child_frame_id,
      m->pose.pose.position.x, m->pose.pose.position.y, m->pose.pose.position.z,
      m->pose.pose.orientation.x, m->pose.pose.orientation.w, m->pose.covariance[0],
      m->pose.covariance[35], m->twist.twist.linear.x, m->twist.twist.angular.z,
      m->twist.covariance[0], m->twist.covariance[35]);
  end_line();
}

void print_point_cloud2(const sensor_msgs_msg_dds__PointCloud2_* m) {
  uint32_t fnv = 2166136261u;
  for (uint32_t i = 0; i < m->data._length; ++i) {
    fnv = (fnv ^ m->data._buffer[i]) * 16777619u;
  }
  printf("RECV point_cloud2 sec=%d frame=%s height=%u width=%u fields=%u", m->header.stamp.sec,
         m->header.frame_id, m->height, m->width, m->fields._length);
  for (uint32_t i = 0; i < m->fields._length; ++i) {
    const sensor_msgs_msg_dds__PointField_* f = &m->fields._buffer[i];
    printf(" field%u=%s/%u/%u/%u", i, f->name, f->offset, (unsigned)f->datatype, f->count);
  }
  printf(" is_bigendian=%d point_step=%u row_step=%u data_len=%u", m->is_bigendian ? 1 : 0,
         m->point_step, m->row_step, m->data._length);
  if (m->data._length > 0) {
    printf(" data_first=%u data_last=%u", (unsigned)m->data._buffer[0],
           (unsigned)m->data._buffer[m->data._length - 1]);
  }
  printf(" data_fnv=%u is_dense=%d", fnv, m->is_dense ? 1 : 0);
  end_line();
}

void print_path(const nav_msgs_msg_dds__Path_* m) {
  printf("RECV path frame=%s poses=%u", m->header.frame_id, m->poses._length);
  if (m->poses._length > 0) {
    const geometry_msgs_msg_dds__PoseStamped_* first = &m->poses._buffer[0];
    const geometry_msgs_msg_dds__PoseStamped_* last = &m->poses._buffer[m->poses._length - 1];
    printf(
        " first.frame=%s last.frame=%s last.sec=%d last.nanosec=%u last.x=%.17g "
        "last.y=%.17g last.z=%.17g last.w=%.17g",
        first->header.frame_id, last->header.frame_id, last->header.stamp.sec,
        last->header.stamp.nanosec, last->pose.position.x, last->pose.position.y,
        last->pose.position.z, last->pose.orientation.w);
  }
  end_line();
}

/* A GUID as 32 hex digits, so endpoints can be tied to the participant that owns them. */
static void print_guid(const dds_guid_t* g) {
  for (int i = 0; i < 16; ++i) printf("%02x", g->v[i]);
  fputc(' ', stdout);
}

void print_endpoint(const char* kind, const dds_builtintopic_endpoint_t* e) {
  printf("ENDPOINT %s %s %s ", kind, e->topic_name, e->type_name);
  print_guid(&e->participant_key);
  print_user_data(e->qos);
  end_line();
}

void print_participant(const dds_builtintopic_participant_t* p) {
  fputs("PARTICIPANT ", stdout);
  print_guid(&p->key);
  print_user_data(p->qos);
  end_line();
}
