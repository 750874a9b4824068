#include "orchard_nav/ros/context.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "orchard_nav/msgs/type_registry.hpp"
#include "orchard_nav/ros/discovery.hpp"
#include "orchard_nav/ros/logger.hpp"
#include "orchard_nav/ros/security.hpp"
#include "rmw_dds_common/msg/ParticipantEntitiesInfoPubSubTypes.h"

namespace orchard_nav::ros {

namespace {

// The binding of ExecutorScope, per thread (a thread serves at most one executor at a time).
thread_local const Context* t_scope_context = nullptr;
thread_local Executor* t_scope_executor = nullptr;

}  // namespace

ExecutorScope::ExecutorScope(const Context& context, Executor& executor)
    : previous_context_(t_scope_context), previous_executor_(t_scope_executor) {
  t_scope_context = &context;
  t_scope_executor = &executor;
}

ExecutorScope::~ExecutorScope() {
  t_scope_context = previous_context_;
  t_scope_executor = previous_executor_;
}

Executor& Context::executor() {
  return t_scope_context == this && t_scope_executor != nullptr ? *t_scope_executor : executor_;
}

namespace dds = eprosima::fastdds::dds;

namespace {

std::vector<eprosima::fastrtps::rtps::octet> bytes(const std::string& s) {
  return {s.begin(), s.end()};
}

bool envFlag(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr && std::string(v) == "1";
}

template <typename EndpointQos>
void applyCommon(const Qos& qos, const std::string& type_hash, bool shared_memory,
                 EndpointQos& out) {
  out.reliability().kind = qos.reliability == Qos::Reliability::kReliable
                               ? dds::RELIABLE_RELIABILITY_QOS
                               : dds::BEST_EFFORT_RELIABILITY_QOS;
  out.durability().kind = qos.durability == Qos::Durability::kTransientLocal
                              ? dds::TRANSIENT_LOCAL_DURABILITY_QOS
                              : dds::VOLATILE_DURABILITY_QOS;
  out.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  out.history().depth = qos.depth;
  if (qos.lifespan_s > 0.0)
    out.lifespan().duration = eprosima::fastrtps::Duration_t(qos.lifespan_s);
  // As rmw_fastrtps: unbounded types need payloads that grow; data sharing only with SHM.
  out.endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  if (!shared_memory) out.data_sharing().off();
  out.user_data().setValue(bytes("typehash=" + type_hash + ";"));
}

}  // namespace

Gid toGid(const eprosima::fastrtps::rtps::GUID_t& guid) {
  Gid gid{};
  std::memcpy(gid.data(), guid.guidPrefix.value, 12);
  std::memcpy(gid.data() + 12, guid.entityId.value, 4);
  return gid;
}

void applyQos(const Qos& qos, const std::string& type_hash, bool shared_memory,
              dds::DataWriterQos& out) {
  applyCommon(qos, type_hash, shared_memory, out);
  out.publish_mode().kind = dds::SYNCHRONOUS_PUBLISH_MODE;
}

void applyQos(const Qos& qos, const std::string& type_hash, bool shared_memory,
              dds::DataReaderQos& out) {
  applyCommon(qos, type_hash, shared_memory, out);
}

int resolveDomainId(int requested) {
  if (requested >= 0) return requested;
  const char* env = std::getenv("ROS_DOMAIN_ID");
  if (env == nullptr || *env == '\0') return 0;
  char* end = nullptr;
  const long id = std::strtol(env, &end, 10);
  if (*end != '\0' || id < 0 || id > 232) {
    throw std::invalid_argument(std::string("ROS_DOMAIN_ID='") + env +
                                "': expected an integer in [0, 232]");
  }
  return static_cast<int>(id);
}

Context::Context(ContextOptions options)
    : options_(options), domain_id_(resolveDomainId(options.domain_id)) {
  if (envFlag("ORCHARD_NAV_SHM")) options_.shared_memory = true;
}

Context::~Context() {
  executor_.shutdown();
  std::lock_guard<std::mutex> lock(mutex_);
  if (participant_ == nullptr) return;
  // A refused delete means an entity outlived its owner (e.g. a node's reader still exists,
  // so the subscriber cannot go): say which, then let Fast DDS delete whatever is left so the
  // participant does not leak its sockets and threads.
  const Logger logger("orchard_nav.context");
  bool clean = true;
  const auto check = [&](ReturnCode_t rc, const char* what) {
    if (rc == ReturnCode_t::RETCODE_OK) return;
    logger.error(std::string("Fast DDS refused to delete ") + what + " (return code " +
                 std::to_string(rc()) + ")");
    clean = false;
  };
  if (discovery_reader_ != nullptr) {
    check(subscriber_->delete_datareader(discovery_reader_), "the ros_discovery_info reader");
  }
  if (discovery_writer_ != nullptr) {
    check(publisher_->delete_datawriter(discovery_writer_), "the ros_discovery_info writer");
  }
  check(participant_->delete_subscriber(subscriber_), "the subscriber");
  check(participant_->delete_publisher(publisher_), "the publisher");
  for (auto it = topics_.rbegin(); it != topics_.rend(); ++it) {
    check(participant_->delete_topic(*it), "a topic");
  }
  if (!clean) {
    check(participant_->delete_contained_entities(), "the participant's remaining entities");
  }
  check(dds::DomainParticipantFactory::get_instance()->delete_participant(participant_),
        "the participant");
}

void Context::createParticipant() {
  dds::DomainParticipantQos qos = dds::PARTICIPANT_QOS_DEFAULT;
  // As rmw_fastrtps Jazzy: the participant is named after the enclave, and USER_DATA carries
  // the --enclave argument (the override only picks credentials).
  const std::string enclave = options_.enclave.empty() ? "/" : options_.enclave;
  qos.name(enclave);
  qos.user_data().setValue(bytes("enclave=" + enclave + ";"));
  const SecurityPlan security = planSecurity(readSecuritySettings(options_.enclave));
  if (!security.warning.empty()) Logger("orchard_nav.security").warn(security.warning);
  if (security.secured) qos.properties(security.properties);
  const DiscoverySettings discovery =
      options_.discovery ? *options_.discovery : readDiscoverySettings();
  const Logger discovery_logger("rcl");
  for (const std::string& warning : discovery.warnings) discovery_logger.warn(warning);
  applyDiscovery(discovery, {options_.shared_memory, options_.socket_buffer_bytes}, qos);
  participant_ = dds::DomainParticipantFactory::get_instance()->create_participant(
      static_cast<dds::DomainId_t>(domain_id_), qos, &tracker_, dds::StatusMask::none());
  if (participant_ == nullptr && security.secured) {
    throw std::runtime_error(
        "Fast DDS could not create a secured participant on domain " + std::to_string(domain_id_) +
        " from enclave " + security.secure_root +
        ": a certificate or signed document did not verify (expired, another CA, tampered, "
        "or a governance/permissions file for another domain); Fast DDS's log above says which");
  }
  if (participant_ == nullptr) {
    throw std::runtime_error("Fast DDS could not create a participant on domain " +
                             std::to_string(domain_id_));
  }
  secured_ = security.secured;
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    throw std::runtime_error("Fast DDS could not create the publisher or subscriber");
  }
}

