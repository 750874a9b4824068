// What `ros2 param` does, written directly on Fast DDS and the generated rcl_interfaces types,
// without orchard_nav's node, endpoint or service classes: one participant, and per parameter
// service a request writer on `rq/<node>/<service>Request` and a reply reader on
// `rr/<node>/<service>Reply` (reliable, volatile, keep last 1000), a service counted as available
// once both have matched (rmw_service_server_is_available), requests written with
// related_sample_identity.writer_guid = the reply reader's GUID and replies picked by the
// request's sequence number (rmw_fastrtps's client). Plus a /parameter_events reader.
#pragma once

#include <fastdds/rtps/common/WriteParams.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include <chrono>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "rcl_interfaces/msg/ParameterEventPubSubTypes.h"
#include "rcl_interfaces/srv/DescribeParameters_RequestPubSubTypes.h"
#include "rcl_interfaces/srv/DescribeParameters_ResponsePubSubTypes.h"
#include "rcl_interfaces/srv/GetParameterTypes_RequestPubSubTypes.h"
#include "rcl_interfaces/srv/GetParameterTypes_ResponsePubSubTypes.h"
#include "rcl_interfaces/srv/GetParameters_RequestPubSubTypes.h"
#include "rcl_interfaces/srv/GetParameters_ResponsePubSubTypes.h"
#include "rcl_interfaces/srv/ListParameters_RequestPubSubTypes.h"
#include "rcl_interfaces/srv/ListParameters_ResponsePubSubTypes.h"
#include "rcl_interfaces/srv/SetParametersAtomically_RequestPubSubTypes.h"
#include "rcl_interfaces/srv/SetParametersAtomically_ResponsePubSubTypes.h"
#include "rcl_interfaces/srv/SetParameters_RequestPubSubTypes.h"
#include "rcl_interfaces/srv/SetParameters_ResponsePubSubTypes.h"

