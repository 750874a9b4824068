/* orchard_nav_test_bad_publisher: a foreign (Cyclone DDS C) publisher of malformed messages in
 * ROS 2 layout, for the bad-input test. Usage: bad_publisher CASE COUNT
 * On the domain of ROS_DOMAIN_ID it waits until every writer of CASE has matched the readers
 * our nodes create (at most 20 s), writes COUNT samples at 20 Hz, prints "SENT <case> <count>"
 * and waits up to 5 s for them to be acknowledged. Exit 0 on success, 1 when a DDS call fails,
 * 2 for bad arguments, 3 when the readers did not match. Types: Cyclone's idlc on
 * orchard_nav_msggen --dds-names IDL (XCDR1, the ROS 2 wire names). Cases (see usage()):
 * clouds go to /ouster/points (perception) and /obstacle_points (planner); paths to /plan
 * (planner) and /controller/local_plan (the track controller's /local_plan, remapped in the
 * test); odometry to /odom (all three); waypoints + speeds to /waypoints and /waypoint_speeds
 * (planner and track controller). */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "dds/dds.h"
#include "geometry_msgs/msg/PoseArray.h"
#include "nav_msgs/msg/Odometry.h"
#include "nav_msgs/msg/Path.h"
#include "sensor_msgs/msg/PointCloud2.h"
#include "std_msgs/msg/Float32MultiArray.h"

#define CYCLONE_PROGRAM_NAME "bad_publisher"
#include "cyclone_program.h"

static const char* kConfig =
    "<CycloneDDS><Domain id=\"any\"><Internal>"
    "<SocketReceiveBufferSize min=\"default\" max=\"4MB\"/>"
    "</Internal></Domain></CycloneDDS>";

enum { kMaxWriters = 2 };

typedef struct {
  dds_entity_t writer;
  /* Matched readers expected before writing: the planner and the track controller hear /plan,
   * /waypoints and /waypoint_speeds with two readers each, one volatile and one transient local
   * (any_durability_subscription.hpp). */
  int32_t readers;
} writer_t;

static dds_entity_t participant;
static dds_qos_t* qos;

static writer_t make_writer(const dds_topic_descriptor_t* descriptor, const char* ros_name,
                            int32_t readers) {
  char name[128];
  snprintf(name, sizeof name, "rt%s", ros_name);
  writer_t w = {create_ros_writer(participant, descriptor, name, qos), readers};
  return w;
}

static void set_stamp(builtin_interfaces_msg_dds__Time_* stamp, double seconds_ago) {
  struct timespec now;
  clock_gettime(CLOCK_REALTIME, &now);
  const double t = (double)now.tv_sec + 1e-9 * (double)now.tv_nsec - seconds_ago;
  stamp->sec = (int32_t)floor(t);
  stamp->nanosec = (uint32_t)((t - floor(t)) * 1e9);
}

/* --- Point clouds: an 8 x 4 Ouster-like layout (x, y, z float32 at 0, 4, 8; point_step 16). */
static sensor_msgs_msg_dds__PointField_ cloud_fields[3];
static uint8_t cloud_bytes[16 * 32];

static void make_cloud(sensor_msgs_msg_dds__PointCloud2_* m, const char* frame) {
  memset(m, 0, sizeof *m);
  static char* names[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    cloud_fields[i].name = names[i];
    cloud_fields[i].offset = (uint32_t)(4 * i);
    cloud_fields[i].datatype = 7; /* FLOAT32 */
    cloud_fields[i].count = 1;
  }
  for (int p = 0; p < 32; ++p) {
    const float xyz[3] = {2.0f + 0.1f * (float)p, 0.05f * (float)p, 0.5f};
    memcpy(cloud_bytes + 16 * p, xyz, sizeof xyz);
  }
  set_stamp(&m->header.stamp, 0.2); /* inside the odometry the test has been publishing */
  m->header.frame_id = (char*)frame;
  m->height = 4;
  m->width = 8;
  m->fields._buffer = cloud_fields;
  m->fields._length = m->fields._maximum = 3;
  m->point_step = 16;
  m->row_step = 16 * 8;
  m->data._buffer = cloud_bytes;
  m->data._length = m->data._maximum = sizeof cloud_bytes;
  m->is_dense = false;
}

