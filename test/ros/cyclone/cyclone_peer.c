/* orchard_nav_test_cyclone_peer: a second DDS vendor for the interop test. On the domain given
 * by ROS_DOMAIN_ID, for Twist, Odometry, PointCloud2 and Path it takes every sample from
 * rt/cyclone/in/<name> and writes it back unchanged on rt/cyclone/out/<name> (reliable, keep
 * last 10, volatile, XCDR1, the types Cyclone's idlc generated from orchard_nav_msggen's
 * --dds-names IDL), printing the decoded fields of each sample (see peer_print.h). It also
 * prints the remote endpoints on rt/cyclone/ topics and the remote participants that Cyclone's
 * built-in discovery topics report, with their USER_DATA. Ends on SIGTERM/SIGINT (exit 0) or
 * after 60 s; exits 1 when a DDS call fails and 2 for a bad ROS_DOMAIN_ID. */
#define _POSIX_C_SOURCE 200809L

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dds/dds.h"

#define CYCLONE_PROGRAM_NAME "cyclone_peer"
#include "cyclone_program.h"
#include "peer_print.h"

/* Large point clouds arrive as bursts of 64 KB datagrams from Fast DDS: ask for a receive
 * buffer that holds one (the kernel caps it at net.core.rmem_max), so that reliability repairs
 * are the exception rather than the rule. */
static const char* kConfig =
    "<CycloneDDS><Domain id=\"any\"><Internal>"
    "<SocketReceiveBufferSize min=\"default\" max=\"4MB\"/>"
    "</Internal></Domain></CycloneDDS>";

typedef void (*print_fn)(const void* sample);
static void print_twist_any(const void* s) { print_twist(s); }
static void print_odometry_any(const void* s) { print_odometry(s); }
static void print_point_cloud2_any(const void* s) { print_point_cloud2(s); }
static void print_path_any(const void* s) { print_path(s); }

typedef struct {
  const char* name;
  const dds_topic_descriptor_t* descriptor;
  print_fn print;
  dds_entity_t reader;
  dds_entity_t writer;
} echo_t;

static echo_t echoes[] = {
    {"twist", &geometry_msgs_msg_dds__Twist__desc, print_twist_any, 0, 0},
    {"odometry", &nav_msgs_msg_dds__Odometry__desc, print_odometry_any, 0, 0},
    {"point_cloud2", &sensor_msgs_msg_dds__PointCloud2__desc, print_point_cloud2_any, 0, 0},
    {"path", &nav_msgs_msg_dds__Path__desc, print_path_any, 0, 0},
};
enum { kEchoCount = sizeof(echoes) / sizeof(echoes[0]), kBatch = 16 };

static void create_echo(dds_entity_t participant, const dds_qos_t* qos, echo_t* echo) {
  char in_name[64], out_name[64];
  snprintf(in_name, sizeof in_name, "rt/cyclone/in/%s", echo->name);
  snprintf(out_name, sizeof out_name, "rt/cyclone/out/%s", echo->name);
  echo->reader = create_ros_reader(participant, echo->descriptor, in_name, qos);
  echo->writer = create_ros_writer(participant, echo->descriptor, out_name, qos);
}

static void drain_echo(const echo_t* echo) {
  void* samples[kBatch] = {NULL};
  dds_sample_info_t infos[kBatch];
  int32_t n;
  while ((n = dds_take(echo->reader, samples, infos, kBatch, kBatch)) > 0) {
    for (int32_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      echo->print(samples[i]);
      check(dds_write(echo->writer, samples[i]), echo->name);
    }
    dds_return_loan(echo->reader, samples, n);
  }
}

static int is_remote(const dds_guid_t* key, const dds_guid_t* own) {
  return memcmp(key->v, own->v, sizeof own->v) != 0;
}

static void drain_endpoints(dds_entity_t reader, const char* kind, const dds_guid_t* own) {
  void* samples[kBatch] = {NULL};
  dds_sample_info_t infos[kBatch];
  int32_t n;
  while ((n = dds_take(reader, samples, infos, kBatch, kBatch)) > 0) {
    for (int32_t i = 0; i < n; ++i) {
      const dds_builtintopic_endpoint_t* e = samples[i];
      if (!infos[i].valid_data || infos[i].instance_state != DDS_IST_ALIVE) continue;
      if (!is_remote(&e->participant_key, own)) continue;
      if (strncmp(e->topic_name, "rt/cyclone/", 11) != 0) continue;
      print_endpoint(kind, e);
    }
    dds_return_loan(reader, samples, n);
  }
}

static void drain_participants(dds_entity_t reader, const dds_guid_t* own) {
  void* samples[kBatch] = {NULL};
  dds_sample_info_t infos[kBatch];
  int32_t n;
  while ((n = dds_take(reader, samples, infos, kBatch, kBatch)) > 0) {
    for (int32_t i = 0; i < n; ++i) {
      const dds_builtintopic_participant_t* p = samples[i];
      if (!infos[i].valid_data || infos[i].instance_state != DDS_IST_ALIVE) continue;
      if (is_remote(&p->key, own)) print_participant(p);
    }
    dds_return_loan(reader, samples, n);
  }
}

static void attach(dds_entity_t waitset, dds_entity_t reader) {
  check(dds_set_status_mask(reader, DDS_DATA_AVAILABLE_STATUS), "status mask");
  check(dds_waitset_attach(waitset, reader, reader), "waitset attach");
}

int main(void) {
  install_stop_signals();

  const dds_domainid_t domain_id = parse_domain();
  const dds_entity_t domain = check(dds_create_domain(domain_id, kConfig), "domain");
  const dds_entity_t participant =
      check(dds_create_participant(domain_id, NULL, NULL), "participant");
  dds_guid_t own;
  check(dds_get_guid(participant, &own), "participant guid");

  /* rmw_qos_profile_default, and classic CDR as ROS 2 uses on the wire. */
  dds_qos_t* qos = create_ros_qos(DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_VOLATILE, 10);
  for (size_t i = 0; i < kEchoCount; ++i) create_echo(participant, qos, &echoes[i]);
  dds_delete_qos(qos);

  const dds_entity_t publications =
      check(dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, NULL, NULL), "pubs");
  const dds_entity_t subscriptions =
      check(dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, NULL, NULL), "subs");
  const dds_entity_t participants =
      check(dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, NULL, NULL), "parts");

  const dds_entity_t waitset = check(dds_create_waitset(participant), "waitset");
  for (size_t i = 0; i < kEchoCount; ++i) attach(waitset, echoes[i].reader);
  attach(waitset, publications);
  attach(waitset, subscriptions);
  attach(waitset, participants);

  const dds_time_t deadline = dds_time() + DDS_SECS(60);
  while (!stop_requested && dds_time() < deadline) {
    /* A short timeout so a signal is noticed promptly; everything is drained every pass. */
    dds_waitset_wait(waitset, NULL, 0, DDS_MSECS(100));
    drain_participants(participants, &own);
    drain_endpoints(publications, "pub", &own);
    drain_endpoints(subscriptions, "sub", &own);
    for (size_t i = 0; i < kEchoCount; ++i) drain_echo(&echoes[i]);
  }
  dds_delete(participant);
  dds_delete(domain);
  return 0;
}
