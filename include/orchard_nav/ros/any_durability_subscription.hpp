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
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "orchard_nav/ros/endpoint.hpp"
#include "orchard_nav/ros/sample_deduplicator.hpp"

namespace orchard_nav::ros {

template <typename Message>
class AnyDurabilitySubscription {
 public:
  using Callback = std::function<void(const std::shared_ptr<const Message>&)>;

  /// Both readers are reliable, keep last `depth`. @pre depth >= 1.
  AnyDurabilitySubscription(Context& context, const std::string& node_ns,
                            const std::string& node_name, const std::string& dds_topic,
                            std::int32_t depth, Callback callback)
      : callback_(std::make_shared<Callback>(std::move(callback))),
        deduplicator_(std::make_shared<SampleDeduplicator>()),
        volatile_listener_(context.executor(), callback_, deduplicator_),
        latched_listener_(context.executor(), callback_, deduplicator_),
        volatile_reader_(context, node_ns, node_name, dds_topic, typeSupport(),
                         MessageTraits<Message>::kName, Qos::defaults(depth), &volatile_listener_),
        latched_reader_(context, node_ns, node_name, dds_topic, typeSupport(),
                        MessageTraits<Message>::kName, Qos::latched(depth), &latched_listener_) {}

  ~AnyDurabilitySubscription() { callback_.reset(); }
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

  class Listener : public MatchCounter {
   public:
    Listener(Executor& executor, const std::shared_ptr<Callback>& callback,
             std::shared_ptr<SampleDeduplicator> deduplicator)
        : MatchCounter(executor), callback_(callback), deduplicator_(std::move(deduplicator)) {}
    void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
      eprosima::fastdds::dds::SampleInfo info;
      auto message = std::make_shared<Message>();
      while (reader->take_next_sample(message.get(), &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        const auto& identity = info.sample_identity;
        if (!deduplicator_->admit(toGid(identity.writer_guid()),
                                  identity.sequence_number().to64long())) {
          continue;
        }
        executor_.post([weak = callback_, message] {
          if (const auto callback = weak.lock()) (*callback)(message);
        });
        message = std::make_shared<Message>();
      }
    }

   private:
    std::weak_ptr<Callback> callback_;
    std::shared_ptr<SampleDeduplicator> deduplicator_;
  };

  std::shared_ptr<Callback> callback_;
  std::shared_ptr<SampleDeduplicator> deduplicator_;
  Listener volatile_listener_;
  Listener latched_listener_;
  ReaderHandle volatile_reader_;
  ReaderHandle latched_reader_;
};

}  // namespace orchard_nav::ros