static void corrupt_cloud(const char* which, sensor_msgs_msg_dds__PointCloud2_* m) {
  if (strcmp(which, "cloud_lying_sizes") == 0) {
    m->row_step = 16 * 8 + 64; /* row_step != width * point_step, data too short for it */
  } else if (strcmp(which, "cloud_unknown_datatype") == 0) {
    cloud_fields[1].datatype = 42;
  } else if (strcmp(which, "cloud_too_many_points") == 0) {
    m->width = 65536; /* 65536 x 65536 = 2^32 points, beyond every node's limit */
    m->height = 65536;
    m->row_step = 16u * 65536u;
  } else if (strcmp(which, "cloud_nan_inf") == 0) {
    for (int p = 0; p < 32; ++p) {
      const float bad[3] = {p % 2 ? NAN : INFINITY, -INFINITY, NAN};
      memcpy(cloud_bytes + 16 * p, bad, sizeof bad);
    }
  }
}

/* --- Paths: 20 poses along +x, 0.5 m and 1 s apart. */
static void make_path(nav_msgs_msg_dds__Path_* m, uint32_t n) {
  memset(m, 0, sizeof *m);
  m->header.frame_id = "odom";
  set_stamp(&m->header.stamp, 0.0);
  geometry_msgs_msg_dds__PoseStamped_* poses = calloc(n == 0 ? 1 : n, sizeof *poses);
  for (uint32_t i = 0; i < n; ++i) {
    poses[i].header.frame_id = "odom";
    set_stamp(&poses[i].header.stamp, -(double)i);
    poses[i].pose.position.x = 0.5 * (double)(i + 1);
    poses[i].pose.orientation.w = 1.0;
  }
  m->poses._buffer = poses;
  m->poses._length = m->poses._maximum = n;
}

static void make_odometry(nav_msgs_msg_dds__Odometry_* m) {
  memset(m, 0, sizeof *m);
  set_stamp(&m->header.stamp, 0.0);
  m->header.frame_id = "odom";
  m->child_frame_id = "base_link";
  m->pose.pose.orientation.w = 1.0;
}

/* --- Waypoints: 3 poses 1, 2, 3 m ahead. */
static geometry_msgs_msg_dds__Pose_ waypoint_poses[3];
static float waypoint_speeds[3];

static void make_waypoints(geometry_msgs_msg_dds__PoseArray_* poses,
                           std_msgs_msg_dds__Float32MultiArray_* speeds, uint32_t n_speeds,
                           const float* values) {
  memset(poses, 0, sizeof *poses);
  memset(speeds, 0, sizeof *speeds);
  poses->header.frame_id = "odom";
  set_stamp(&poses->header.stamp, 0.0);
  for (int i = 0; i < 3; ++i) {
    memset(&waypoint_poses[i], 0, sizeof waypoint_poses[i]);
    waypoint_poses[i].position.x = 1.0 + (double)i;
    waypoint_poses[i].orientation.w = 1.0;
  }
  poses->poses._buffer = waypoint_poses;
  poses->poses._length = poses->poses._maximum = 3;
  for (uint32_t i = 0; i < n_speeds; ++i) waypoint_speeds[i] = values[i];
  speeds->data._buffer = waypoint_speeds;
  speeds->data._length = speeds->data._maximum = n_speeds;
}

static void usage(void) {
  fprintf(stderr,
          "usage: bad_publisher CASE COUNT\n"
          "CASE: cloud_lying_sizes cloud_unknown_datatype cloud_too_many_points cloud_nan_inf\n"
          "      path_nan path_empty path_huge odom_nan odom_bad_quaternion\n"
          "      waypoints_length_mismatch waypoints_negative_speed waypoints_valid\n");
  exit(2);
}

static int has_prefix(const char* s, const char* prefix) {
  return strncmp(s, prefix, strlen(prefix)) == 0;
}

static void wait_for_readers(const writer_t* writers, int n) {
  for (int waited_ms = 0;; waited_ms += 50) {
    int ready = 1;
    for (int i = 0; i < n; ++i) {
      dds_publication_matched_status_t st;
      check(dds_get_publication_matched_status(writers[i].writer, &st), "matched status");
      if ((int32_t)st.current_count < writers[i].readers) ready = 0;
    }
    if (ready) return;
    if (waited_ms > 20000 || stop_requested) {
      fprintf(stderr, "bad_publisher: the readers did not match within 20 s\n");
      exit(3);
    }
    dds_sleepfor(DDS_MSECS(50));
  }
}

