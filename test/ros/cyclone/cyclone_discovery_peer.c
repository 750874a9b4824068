/* orchard_nav_test_cyclone_discovery_peer CONFIG: a Cyclone DDS participant on the domain of
 * ROS_DOMAIN_ID, configured by the XML fragment CONFIG (e.g. multicast off and a list of
 * unicast peers), that prints every remote participant its built-in DCPSParticipant topic
 * reports ("PARTICIPANT <guid> user_data=..."), flushed at once so a test can wait on it.
 * Ends on SIGTERM/SIGINT (exit 0) or after 60 s; exits 1 when a DDS call fails, 2 for a bad
 * ROS_DOMAIN_ID or a missing CONFIG. */
#define _POSIX_C_SOURCE 200809L

#include <stdio.h>

#include "dds/dds.h"

#define CYCLONE_PROGRAM_NAME "cyclone_discovery_peer"
#include "cyclone_program.h"
#include "peer_print.h"

enum { kBatch = 16 };

int main(int argc, char** argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: %s CONFIG_XML\n", argv[0]);
    return 2;
  }
  install_stop_signals();
  setvbuf(stdout, NULL, _IOLBF, 0);
  const dds_domainid_t domain_id = parse_domain();
  const dds_entity_t domain = check(dds_create_domain(domain_id, argv[1]), "domain");
  const dds_entity_t participant =
      check(dds_create_participant(domain_id, NULL, NULL), "participant");
  dds_guid_t own;
  check(dds_get_guid(participant, &own), "participant guid");
  const dds_entity_t participants =
      check(dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, NULL, NULL), "parts");
  const dds_entity_t waitset = check(dds_create_waitset(participant), "waitset");
  check(dds_set_status_mask(participants, DDS_DATA_AVAILABLE_STATUS), "status mask");
  check(dds_waitset_attach(waitset, participants, participants), "waitset attach");
  printf("READY\n");

  const dds_time_t deadline = dds_time() + DDS_SECS(60);
  while (!stop_requested && dds_time() < deadline) {
    dds_waitset_wait(waitset, NULL, 0, DDS_MSECS(100));
    void* samples[kBatch] = {NULL};
    dds_sample_info_t infos[kBatch];
    int32_t n;
    while ((n = dds_take(participants, samples, infos, kBatch, kBatch)) > 0) {
      for (int32_t i = 0; i < n; ++i) {
        const dds_builtintopic_participant_t* p = samples[i];
        if (!infos[i].valid_data || infos[i].instance_state != DDS_IST_ALIVE) continue;
        if (memcmp(p->key.v, own.v, sizeof own.v) != 0) print_participant(p);
      }
      dds_return_loan(participants, samples, n);
    }
  }
  dds_delete(participant);
  dds_delete(domain);
  return 0;
}
