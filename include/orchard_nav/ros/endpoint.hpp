// Typed DDS endpoints behind the ROS-style API. A publisher or subscription owns one
// DataWriter or DataReader on its `rt/` topic, with the QoS and USER_DATA rmw_fastrtps gives.
#pragma once

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "orchard_nav/ros/context.hpp"
#include "orchard_nav/ros/messages.hpp"
#include "orchard_nav/ros/qos.hpp"

namespace orchard_nav::ros {

/// Counts matched remote endpoints, from the DDS listener thread, and wakes the executor so
/// that a spinUntil() waiting for a match re-checks at once.
class MatchCounter : public eprosima::fastdds::dds::DataWriterListener,
                     public eprosima::fastdds::dds::DataReaderListener {
 public:
  explicit MatchCounter(Executor& executor) : executor_(executor) {}
  void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& s) override {
    matched_ = s.current_count;
    onMatched(s.last_subscription_handle, s.current_count_change > 0);
    executor_.wake();
  }
  void on_subscription_matched(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override {
    matched_ = s.current_count;
    executor_.wake();
  }
  int matched() const { return matched_.load(); }

 protected:
  virtual void onMatched(const eprosima::fastrtps::rtps::InstanceHandle_t&, bool) {}
  Executor& executor_;

 private:
  std::atomic<int> matched_{0};
};

/// A reader's listener: counts matches and, when data arrives, only marks the reader ready in
/// the executor (the sample is taken on the spinning thread, executor.hpp). Until attach() it
/// ignores data; the owner calls Executor::notifyData() once after attaching, for samples that
/// arrived before.
class ReadyNotifier : public MatchCounter {
 public:
  explicit ReadyNotifier(Executor& executor) : MatchCounter(executor) {}
  void attach(Executor::ReaderId id) { reader_id_ = id; }
  Executor::ReaderId readerId() const { return reader_id_.load(); }
  void on_data_available(eprosima::fastdds::dds::DataReader*) override {
    const Executor::ReaderId id = reader_id_.load();
    if (id != 0) executor_.notifyData(id);
  }

 private:
  std::atomic<Executor::ReaderId> reader_id_{0};
};

/// The untyped part of a writer: creation with our QoS, graph registration, deletion.
class WriterHandle {
 public:
  WriterHandle(Context& context, const std::string& node_ns, const std::string& node_name,
               const std::string& dds_topic, eprosima::fastdds::dds::TypeSupport type,
               const std::string& ros_type, const Qos& qos,
               eprosima::fastdds::dds::DataWriterListener* listener);
  ~WriterHandle();
  WriterHandle(const WriterHandle&) = delete;
  WriterHandle& operator=(const WriterHandle&) = delete;

  eprosima::fastdds::dds::DataWriter& writer() { return *writer_; }
  Gid gid() const { return toGid(writer_->guid()); }
  const std::string& topicName() const { return topic_name_; }

 private:
  Context& context_;
  std::string node_ns_, node_name_, topic_name_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

/// The untyped part of a reader.
class ReaderHandle {
 public:
  ReaderHandle(Context& context, const std::string& node_ns, const std::string& node_name,
               const std::string& dds_topic, eprosima::fastdds::dds::TypeSupport type,
               const std::string& ros_type, const Qos& qos,
               eprosima::fastdds::dds::DataReaderListener* listener);
  ~ReaderHandle();
  ReaderHandle(const ReaderHandle&) = delete;
  ReaderHandle& operator=(const ReaderHandle&) = delete;

  eprosima::fastdds::dds::DataReader& reader() { return *reader_; }
  Gid gid() const { return toGid(reader_->guid()); }
  const std::string& topicName() const { return topic_name_; }

 private:
  Context& context_;
  std::string node_ns_, node_name_, topic_name_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

template <typename Message>
class Publisher {
 public:
  Publisher(Context& context, const std::string& node_ns, const std::string& node_name,
            const std::string& dds_topic, const Qos& qos)
      : listener_(context.executor()),
        handle_(
            context, node_ns, node_name, dds_topic,
            eprosima::fastdds::dds::TypeSupport(new typename MessageTraits<Message>::PubSubType()),
            MessageTraits<Message>::kName, qos, &listener_) {}

