// The test side of the DDS-Security tests: a plain Fast DDS participant, secured from an
// enclave directory with the same properties as our nodes (security.hpp) or not secured at
// all, with raw readers and writers on ROS wire topics, and the keystores the tests use (made
// by scripts/make_keystore.sh).
#pragma once

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "orchard_nav/ros/security.hpp"

namespace orchard_nav::test {

namespace dds = eprosima::fastdds::dds;

/// Runs a shell command line; @throws std::runtime_error when it fails.
inline void runOrThrow(const std::string& command) {
  if (std::system(command.c_str()) != 0) throw std::runtime_error("failed: " + command);
}

/// One participant with its own publisher and subscriber. Counts the remote endpoints it
/// discovers on ROS topics (`rt/…`), which an unauthenticated participant must never see.
class TestParticipant : public dds::DomainParticipantListener {
 public:
  /// `enclave_dir` empty: no DDS-Security at all. The listener is for discovery only (status
  /// mask none): with data_on_readers it would take the readers' samples.
  TestParticipant(int domain, const std::string& enclave_dir) {
    dds::DomainParticipantQos qos = dds::PARTICIPANT_QOS_DEFAULT;
    qos.name("security_test");
    qos.transport().use_builtin_transports = false;
    qos.transport().user_transports.push_back(
        std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
    if (!enclave_dir.empty()) {
      const auto files = ros::securityFiles(enclave_dir);
      if (!files) throw std::runtime_error("incomplete enclave " + enclave_dir);
      qos.properties(ros::securityProperties(*files));
    }
    participant_ = dds::DomainParticipantFactory::get_instance()->create_participant(
        static_cast<dds::DomainId_t>(domain), qos, this, dds::StatusMask::none());
    if (participant_ == nullptr) throw std::runtime_error("participant refused: " + enclave_dir);
    publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
    if (publisher_ == nullptr || subscriber_ == nullptr) throw std::runtime_error("pub/sub");
  }
  ~TestParticipant() override {
    for (auto* r : readers_) subscriber_->delete_datareader(r);
    for (auto* w : writers_) publisher_->delete_datawriter(w);
    participant_->delete_subscriber(subscriber_);
    participant_->delete_publisher(publisher_);
    for (auto it = topics_.rbegin(); it != topics_.rend(); ++it) participant_->delete_topic(*it);
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  TestParticipant(const TestParticipant&) = delete;
  TestParticipant& operator=(const TestParticipant&) = delete;

  /// A reliable writer (`latched`: transient local, depth 1, as a ROS latched publisher);
  /// nullptr when access control refuses it.
  template <typename PubSubType>
  dds::DataWriter* writer(const std::string& wire_topic, bool latched = false) {
    dds::Topic* t = topic<PubSubType>(wire_topic);
    if (t == nullptr) return nullptr;
    dds::DataWriterQos qos = publisher_->get_default_datawriter_qos();
    qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
    if (latched) {
      qos.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
      qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
      qos.history().depth = 1;
    }
    qos.data_sharing().off();
    dds::DataWriter* w = publisher_->create_datawriter(t, qos);
    if (w != nullptr) writers_.push_back(w);
    return w;
  }

  /// A best-effort reader calling `on_sample` for each valid sample; nullptr when refused.
  template <typename PubSubType, typename Message>
  dds::DataReader* reader(const std::string& wire_topic,
                          std::function<void(const Message&)> on_sample) {
    dds::Topic* t = topic<PubSubType>(wire_topic);
    if (t == nullptr) return nullptr;
    auto listener = std::make_unique<ReaderListener<Message>>(std::move(on_sample));
    dds::DataReaderQos qos = subscriber_->get_default_datareader_qos();
    qos.reliability().kind = dds::BEST_EFFORT_RELIABILITY_QOS;
    qos.data_sharing().off();
    dds::DataReader* r = subscriber_->create_datareader(t, qos, listener.get());
    if (r == nullptr) return nullptr;
    readers_.push_back(r);
    listeners_.push_back(std::move(listener));
    return r;
  }

  /// Remote writers and readers on ROS topics (`rt/…`) discovered so far, as
  /// "writer rt/odom of <guid prefix>".
  std::set<std::string> discoveredRosTopics() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return discovered_;
  }

  void on_publisher_discovery(dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    note("writer", info.info.topicName().to_string(), info.info.guid().guidPrefix);
  }
  void on_subscriber_discovery(dds::DomainParticipant*,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override {
    note("reader", info.info.topicName().to_string(), info.info.guid().guidPrefix);
  }

 private:
  template <typename Message>
  struct ReaderListener : dds::DataReaderListener {
    explicit ReaderListener(std::function<void(const Message&)> f) : on_sample(std::move(f)) {}
    void on_data_available(dds::DataReader* reader) override {
      Message m;
      dds::SampleInfo info;
      while (reader->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
        if (info.valid_data) on_sample(m);
      }
    }
    std::function<void(const Message&)> on_sample;
  };

  template <typename PubSubType>
  dds::Topic* topic(const std::string& wire_topic) {
    if (auto* existing = participant_->lookup_topicdescription(wire_topic)) {
      return dynamic_cast<dds::Topic*>(existing);
    }
    dds::TypeSupport type(new PubSubType());
    if (participant_->find_type(type.get_type_name()).empty() &&
        type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("register_type");
    }
    dds::Topic* t =
        participant_->create_topic(wire_topic, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    if (t != nullptr) topics_.push_back(t);
    return t;
  }

  // Fast DDS reports this participant's own endpoints too: only remote ones count.
  void note(const char* kind, const std::string& topic,
            const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) {
    if (topic.rfind("rt/", 0) != 0 || prefix == participant_->guid().guidPrefix) return;
    std::ostringstream s;
    s << kind << " " << topic << " of " << prefix;
    std::lock_guard<std::mutex> lock(mutex_);
    discovered_.insert(s.str());
  }

  dds::DomainParticipant* participant_ = nullptr;
  dds::Publisher* publisher_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;
  std::vector<dds::Topic*> topics_;
  std::vector<dds::DataWriter*> writers_;
  std::vector<dds::DataReader*> readers_;
  std::vector<std::unique_ptr<dds::DataReaderListener>> listeners_;
  mutable std::mutex mutex_;
  std::set<std::string> discovered_;
};

}  // namespace orchard_nav::test
