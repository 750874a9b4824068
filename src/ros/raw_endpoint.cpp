#include "orchard_nav/ros/raw_endpoint.hpp"

#include <fastdds/rtps/common/SerializedPayload.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>

#include <cstring>
#include <stdexcept>

#include "orchard_nav/msgs/type_registry.hpp"

namespace orchard_nav::ros {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::SerializedPayload_t;

namespace {

/// Payload pools start at this size and grow (PREALLOCATED_WITH_REALLOC, set by applyQos).
constexpr std::uint32_t kInitialPayloadBytes = 1024;

/// The topic of a raw endpoint, refusing a topic whose type support is a typed one: that
/// support would read our SerializedMessage as a generated message class.
dds::TypeSupport rawTypeFor(Context& context, const std::string& ros_type) {
  dds::TypeSupport type(new RawTopicType(ros_type));
  const dds::TypeSupport registered = context.participant().find_type(type.get_type_name());
  if (!registered.empty() && dynamic_cast<RawTopicType*>(registered.get()) == nullptr) {
    throw std::invalid_argument("type " + type.get_type_name() +
                                " is already registered with a typed support in this process; "
                                "raw and typed endpoints of one type cannot share a Context");
  }
  return registered.empty() ? type : registered;
}

}  // namespace

RawTopicType::RawTopicType(const std::string& ros_type) : ros_type_(ros_type) {
  msgs::builtinTypes().message(ros_type);  // throws std::out_of_range for an unknown type
  setName(msgs::ddsTypeName(ros_type).c_str());
  m_typeSize = kInitialPayloadBytes;
  m_isGetKeyDefined = false;
}

bool RawTopicType::serialize(void* data, SerializedPayload_t* payload) {
  const auto& message = *static_cast<SerializedMessage*>(data);
  // The payload pool sized the buffer from getSerializedSizeProvider().
  if (message.bytes.size() > payload->max_size) return false;
  std::memcpy(payload->data, message.bytes.data(), message.bytes.size());
  payload->length = static_cast<std::uint32_t>(message.bytes.size());
  payload->encapsulation = message.bytes.size() > 1 && message.bytes[1] == 0 ? CDR_BE : CDR_LE;
  return true;
}

bool RawTopicType::deserialize(SerializedPayload_t* payload, void* data) {
  auto& message = *static_cast<SerializedMessage*>(data);
  message.bytes.assign(payload->data, payload->data + payload->length);
  return true;
}

std::function<uint32_t()> RawTopicType::getSerializedSizeProvider(void* data) {
  return [data]() -> uint32_t {
    return static_cast<uint32_t>(static_cast<SerializedMessage*>(data)->bytes.size());
  };
}

void* RawTopicType::createData() { return new SerializedMessage(); }

void RawTopicType::deleteData(void* data) { delete static_cast<SerializedMessage*>(data); }

bool RawTopicType::getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) {
  return false;  // ROS 2 topics are keyless
}

std::string checkCdrEncapsulation(const std::uint8_t* data, std::size_t size) {
  if (size < 4) {
    return "a CDR message has at least its 4-byte encapsulation header, got " +
           std::to_string(size) + " bytes";
  }
  if (data[0] != 0 || data[1] > 1) {
    return "encapsulation header " + std::to_string(data[0]) + " " + std::to_string(data[1]) +
           " is not CDR (expected 0 0 big endian or 0 1 little endian)";
  }
  return {};
}

RawPublisher::RawPublisher(Context& context, const std::string& node_ns,
                           const std::string& node_name, const std::string& dds_topic,
                           const std::string& ros_type, const Qos& qos)
    : ros_type_(ros_type),
      listener_(context.executor()),
      handle_(context, node_ns, node_name, dds_topic, rawTypeFor(context, ros_type), ros_type, qos,
              &listener_) {}

bool RawPublisher::publish(const std::uint8_t* data, std::size_t size) {
  if (!checkCdrEncapsulation(data, size).empty()) return false;
  SerializedMessage message;
  message.bytes.assign(data, data + size);
  return handle_.writer().write(&message);
}

RawSubscription::RawSubscription(Context& context, const std::string& node_ns,
                                 const std::string& node_name, const std::string& dds_topic,
                                 const std::string& ros_type, const Qos& qos, Callback callback)
    : listener_(context.executor(), std::move(callback)),
      handle_(context, node_ns, node_name, dds_topic, rawTypeFor(context, ros_type), ros_type, qos,
              &listener_) {}

void RawSubscription::Listener::on_data_available(dds::DataReader* reader) {
  dds::SampleInfo info;
  auto message = std::make_shared<SerializedMessage>();
  while (reader->take_next_sample(message.get(), &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    message->source_timestamp_ns =
        static_cast<std::int64_t>(info.source_timestamp.seconds()) * 1000000000LL +
        static_cast<std::int64_t>(info.source_timestamp.nanosec());
    callback_(message);
    message = std::make_shared<SerializedMessage>();
  }
}

}  // namespace orchard_nav::ros