int main(int argc, char** argv) {
  if (argc != 3) usage();
  const char* which = argv[1];
  const int count = atoi(argv[2]);
  if (count <= 0) usage();
  install_stop_signals();
  const dds_domainid_t domain_id = parse_domain();
  check(dds_create_domain(domain_id, kConfig), "domain");
  participant = check(dds_create_participant(domain_id, NULL, NULL), "participant");
  /* Reliable, transient local, keep last 1: matches every reader of these topics (volatile or
   * transient local, reliable or best effort); classic CDR as ROS 2 uses on the wire. */
  qos = create_ros_qos(DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_TRANSIENT_LOCAL, 1);

  writer_t writers[kMaxWriters];
  int n_writers = 0;
  sensor_msgs_msg_dds__PointCloud2_ cloud, obstacles;
  nav_msgs_msg_dds__Path_ path;
  nav_msgs_msg_dds__Odometry_ odom;
  geometry_msgs_msg_dds__PoseArray_ poses;
  std_msgs_msg_dds__Float32MultiArray_ speeds;
  const void* samples[kMaxWriters] = {NULL, NULL};

  if (has_prefix(which, "cloud_")) {
    writers[n_writers++] =
        make_writer(&sensor_msgs_msg_dds__PointCloud2__desc, "/ouster/points", 1);
    writers[n_writers++] =
        make_writer(&sensor_msgs_msg_dds__PointCloud2__desc, "/obstacle_points", 1);
    make_cloud(&cloud, "os_sensor");
    make_cloud(&obstacles, "odom");
    corrupt_cloud(which, &cloud);
    obstacles.fields = cloud.fields;
    obstacles.width = cloud.width;
    obstacles.height = cloud.height;
    obstacles.row_step = cloud.row_step;
    samples[0] = &cloud;
    samples[1] = &obstacles;
  } else if (has_prefix(which, "path_")) {
    writers[n_writers++] = make_writer(&nav_msgs_msg_dds__Path__desc, "/plan", 2);
    writers[n_writers++] = make_writer(&nav_msgs_msg_dds__Path__desc, "/controller/local_plan", 1);
    if (strcmp(which, "path_nan") == 0) {
      make_path(&path, 20);
      path.poses._buffer[7].pose.position.y = NAN;
    } else if (strcmp(which, "path_empty") == 0) {
      make_path(&path, 0);
    } else if (strcmp(which, "path_huge") == 0) {
      make_path(&path, 100000);
    } else {
      usage();
    }
    samples[0] = samples[1] = &path;
  } else if (has_prefix(which, "odom_")) {
    writers[n_writers++] = make_writer(&nav_msgs_msg_dds__Odometry__desc, "/odom", 3);
    make_odometry(&odom);
    if (strcmp(which, "odom_nan") == 0) {
      odom.pose.pose.position.x = NAN;
    } else if (strcmp(which, "odom_bad_quaternion") == 0) {
      odom.pose.pose.orientation.w = 0.5; /* |q| = 0.5 */
    } else {
      usage();
    }
    samples[0] = &odom;
  } else if (has_prefix(which, "waypoints_")) {
    writers[n_writers++] = make_writer(&geometry_msgs_msg_dds__PoseArray__desc, "/waypoints", 4);
    writers[n_writers++] =
        make_writer(&std_msgs_msg_dds__Float32MultiArray__desc, "/waypoint_speeds", 4);
    if (strcmp(which, "waypoints_length_mismatch") == 0) {
      const float v[2] = {0.3f, 0.3f};
      make_waypoints(&poses, &speeds, 2, v);
    } else if (strcmp(which, "waypoints_negative_speed") == 0) {
      const float v[3] = {0.3f, -0.4f, 0.3f};
      make_waypoints(&poses, &speeds, 3, v);
    } else if (strcmp(which, "waypoints_valid") == 0) {
      const float v[3] = {0.3f, 0.3f, 0.3f};
      make_waypoints(&poses, &speeds, 3, v);
    } else {
      usage();
    }
    samples[0] = &poses;
    samples[1] = &speeds;
  } else {
    usage();
  }

  wait_for_readers(writers, n_writers);
  for (int k = 0; k < count && !stop_requested; ++k) {
    for (int i = 0; i < n_writers; ++i) check(dds_write(writers[i].writer, samples[i]), which);
    dds_sleepfor(DDS_MSECS(50));
  }
  for (int i = 0; i < n_writers; ++i) dds_wait_for_acks(writers[i].writer, DDS_SECS(5));
  printf("SENT %s %d\n", which, count);
  fflush(stdout);
  dds_delete_qos(qos);
  dds_delete(participant);
  return 0;
}
