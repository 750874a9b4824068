// Type-erased DDS endpoints that carry a ROS message as its serialized CDR bytes, for bridges
// and recorders that pass messages through without decoding them. The bytes are the full DDS
// serialized payload: the 4-byte encapsulation header (00 01 00 00 for XCDR1 little endian)
// followed by the CDR body, exactly what Foxglove's `cdr` encoding and ROS 2 bags carry.
// Endpoints match ROS 2 ones as the typed Publisher/Subscription do: `rt/` topic, mangled type
// name (`nav_msgs::msg::dds_::Odometry_`), the QoS of ros::Qos and USER_DATA
// `typehash=RIHS01_…;` from msgs::builtinTypes().
#pragma once

#include <fastdds/dds/topic/TopicDataType.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "orchard_nav/ros/endpoint.hpp"

namespace orchard_nav::ros {

/// One serialized message: encapsulation header + CDR body.
struct SerializedMessage {
  std::vector<std::uint8_t> bytes;
  /// Source timestamp of a received sample [ns since the epoch], 0 when unknown.
  std::int64_t source_timestamp_ns = 0;
};

/// A Fast DDS type whose samples are SerializedMessage: serialize and deserialize copy bytes.
/// getName() is the ROS 2 mangled name of `ros_type` (e.g. `nav_msgs/msg/Odometry`), so the
/// endpoints match those of any ROS 2 implementation of that type.
class RawTopicType : public eprosima::fastdds::dds::TopicDataType {
 public:
  /// @throws std::out_of_range if `ros_type` is not in msgs::builtinTypes().
  explicit RawTopicType(const std::string& ros_type);

  const std::string& rosType() const { return ros_type_; }

  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override;
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override;
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override;
  void* createData() override;
  void deleteData(void* data) override;
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle,
              bool force_md5) override;

 private:
  std::string ros_type_;
};

/// Checks that a serialized message starts with a CDR (XCDR1) encapsulation header: 4 bytes,
/// representation id 00 00 (big endian) or 00 01 (little endian), options 00 00 ignored.
/// Returns an empty string if it does, otherwise what is wrong.
std::string checkCdrEncapsulation(const std::uint8_t* data, std::size_t size);

/// Writes serialized messages of one ROS type on `dds_topic`.
class RawPublisher {
 public:
  /// @throws std::out_of_range for an unknown type, std::invalid_argument if the topic already
  /// exists in `context` with another type or with a typed (not raw) type support.
  RawPublisher(Context& context, const std::string& node_ns, const std::string& node_name,
               const std::string& dds_topic, const std::string& ros_type, const Qos& qos);

  /// Writes one sample. @return false if the bytes do not start with a CDR encapsulation
  /// header or Fast DDS refused the sample. Thread-safe.
  bool publish(const std::uint8_t* data, std::size_t size);
  int matchedSubscriptions() const { return listener_.matched(); }
  const std::string& topicName() const { return handle_.topicName(); }
  const std::string& rosType() const { return ros_type_; }

 private:
  std::string ros_type_;
  MatchCounter listener_;
  WriterHandle handle_;
};

/// Reads serialized messages of one ROS type from `dds_topic`. Unlike Subscription, the
/// callback runs on the Fast DDS listener thread (a pass-through has nothing to protect and
/// forwards the bytes to its own thread); it must be quick and thread-safe, and it is not
/// called any more once the destructor has returned.
class RawSubscription {
 public:
  using Callback = std::function<void(const std::shared_ptr<const SerializedMessage>&)>;

  /// @throws as RawPublisher.
  RawSubscription(Context& context, const std::string& node_ns, const std::string& node_name,
                  const std::string& dds_topic, const std::string& ros_type, const Qos& qos,
                  Callback callback);

  int matchedPublishers() const { return listener_.matched(); }
  const std::string& topicName() const { return handle_.topicName(); }

 private:
  class Listener : public MatchCounter {
   public:
    Listener(Executor& executor, Callback callback)
        : MatchCounter(executor), callback_(std::move(callback)) {}
    void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;

   private:
    Callback callback_;
  };

  Listener listener_;
  ReaderHandle handle_;
};

}  // namespace orchard_nav::ros
