// bench_dds_security_latency [--samples N] [--domain ID]
// The cost of DDS-Security on the two messages that matter: a 64 x 2048 PointCloud2 (48-byte
// points, 6.3 MB, as the soak program's and the sim's Ouster clouds) at 10 Hz, and a Twist
// (/cmd_vel) at 50 Hz, from one participant to another over UDP loopback (intraprocess
// delivery off, so every sample goes through the transport and, secured, through
// AES-GCM-GMAC), first unsecured, then with an SROS2 keystore made by scripts/make_keystore.sh
// (governance: data encrypted, RTPS messages signed). Latency = receive time - the
// send time written in the message. Prints median, 95th percentile and max per case.
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/attributes/LibrarySettingsAttributes.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "geometry_msgs/msg/TwistPubSubTypes.h"
#include "orchard_nav/ros/security.hpp"
#include "sensor_msgs/msg/PointCloud2PubSubTypes.h"

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

namespace {

double nowSeconds() {
  return std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
}

struct Latencies {
  std::mutex mutex;
  std::vector<double> ms;
  void add(double sent_s) {
    std::lock_guard<std::mutex> lock(mutex);
    ms.push_back(1000.0 * (nowSeconds() - sent_s));
  }
};

template <typename Message>
class Listener : public fdds::DataReaderListener {
 public:
  Listener(Latencies& out, double (*sent)(const Message&)) : out_(out), sent_(sent) {}
  void on_data_available(fdds::DataReader* reader) override {
    Message m;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) out_.add(sent_(m));
    }
  }

 private:
  Latencies& out_;
  double (*sent_)(const Message&);
};

// One participant: UDPv4 only (as our nodes), with big socket buffers for the cloud.
fdds::DomainParticipant* makeParticipant(int domain, const std::string& enclave_dir) {
  fdds::DomainParticipantQos qos = fdds::PARTICIPANT_QOS_DEFAULT;
  qos.transport().use_builtin_transports = false;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->sendBufferSize = udp->receiveBufferSize = 8u << 20;
  qos.transport().user_transports.push_back(udp);
  if (!enclave_dir.empty()) {
    const auto files = orchard_nav::ros::securityFiles(enclave_dir);
    if (!files) throw std::runtime_error("incomplete enclave " + enclave_dir);
    qos.properties(orchard_nav::ros::securityProperties(*files));
  }
  auto* p = fdds::DomainParticipantFactory::get_instance()->create_participant(domain, qos);
  if (p == nullptr) throw std::runtime_error("participant refused (" + enclave_dir + ")");
  return p;
}

