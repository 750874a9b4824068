/* orchard_nav_test_cyclone_type_description_client SERVICE TYPE_NAME TYPE_HASH: a Cyclone DDS
 * client of SERVICE (type_description_interfaces/srv/GetTypeDescription, e.g.
 * /type_probe/get_type_description) on the domain of ROS_DOMAIN_ID, written against the
 * Cyclone C API and idlc's types only. Once its request writer and reply reader have matched
 * the server's, it writes one request (include_type_sources true) and prints the reply:
 *   REPLY successful=<0|1> type=<name> referenced=<n> sources=<n> reason=<failure_reason>
 *   REFERENCED <name> <number of fields>        (one line per referenced type)
 *   FIELD <name> <type_id> <capacity> <default_value>   (the requested type's own fields)
 * Cyclone writes no related_sample_identity, so the server answers at once, to the request
 * writer (service.hpp); with one request outstanding the first reply is ours. Exits 0 after the
 * reply, 3 when no reply comes within 20 s, 1 when a DDS call fails, 2 for bad arguments. */
#define _POSIX_C_SOURCE 200809L

#include <stdio.h>

#include "dds/dds.h"
#include "type_description_interfaces/srv/GetTypeDescription_Request.h"
#include "type_description_interfaces/srv/GetTypeDescription_Response.h"

#define CYCLONE_PROGRAM_NAME "cyclone_type_description_client"
#include "cyclone_program.h"

typedef type_description_interfaces_srv_dds__GetTypeDescription_Request_ Request;
typedef type_description_interfaces_srv_dds__GetTypeDescription_Response_ Response;
typedef type_description_interfaces_msg_dds__IndividualTypeDescription_ Individual;
typedef type_description_interfaces_msg_dds__Field_ Field;

static void print_reply(const Response* r) {
  const Individual* own = &r->type_description.type_description;
  printf("REPLY successful=%d type=%s referenced=%u sources=%u reason=%s\n", r->successful ? 1 : 0,
         own->type_name, r->type_description.referenced_type_descriptions._length,
         r->type_sources._length, r->failure_reason ? r->failure_reason : "");
  for (uint32_t i = 0; i < r->type_description.referenced_type_descriptions._length; ++i) {
    const Individual* d = &r->type_description.referenced_type_descriptions._buffer[i];
    printf("REFERENCED %s %u\n", d->type_name, d->fields._length);
  }
  for (uint32_t i = 0; i < own->fields._length; ++i) {
    const Field* f = &own->fields._buffer[i];
    printf("FIELD %s %u %llu %s\n", f->name, (unsigned)f->type.type_id,
           (unsigned long long)f->type.capacity, f->default_value ? f->default_value : "");
  }
}

int main(int argc, char** argv) {
  if (argc != 4) {
    fprintf(stderr, "usage: %s SERVICE TYPE_NAME TYPE_HASH\n", argv[0]);
    return 2;
  }
  install_stop_signals();
  setvbuf(stdout, NULL, _IOLBF, 0);
  const dds_entity_t participant =
      check(dds_create_participant(parse_domain(), NULL, NULL), "participant");
  char request_topic[512], reply_topic[512];
  snprintf(request_topic, sizeof request_topic, "rq%sRequest", argv[1]);
  snprintf(reply_topic, sizeof reply_topic, "rr%sReply", argv[1]);
  /* rmw_qos_profile_services_default, classic CDR as ROS 2 uses on the wire. */
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 10);
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
  const dds_entity_t request_writer =
      check(dds_create_writer(
                participant,
                check(dds_create_topic(
                          participant,
                          &type_description_interfaces_srv_dds__GetTypeDescription_Request__desc,
                          request_topic, NULL, NULL),
                      "request topic"),
                qos, NULL),
            "request writer");
  const dds_entity_t reply_reader =
      check(dds_create_reader(
                participant,
                check(dds_create_topic(
                          participant,
                          &type_description_interfaces_srv_dds__GetTypeDescription_Response__desc,
                          reply_topic, NULL, NULL),
                      "reply topic"),
                qos, NULL),
            "reply reader");
  dds_delete_qos(qos);

  int status = 3;
  const dds_time_t deadline = dds_time() + DDS_SECS(20);
  dds_publication_matched_status_t published = {0};
  dds_subscription_matched_status_t subscribed = {0};
  while (!stop_requested && dds_time() < deadline &&
         (published.current_count == 0 || subscribed.current_count == 0)) {
    check(dds_get_publication_matched_status(request_writer, &published), "matched");
    check(dds_get_subscription_matched_status(reply_reader, &subscribed), "matched");
    dds_sleepfor(DDS_MSECS(20));
  }
  if (published.current_count > 0 && subscribed.current_count > 0) {
    Request request = {argv[2], argv[3], true};
    check(dds_write(request_writer, &request), "write request");
    while (!stop_requested && dds_time() < deadline && status != 0) {
      void* samples[1] = {NULL};
      dds_sample_info_t info;
      const int32_t n = dds_take(reply_reader, samples, &info, 1, 1);
      if (n > 0) {
        if (info.valid_data) {
          print_reply(samples[0]);
          status = 0;
        }
        dds_return_loan(reply_reader, samples, n);
      } else {
        dds_sleepfor(DDS_MSECS(10));
      }
    }
  }
  if (status != 0) fprintf(stderr, CYCLONE_PROGRAM_NAME ": no reply from %s\n", argv[1]);
  dds_delete(participant);
  return status;
}