  /// Writes one sample; false if Fast DDS refused it (e.g. history full while reliable).
  bool publish(const Message& message) {
    return handle_.writer().write(const_cast<Message*>(&message));
  }
  int matchedSubscriptions() const { return listener_.matched(); }
  /// Blocks until every reliable subscriber acknowledged what was published, or `timeout`;
  /// returns whether they all did (e.g. a zero Twist before the process exits).
  bool waitForAcknowledgments(std::chrono::milliseconds timeout) {
    return handle_.writer().wait_for_acknowledgments(eprosima::fastrtps::Duration_t(
               static_cast<double>(timeout.count()) / 1000.0)) == ReturnCode_t::RETCODE_OK;
  }
  Gid gid() const { return handle_.gid(); }
  const std::string& topicName() const { return handle_.topicName(); }

 private:
  MatchCounter listener_;
  WriterHandle handle_;
};

/// What the spinning thread hands a subscription's callback when its reader holds several
/// samples (after a stall; see executor.hpp).
enum class Delivery {
  kEverySample,  ///< each sample, oldest first (rclcpp's behaviour)
  kNewestOnly,   ///< only the newest; older ones are dropped and counted (e.g. LiDAR clouds)
};

/// Samples are taken on the spinning thread (executor.hpp), so the reader's KEEP_LAST depth
/// bounds what waits while a callback stalls; the callback runs on the spinning thread, never
/// after the subscription is destroyed.
template <typename Message>
class Subscription {
 public:
  using Callback = std::function<void(const std::shared_ptr<const Message>&)>;

  Subscription(Context& context, const std::string& node_ns, const std::string& node_name,
               const std::string& dds_topic, const Qos& qos, Callback callback,
               Delivery delivery = Delivery::kEverySample)
      : executor_(context.executor()),
        delivery_(delivery),
        callback_(std::make_shared<Callback>(std::move(callback))),
        listener_(context.executor()),
        handle_(
            context, node_ns, node_name, dds_topic,
            eprosima::fastdds::dds::TypeSupport(new typename MessageTraits<Message>::PubSubType()),
            MessageTraits<Message>::kName, qos, &listener_) {
    listener_.attach(executor_.addReader([this] { return takeNext(); }));
    executor_.notifyData(listener_.readerId());  // samples that came before attach()
  }

  ~Subscription() {
    executor_.removeReader(listener_.readerId());
    callback_.reset();
  }

  int matchedPublishers() const { return listener_.matched(); }
  Gid gid() const { return handle_.gid(); }
  const std::string& topicName() const { return handle_.topicName(); }
  /// Samples dropped by Delivery::kNewestOnly because a newer one was waiting.
  std::uint64_t superseded() const { return superseded_.load(); }

 private:
  // On the spinning thread: one valid sample (kEverySample) or the newest (kNewestOnly).
  std::function<void()> takeNext() {
    eprosima::fastdds::dds::DataReader& reader = handle_.reader();
    eprosima::fastdds::dds::SampleInfo info;
    std::shared_ptr<Message> taken;
    auto next = std::make_shared<Message>();
    while (reader.take_next_sample(next.get(), &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      if (taken) ++superseded_;
      taken = std::move(next);
      if (delivery_ == Delivery::kEverySample) break;
      next = std::make_shared<Message>();
    }
    if (!taken) return {};
    return [weak = std::weak_ptr<Callback>(callback_), message = std::move(taken)] {
      if (const auto callback = weak.lock()) (*callback)(message);
    };
  }

  Executor& executor_;
  const Delivery delivery_;
  std::shared_ptr<Callback> callback_;
  std::atomic<std::uint64_t> superseded_{0};
  ReadyNotifier listener_;
  ReaderHandle handle_;
};

}  // namespace orchard_nav::ros