namespace orchard_nav::test {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

/// One DomainParticipant for a test's raw clients and readers; deletes everything it created.
class RawParticipant {
 public:
  explicit RawParticipant(int domain) {
    participant_ = dds::DomainParticipantFactory::get_instance()->create_participant(
        domain, dds::PARTICIPANT_QOS_DEFAULT);
    if (participant_ == nullptr) throw std::runtime_error("create_participant failed");
    publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
    if (publisher_ == nullptr || subscriber_ == nullptr) {
      throw std::runtime_error("create_publisher/subscriber failed");
    }
  }
  ~RawParticipant() {
    participant_->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  RawParticipant(const RawParticipant&) = delete;
  RawParticipant& operator=(const RawParticipant&) = delete;

  dds::Topic* topic(const std::string& name, dds::TypeSupport type) {
    if (participant_->find_type(type.get_type_name()).empty()) {
      type.register_type(participant_);
    }
    dds::Topic* t = participant_->create_topic(name, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    if (t == nullptr) throw std::runtime_error("create_topic " + name + " failed");
    return t;
  }
  dds::DataWriter* writer(dds::Topic* topic) {
    dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
    qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
    qos.durability().kind = dds::VOLATILE_DURABILITY_QOS;
    qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
    qos.history().depth = 1000;
    dds::DataWriter* w = publisher_->create_datawriter(topic, qos);
    if (w == nullptr) throw std::runtime_error("create_datawriter failed");
    return w;
  }
  dds::DataReader* reader(dds::Topic* topic) {
    dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
    qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
    qos.durability().kind = dds::VOLATILE_DURABILITY_QOS;
    qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
    qos.history().depth = 1000;
    dds::DataReader* r = subscriber_->create_datareader(topic, qos);
    if (r == nullptr) throw std::runtime_error("create_datareader failed");
    return r;
  }

 private:
  dds::DomainParticipant* participant_ = nullptr;
  dds::Publisher* publisher_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;
};

template <typename Request, typename RequestType, typename Response, typename ResponseType>
class RawServiceClient {
 public:
  /// `service` is the fully qualified ROS name, e.g. /track_controller/get_parameters.
  RawServiceClient(RawParticipant& p, const std::string& service) {
    request_writer_ =
        p.writer(p.topic("rq" + service + "Request", dds::TypeSupport(new RequestType())));
    reply_reader_ =
        p.reader(p.topic("rr" + service + "Reply", dds::TypeSupport(new ResponseType())));
  }

  bool available() {
    dds::PublicationMatchedStatus pub;
    dds::SubscriptionMatchedStatus sub;
    request_writer_->get_publication_matched_status(pub);
    reply_reader_->get_subscription_matched_status(sub);
    return pub.current_count > 0 && sub.current_count > 0;
  }

  std::optional<Response> call(Request request, std::chrono::milliseconds timeout) {
    rtps::WriteParams params;
    rtps::SampleIdentity related;
    related.writer_guid(reply_reader_->guid());
    params.related_sample_identity(related);
    if (!request_writer_->write(&request, params)) return std::nullopt;
    const auto sequence = params.sample_identity().sequence_number();
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      Response response;
      dds::SampleInfo info;
      while (reply_reader_->take_next_sample(&response, &info) == ReturnCode_t::RETCODE_OK) {
        if (info.valid_data &&
            info.related_sample_identity.writer_guid() == reply_reader_->guid() &&
            info.related_sample_identity.sequence_number() == sequence) {
          return response;
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return std::nullopt;
  }

 private:
  dds::DataWriter* request_writer_ = nullptr;
  dds::DataReader* reply_reader_ = nullptr;
};

namespace ri = rcl_interfaces;

/// The six clients of one node, as rclpy's AsyncParameterClient holds them.
struct Ros2ParamClient {
  Ros2ParamClient(RawParticipant& p, const std::string& node)
      : get(p, node + "/get_parameters"),
        get_types(p, node + "/get_parameter_types"),
        list(p, node + "/list_parameters"),
        describe(p, node + "/describe_parameters"),
        set(p, node + "/set_parameters"),
        set_atomically(p, node + "/set_parameters_atomically") {}

  /// AsyncParameterClient.wait_for_services: every one of the six must be available.
  bool waitForServices(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      if (get.available() && get_types.available() && list.available() && describe.available() &&
          set.available() && set_atomically.available()) {
        return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }

  RawServiceClient<ri::srv::GetParameters_Request, ri::srv::GetParameters_RequestPubSubType,
                   ri::srv::GetParameters_Response, ri::srv::GetParameters_ResponsePubSubType>
      get;
  RawServiceClient<ri::srv::GetParameterTypes_Request, ri::srv::GetParameterTypes_RequestPubSubType,
                   ri::srv::GetParameterTypes_Response,
                   ri::srv::GetParameterTypes_ResponsePubSubType>
      get_types;
  RawServiceClient<ri::srv::ListParameters_Request, ri::srv::ListParameters_RequestPubSubType,
                   ri::srv::ListParameters_Response, ri::srv::ListParameters_ResponsePubSubType>
      list;
  RawServiceClient<
      ri::srv::DescribeParameters_Request, ri::srv::DescribeParameters_RequestPubSubType,
      ri::srv::DescribeParameters_Response, ri::srv::DescribeParameters_ResponsePubSubType>
      describe;
  RawServiceClient<ri::srv::SetParameters_Request, ri::srv::SetParameters_RequestPubSubType,
                   ri::srv::SetParameters_Response, ri::srv::SetParameters_ResponsePubSubType>
      set;
  RawServiceClient<ri::srv::SetParametersAtomically_Request,
                   ri::srv::SetParametersAtomically_RequestPubSubType,
                   ri::srv::SetParametersAtomically_Response,
                   ri::srv::SetParametersAtomically_ResponsePubSubType>
      set_atomically;
};

}  // namespace orchard_nav::test
