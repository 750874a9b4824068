#include "orchard_nav/ros/endpoint.hpp"

#include <stdexcept>

#include "orchard_nav/msgs/type_registry.hpp"

namespace orchard_nav::ros {

namespace dds = eprosima::fastdds::dds;

namespace {

// Every endpoint carries its own message's hash; a service's request and reply endpoints carry
// the `_Request` / `_Response` message's, as rmw_fastrtps Jazzy does (it creates them from the
// request and response message type supports), not the service type's.
std::string hashFor(const std::string& ros_type) { return msgs::builtinTypes().typeHash(ros_type); }

}  // namespace

WriterHandle::WriterHandle(Context& context, const std::string& node_ns,
                           const std::string& node_name, const std::string& dds_topic,
                           dds::TypeSupport type, const std::string& ros_type, const Qos& qos,
                           dds::DataWriterListener* listener)
    : context_(context), node_ns_(node_ns), node_name_(node_name), topic_name_(dds_topic) {
  dds::Topic& topic = context.topic(dds_topic, type);
  dds::DataWriterQos writer_qos = context.publisher().get_default_datawriter_qos();
  applyQos(qos, hashFor(ros_type), context.sharedMemory(), writer_qos);
  writer_ = context.publisher().create_datawriter(&topic, writer_qos, listener,
                                                  dds::StatusMask::publication_matched());
  if (writer_ == nullptr)
    throw std::runtime_error("Fast DDS could not create a writer on " + dds_topic);
  context_.addEndpoint(node_ns_, node_name_, gid(), true);
}

WriterHandle::~WriterHandle() {
  context_.removeEndpoint(node_ns_, node_name_, gid());
  writer_->set_listener(nullptr);
  context_.publisher().delete_datawriter(writer_);
}

ReaderHandle::ReaderHandle(Context& context, const std::string& node_ns,
                           const std::string& node_name, const std::string& dds_topic,
                           dds::TypeSupport type, const std::string& ros_type, const Qos& qos,
                           dds::DataReaderListener* listener)
    : context_(context), node_ns_(node_ns), node_name_(node_name), topic_name_(dds_topic) {
  dds::Topic& topic = context.topic(dds_topic, type);
  dds::DataReaderQos reader_qos = context.subscriber().get_default_datareader_qos();
  applyQos(qos, hashFor(ros_type), context.sharedMemory(), reader_qos);
  reader_ = context.subscriber().create_datareader(&topic, reader_qos, listener,
                                                   dds::StatusMask::data_available()
                                                       << dds::StatusMask::subscription_matched());
  if (reader_ == nullptr)
    throw std::runtime_error("Fast DDS could not create a reader on " + dds_topic);
  context_.addEndpoint(node_ns_, node_name_, gid(), false);
}

ReaderHandle::~ReaderHandle() {
  context_.removeEndpoint(node_ns_, node_name_, gid());
  reader_->set_listener(nullptr);
  context_.subscriber().delete_datareader(reader_);
}

}  // namespace orchard_nav::ros