dds::DomainParticipant& Context::participant() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (participant_ == nullptr) createParticipant();
  return *participant_;
}

bool Context::secured() {
  participant();
  std::lock_guard<std::mutex> lock(mutex_);
  return secured_;
}

dds::Publisher& Context::publisher() {
  participant();
  return *publisher_;
}

dds::Subscriber& Context::subscriber() {
  participant();
  return *subscriber_;
}

dds::Topic& Context::topic(const std::string& dds_topic, dds::TypeSupport type) {
  dds::DomainParticipant& p = participant();
  std::lock_guard<std::mutex> lock(mutex_);
  for (dds::Topic* t : topics_) {
    if (t->get_name() == dds_topic) {
      if (t->get_type_name() != type.get_type_name()) {
        throw std::invalid_argument("topic " + dds_topic + " already has type " +
                                    t->get_type_name() + ", not " + type.get_type_name());
      }
      return *t;
    }
  }
  if (p.find_type(type.get_type_name()).empty() &&
      type.register_type(&p) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("Fast DDS could not register type " + type.get_type_name());
  }
  dds::Topic* t = p.create_topic(dds_topic, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  if (t == nullptr) throw std::runtime_error("Fast DDS could not create topic " + dds_topic);
  topics_.push_back(t);
  return *t;
}

void Context::addNode(const std::string& ns, const std::string& name) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& n : nodes_) {
      if (n.ns == ns && n.name == name) {
        throw std::invalid_argument("a node " + ns + (ns == "/" ? "" : "/") + name +
                                    " already exists in this process");
      }
    }
    nodes_.push_back({ns, name, {}, {}});
  }
  publishGraph();
}

void Context::removeNode(const std::string& ns, const std::string& name) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    nodes_.erase(
        std::remove_if(nodes_.begin(), nodes_.end(),
                       [&](const NodeEntities& n) { return n.ns == ns && n.name == name; }),
        nodes_.end());
  }
  publishGraph();
}