template <typename PubSubType, typename Message>
std::vector<double> measure(int domain, const std::string& writer_enclave,
                            const std::string& reader_enclave, const std::string& topic_name,
                            Message message, void (*stamp)(Message&, double),
                            double (*sent)(const Message&), int samples,
                            std::chrono::milliseconds period) {
  fdds::DomainParticipant* wp = makeParticipant(domain, writer_enclave);
  fdds::DomainParticipant* rp = makeParticipant(domain, reader_enclave);
  Latencies latencies;
  Listener<Message> listener(latencies, sent);
  fdds::TypeSupport wt(new PubSubType()), rt(new PubSubType());
  if (wt.register_type(wp) != ReturnCode_t::RETCODE_OK ||
      rt.register_type(rp) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("register_type");
  }
  fdds::Topic* wtopic = wp->create_topic(topic_name, wt.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::Topic* rtopic = rp->create_topic(topic_name, rt.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::Publisher* pub = wp->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  fdds::Subscriber* sub = rp->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (wtopic == nullptr || rtopic == nullptr || pub == nullptr || sub == nullptr) {
    throw std::runtime_error("create topic/publisher/subscriber");
  }
  // As our layer: reliable keep-last, growing payloads, synchronous publication.
  fdds::DataWriterQos wq = pub->get_default_datawriter_qos();
  wq.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  wq.history().depth = 5;
  wq.endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  wq.publish_mode().kind = fdds::SYNCHRONOUS_PUBLISH_MODE;
  wq.data_sharing().off();
  fdds::DataReaderQos rq = sub->get_default_datareader_qos();
  rq.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  rq.history().depth = 5;
  rq.endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  rq.data_sharing().off();
  fdds::DataWriter* writer = pub->create_datawriter(wtopic, wq);
  fdds::DataReader* reader = sub->create_datareader(rtopic, rq, &listener);
  if (writer == nullptr || reader == nullptr) throw std::runtime_error("create writer/reader");
  fdds::PublicationMatchedStatus matched;
  for (int i = 0;
       i < 300 && (writer->get_publication_matched_status(matched), matched.current_count == 0);
       ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (matched.current_count == 0) throw std::runtime_error("writer and reader never matched");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  for (int i = 0; i < samples + 5; ++i) {  // the first 5 warm up
    if (i == 5) {
      std::lock_guard<std::mutex> lock(latencies.mutex);
      latencies.ms.clear();
    }
    stamp(message, nowSeconds());
    writer->write(&message);
    std::this_thread::sleep_for(period);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  sub->delete_datareader(reader);
  pub->delete_datawriter(writer);
  rp->delete_subscriber(sub);
  wp->delete_publisher(pub);
  rp->delete_topic(rtopic);
  wp->delete_topic(wtopic);
  fdds::DomainParticipantFactory::get_instance()->delete_participant(rp);
  fdds::DomainParticipantFactory::get_instance()->delete_participant(wp);
  std::lock_guard<std::mutex> lock(latencies.mutex);
  return latencies.ms;
}

void print(const char* what, const char* mode, std::vector<double> ms, int sent) {
  if (ms.empty()) {
    std::printf("%-26s %-9s received 0 of %d\n", what, mode, sent);
    return;
  }
  std::sort(ms.begin(), ms.end());
  const auto at = [&](double q) { return ms[static_cast<std::size_t>(q * (ms.size() - 1))]; };
  std::printf("%-26s %-9s %4zu/%-4d median %8.3f ms  p95 %8.3f ms  max %8.3f ms\n", what, mode,
              ms.size(), sent, at(0.5), at(0.95), ms.back());
}

void stampCloud(sensor_msgs::msg::PointCloud2& m, double t) {
  m.header().stamp().sec(static_cast<int32_t>(t));
  m.header().stamp().nanosec(static_cast<uint32_t>((t - static_cast<int32_t>(t)) * 1e9));
}
double cloudSent(const sensor_msgs::msg::PointCloud2& m) {
  return m.header().stamp().sec() + 1e-9 * m.header().stamp().nanosec();
}
void stampTwist(geometry_msgs::msg::Twist& m, double t) { m.linear().x(t); }
double twistSent(const geometry_msgs::msg::Twist& m) { return m.linear().x(); }

}  // namespace

int main(int argc, char** argv) {
  int samples = 100;
  int domain = 231;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--samples") samples = std::atoi(argv[i + 1]);
    if (flag == "--domain") domain = std::atoi(argv[i + 1]);
  }
  // Through the transport (and the crypto plugin) even within one process.
  eprosima::fastrtps::LibrarySettingsAttributes library;
  library.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(library);

  namespace fs = std::filesystem;
  const fs::path keystore = fs::temp_directory_path() / "orchard_nav_bench_keystore";
  const fs::path policy = fs::temp_directory_path() / "orchard_nav_bench_policy.xml";
  fs::remove_all(keystore);
  std::FILE* f = std::fopen(policy.c_str(), "w");
  std::fputs(
      "<policy version=\"0.2.0\"><enclaves>"
      "<enclave path=\"/bench/writer\"><profiles><profile ns=\"/\" node=\"writer\">"
      "<topics publish=\"ALLOW\"><topic>cloud</topic><topic>cmd_vel</topic></topics>"
      "</profile></profiles></enclave>"
      "<enclave path=\"/bench/reader\"><profiles><profile ns=\"/\" node=\"reader\">"
      "<topics subscribe=\"ALLOW\"><topic>cloud</topic><topic>cmd_vel</topic></topics>"
      "</profile></profiles></enclave></enclaves></policy>\n",
      f);
  std::fclose(f);
  const std::string make = std::string(SOURCE_DIR) + "/scripts/make_keystore.sh " +
                           keystore.string() + " --domain " + std::to_string(domain) +
                           " --policy " + policy.string() + " > /dev/null";
  if (std::system(make.c_str()) != 0) {
    std::fprintf(stderr, "failed: %s\n", make.c_str());
    return 1;
  }
  const std::string w = (keystore / "enclaves/bench/writer").string();
  const std::string r = (keystore / "enclaves/bench/reader").string();

  sensor_msgs::msg::PointCloud2 cloud;
  cloud.height(64);
  cloud.width(2048);
  cloud.point_step(48);
  cloud.row_step(48 * 2048);
  cloud.data().assign(64u * 2048u * 48u, 0x5a);
  geometry_msgs::msg::Twist twist;

  std::printf("DDS-Security cost, UDP loopback, domain %d, %d samples per case\n", domain, samples);
  for (const bool secured : {false, true}) {
    const char* mode = secured ? "secured" : "plain";
    print("PointCloud2 64x2048 6.3MB", mode,
          measure<sensor_msgs::msg::PointCloud2PubSubType>(
              domain, secured ? w : "", secured ? r : "", "rt/cloud", cloud, stampCloud, cloudSent,
              samples, std::chrono::milliseconds(100)),
          samples);
    print("Twist /cmd_vel", mode,
          measure<geometry_msgs::msg::TwistPubSubType>(domain, secured ? w : "", secured ? r : "",
                                                       "rt/cmd_vel", twist, stampTwist, twistSent,
                                                       samples, std::chrono::milliseconds(20)),
          samples);
  }
  fs::remove_all(keystore);
  fs::remove(policy);
  return 0;
}
