// A subscription that hears volatile and transient-local publishers alike.
//
// DDS matches a reader only with writers that offer at least the durability it requests: a
// transient-local reader never matches a volatile writer (Nav2's planner_server on /plan,
// `ros2 topic pub`), and a volatile reader matches a transient-local writer but does not get
// the sample it latched before the reader appeared. This subscription therefore owns one
// reader of each durability on the topic. A transient-local writer matches both, so each of its
// samples arrives twice (and its latched one once, on the transient-local reader); a
// SampleDeduplicator keyed by (writer GUID, sequence number) hands each sample to the callback
// once, and drops a sample older than one already delivered from the same writer.
//
// On the ROS graph this shows as two subscriptions of the node on the topic (`ros2 topic info
// -v`: one reliable + volatile, one reliable + transient local).
//
// Samples are taken on the spinning thread, like a Subscription's (executor.hpp): each reader
// is registered with the executor, its listener only marks it ready, and the KEEP_LAST depth
// bounds what waits in each reader while a callback stalls. Every admitted sample is delivered,
// oldest first. Both readers get the same depth, so that each holds the same samples of a
// transient-local writer: the executor alternates between ready readers, and whichever of the
// two copies is taken first is delivered, the other dropped as a duplicate. (With a shallower
// transient-local reader, its newest copy could be taken before the volatile reader's older
// ones, which the deduplicator would then drop as older.)
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "orchard_nav/ros/endpoint.hpp"
#include "orchard_nav/ros/sample_deduplicator.hpp"

namespace orchard_nav::ros {

/// The reader depth of the mission topics (/plan, /waypoints, /waypoint_speeds).
///
/// A mission is one message, so what matters is the newest; but a Jazzy publisher may write
/// several back to back (`rclcpp::QoS(10)`, the depth of rclcpp's default profile and of most
/// nodes; `ros2 topic pub --times N`; Nav2's planner_server writes /plan reliable + volatile
/// with depth 1 at its planning rate), and a reliable reader of depth 1 keeps only the last one
/// that arrived before the spinning thread took it. Depth 10 = rmw_qos_profile_default's, so
/// that a burst of up to 10 missions reaches the callback in order, as in an rclcpp node with
/// the default profile. Memory: 10 Paths of a few hundred poses each is tens of kB per reader.
/// Reader depth is not part of DDS QoS matching, so this is invisible on the wire.
inline constexpr std::int32_t kMissionTopicDepth = 10;

template <typename Message>
class AnyDurabilitySubscription {
 public:
  using Callback = std::function<void(const std::shared_ptr<const Message>&)>;

  /// Both readers are reliable, keep last `depth`. @pre depth >= 1.
  AnyDurabilitySubscription(Context& context, const std::string& node_ns,
                            const std::string& node_name, const std::string& dds_topic,
                            std::int32_t depth, Callback callback)
      : executor_(context.executor()),
        callback_(std::make_shared<Callback>(std::move(callback))),
        volatile_listener_(context.executor()),
        latched_listener_(context.executor()),
        volatile_reader_(context, node_ns, node_name, dds_topic, typeSupport(),
                         MessageTraits<Message>::kName, Qos::defaults(depth), &volatile_listener_),
        latched_reader_(context, node_ns, node_name, dds_topic, typeSupport(),
                        MessageTraits<Message>::kName, Qos::latched(depth), &latched_listener_) {
    volatile_listener_.attach(executor_.addReader([this] { return takeNext(volatile_reader_); }));
    latched_listener_.attach(executor_.addReader([this] { return takeNext(latched_reader_); }));
    // Samples that came before attach() (the latched one may already be there).
    executor_.notifyData(volatile_listener_.readerId());
    executor_.notifyData(latched_listener_.readerId());
  }

  ~AnyDurabilitySubscription() {
    executor_.removeReader(volatile_listener_.readerId());
    executor_.removeReader(latched_listener_.readerId());
    callback_.reset();
  }
  AnyDurabilitySubscription(const AnyDurabilitySubscription&) = delete;
  AnyDurabilitySubscription& operator=(const AnyDurabilitySubscription&) = delete;

  /// Matched writers on the volatile reader: every reliable publisher of the topic.
  int matchedPublishers() const { return volatile_listener_.matched(); }
  /// Matched writers on the transient-local reader: the latching publishers only.
  int matchedLatchedPublishers() const { return latched_listener_.matched(); }
  const std::string& topicName() const { return volatile_reader_.topicName(); }

 private:
  static eprosima::fastdds::dds::TypeSupport typeSupport() {
    return eprosima::fastdds::dds::TypeSupport(new typename MessageTraits<Message>::PubSubType());
  }

  // On the spinning thread: the next sample of `handle` not yet delivered through either reader
  // (duplicates and invalid samples are taken and skipped), bound to the callback.
  std::function<void()> takeNext(ReaderHandle& handle) {
    eprosima::fastdds::dds::DataReader& reader = handle.reader();
    eprosima::fastdds::dds::SampleInfo info;
    auto message = std::make_shared<Message>();
    while (reader.take_next_sample(message.get(), &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const auto& identity = info.sample_identity;
      if (!deduplicator_.admit(toGid(identity.writer_guid()),
                               identity.sequence_number().to64long())) {
        continue;
      }
      return [weak = std::weak_ptr<Callback>(callback_), message = std::move(message)] {
        if (const auto callback = weak.lock()) (*callback)(message);
      };
    }
    return {};
  }

  Executor& executor_;
  std::shared_ptr<Callback> callback_;
  SampleDeduplicator deduplicator_;  // only used on the spinning thread
  ReadyNotifier volatile_listener_;
  ReadyNotifier latched_listener_;
  ReaderHandle volatile_reader_;
  ReaderHandle latched_reader_;
};

}  // namespace orchard_nav::ros
