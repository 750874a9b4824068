/* What every Cyclone DDS test program here needs (the interop peer in test/ros/cyclone and the
 * foreign controller in test/interop): fail on a negative entity, the domain from ROS_DOMAIN_ID
 * validated as our layer does, and SIGINT/SIGTERM setting a stop flag. Header-only so each
 * program stays a single C file. Define CYCLONE_PROGRAM_NAME before including it. */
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

#endif