void Context::addEndpoint(const std::string& ns, const std::string& name, const Gid& gid,
                          bool is_writer) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& n : nodes_) {
      if (n.ns == ns && n.name == name) (is_writer ? n.writers : n.readers).push_back(gid);
    }
  }
  publishGraph();
}

void Context::removeEndpoint(const std::string& ns, const std::string& name, const Gid& gid) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& n : nodes_) {
      if (n.ns != ns || n.name != name) continue;
      for (auto* list : {&n.readers, &n.writers}) {
        list->erase(std::remove(list->begin(), list->end(), gid), list->end());
      }
    }
  }
  publishGraph();
}

std::vector<Context::NodeEntities> Context::graph() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return nodes_;
}

void Context::ParticipantTracker::on_participant_discovery(
    dds::DomainParticipant*, eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) {
  using Status = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
  const Gid gid = toGid(info.info.m_guid);
  std::lock_guard<std::mutex> lock(mutex_);
  const auto known = std::find(participants_.begin(), participants_.end(), gid);
  if (info.status == Status::DISCOVERED_PARTICIPANT && known == participants_.end()) {
    participants_.push_back(gid);
  } else if ((info.status == Status::REMOVED_PARTICIPANT ||
              info.status == Status::DROPPED_PARTICIPANT) &&
             known != participants_.end()) {
    participants_.erase(known);
  }
}

std::vector<Gid> Context::ParticipantTracker::participants() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return participants_;
}

std::vector<Gid> Context::discoveredParticipants() const { return tracker_.participants(); }

void Context::createDiscoveryWriter() {
  // Same name, type and QoS as rmw_dds_common's graph publisher (no `rt/` prefix).
  dds::Topic& t =
      topic("ros_discovery_info",
            dds::TypeSupport(new rmw_dds_common::msg::ParticipantEntitiesInfoPubSubType()));
  std::lock_guard<std::mutex> lock(mutex_);
  if (discovery_writer_ != nullptr) return;
  dds::DataWriterQos qos = publisher_->get_default_datawriter_qos();
  applyQos(Qos::latched(),
           msgs::builtinTypes().typeHash("rmw_dds_common/msg/ParticipantEntitiesInfo"),
           options_.shared_memory, qos);
  discovery_writer_ = publisher_->create_datawriter(&t, qos);
  if (discovery_writer_ == nullptr) {
    throw std::runtime_error("Fast DDS could not create the ros_discovery_info writer");
  }
  // rmw_dds_common's graph cache reads every participant's snapshot; ours keeps no cache, but
  // the reader is on the wire as rmw's is: a Discovery Server (v2) introduces two clients only
  // through a topic they share, and every ROS 2 participant shares this one.
  dds::DataReaderQos reader_qos = subscriber_->get_default_datareader_qos();
  applyQos(Qos::latched(),
           msgs::builtinTypes().typeHash("rmw_dds_common/msg/ParticipantEntitiesInfo"),
           options_.shared_memory, reader_qos);
  discovery_reader_ = subscriber_->create_datareader(&t, reader_qos);
  if (discovery_reader_ == nullptr) {
    throw std::runtime_error("Fast DDS could not create the ros_discovery_info reader");
  }
}

void Context::publishGraph() {
  using Info = rmw_dds_common::msg::ParticipantEntitiesInfo;
  dds::DomainParticipant& p = participant();
  createDiscoveryWriter();
  std::lock_guard<std::mutex> lock(mutex_);
  Info info;
  const Gid participant_gid = toGid(p.guid());
  std::copy(participant_gid.begin(), participant_gid.end(), info.gid().data().begin());
  for (const NodeEntities& n : nodes_) {
    rmw_dds_common::msg::NodeEntitiesInfo node;
    node.node_namespace(eprosima::fastrtps::fixed_string<256>(n.ns.c_str()));
    node.node_name(eprosima::fastrtps::fixed_string<256>(n.name.c_str()));
    for (const auto& [list, out] : {std::pair{&n.readers, &node.reader_gid_seq()},
                                    std::pair{&n.writers, &node.writer_gid_seq()}}) {
      for (const Gid& g : *list) {
        rmw_dds_common::msg::Gid gid;
        std::copy(g.begin(), g.end(), gid.data().begin());
        out->push_back(gid);
      }
    }
    info.node_entities_info_seq().push_back(node);
  }
  discovery_writer_->write(&info);
}

}  // namespace orchard_nav::ros
