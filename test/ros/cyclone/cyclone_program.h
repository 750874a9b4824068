/* What every Cyclone DDS test program here needs (the interop peer in test/ros/cyclone, the
 * programs in test/interop, test/reliability and test/security): fail on a negative entity, the
 * domain from ROS_DOMAIN_ID validated as our layer does, SIGINT/SIGTERM setting a stop flag, and
 * ROS-style endpoints (classic CDR, one topic per endpoint). Header-only so each program stays a
 * single C file. Define CYCLONE_PROGRAM_NAME before including it. */
#ifndef ORCHARD_NAV_TEST_CYCLONE_PROGRAM_H
#define ORCHARD_NAV_TEST_CYCLONE_PROGRAM_H

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dds/dds.h"

#ifndef CYCLONE_PROGRAM_NAME
#error "define CYCLONE_PROGRAM_NAME before including cyclone_program.h"
#endif

static volatile sig_atomic_t stop_requested = 0;

static void on_stop_signal(int sig) {
  (void)sig;
  stop_requested = 1;
}

/* SIGINT and SIGTERM end the main loop through stop_requested. */
static void install_stop_signals(void) {
  struct sigaction action;
  memset(&action, 0, sizeof action);
  action.sa_handler = on_stop_signal;
  sigaction(SIGTERM, &action, NULL);
  sigaction(SIGINT, &action, NULL);
}

/* Exits with 1 and the Cyclone error text when `e` is an error code. */
static dds_entity_t check(dds_entity_t e, const char* what) {
  if (e < 0) {
    fprintf(stderr, CYCLONE_PROGRAM_NAME ": %s: %s\n", what, dds_strretcode(e));
    exit(1);
  }
  return e;
}

/* ROS_DOMAIN_ID, or 0 when unset; exits with 2 unless it is an integer in [0, 232]. */
static dds_domainid_t parse_domain(void) {
  const char* env = getenv("ROS_DOMAIN_ID");
  if (env == NULL || *env == '\0') return 0;
  char* end = NULL;
  const long id = strtol(env, &end, 10);
  if (*end != '\0' || id < 0 || id > 232) {
    fprintf(stderr, CYCLONE_PROGRAM_NAME ": ROS_DOMAIN_ID='%s': expected an integer in [0, 232]\n",
            env);
    exit(2);
  }
  return (dds_domainid_t)id;
}

/* QoS as a ROS 2 endpoint sends it: the given reliability, durability and keep-last depth, and
 * classic CDR (XCDR1), which rmw implementations use on the wire. The caller deletes it. */
static inline dds_qos_t* create_ros_qos(dds_reliability_kind_t reliability,
                                        dds_durability_kind_t durability, int32_t depth) {
  dds_qos_t* qos = dds_create_qos();
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
  dds_qset_reliability(qos, reliability, DDS_SECS(1));
  dds_qset_durability(qos, durability);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, depth);
  return qos;
}

/* A reader of DDS topic `name` (e.g. "rt/odom"); exits with 1 when a create call fails. */
static inline dds_entity_t create_ros_reader(dds_entity_t participant,
                                             const dds_topic_descriptor_t* type, const char* name,
                                             const dds_qos_t* qos) {
  const dds_entity_t topic = check(dds_create_topic(participant, type, name, NULL, NULL), name);
  return check(dds_create_reader(participant, topic, qos, NULL), name);
}

/* A writer of DDS topic `name`; exits with 1 when a create call fails. */
static inline dds_entity_t create_ros_writer(dds_entity_t participant,
                                             const dds_topic_descriptor_t* type, const char* name,
                                             const dds_qos_t* qos) {
  const dds_entity_t topic = check(dds_create_topic(participant, type, name, NULL, NULL), name);
  return check(dds_create_writer(participant, topic, qos, NULL), name);
}

#endif
