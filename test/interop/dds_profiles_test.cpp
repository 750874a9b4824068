// docker/fastdds_*.xml are valid Fast DDS profiles with the transports and buffers docker/README.md
// promises, and orchard_nav's own participants do NOT take their transports from the default
// XML profile (src/ros/context.cpp builds them in code), as docker/README.md says.
//
// CTest runs every test in its own process with FASTRTPS_DEFAULT_PROFILES_FILE set to
// docker/fastdds_shm.xml (see CMakeLists.txt), so the factory's default profile is the SHM one.
#include <gtest/gtest.h>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <cstdlib>
#include <memory>
#include <string>

#include "child_process.hpp"
#include "orchard_nav/ros/context.hpp"

namespace orchard_nav {
namespace {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastdds::rtps;

constexpr std::uint32_t k16MB = 16u * 1024u * 1024u;

dds::DomainParticipantQos profileQos(const std::string& file, const std::string& profile) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  EXPECT_EQ(factory->load_XML_profiles_file(file), ReturnCode_t::RETCODE_OK) << file;
  dds::DomainParticipantQos qos;
  EXPECT_EQ(factory->get_participant_qos_from_profile(profile, qos), ReturnCode_t::RETCODE_OK)
      << profile << " in " << file;
  return qos;
}

template <typename Transport>
const rtps::UDPv4TransportDescriptor* asUdp(const Transport& transport) {
  return dynamic_cast<const rtps::UDPv4TransportDescriptor*>(transport.get());
}

template <typename Transport>
const rtps::SharedMemTransportDescriptor* asShm(const Transport& transport) {
  return dynamic_cast<const rtps::SharedMemTransportDescriptor*>(transport.get());
}

TEST(InteropDdsProfiles, UdpProfileIsUdpOnlyWith16MBBuffers) {
  const dds::DomainParticipantQos qos =
      profileQos(DOCKER_DIR "/fastdds_udp.xml", "orchard_nav_udp");
  EXPECT_FALSE(qos.transport().use_builtin_transports) << "built-in transports include SHM";
  ASSERT_EQ(qos.transport().user_transports.size(), 1u);
  const auto* udp = asUdp(qos.transport().user_transports[0]);
  ASSERT_NE(udp, nullptr) << "the only transport must be UDPv4";
  EXPECT_EQ(udp->sendBufferSize, k16MB);
  EXPECT_EQ(udp->receiveBufferSize, k16MB);
  EXPECT_EQ(qos.transport().send_socket_buffer_size, k16MB);
  EXPECT_EQ(qos.transport().listen_socket_buffer_size, k16MB);
}

TEST(InteropDdsProfiles, ShmProfileAddsSharedMemoryBeforeUdp) {
  const dds::DomainParticipantQos qos =
      profileQos(DOCKER_DIR "/fastdds_shm.xml", "orchard_nav_shm");
  EXPECT_FALSE(qos.transport().use_builtin_transports);
  ASSERT_EQ(qos.transport().user_transports.size(), 2u);
  const auto* shm = asShm(qos.transport().user_transports[0]);
  ASSERT_NE(shm, nullptr) << "the first transport must be SHM";
  EXPECT_EQ(shm->segment_size(), 32u * 1024u * 1024u);
  const auto* udp = asUdp(qos.transport().user_transports[1]);
  ASSERT_NE(udp, nullptr) << "the second transport must be UDPv4";
  EXPECT_EQ(udp->receiveBufferSize, k16MB);
}

// The claim docker/README.md makes: with FASTRTPS_DEFAULT_PROFILES_FILE pointing at the SHM
// profile, the factory's default participant QoS has SHM, yet our Context's participant has
// exactly the transport of src/ros/context.cpp (UDPv4 only, ContextOptions' buffer size).
TEST(InteropDdsProfiles, OurContextIgnoresTheDefaultXmlTransports) {
  ASSERT_NE(std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE"), nullptr);
  const std::uint32_t buffer = 4u * 1024u * 1024u;  // differs from both XML files
  ros::Context context(ros::ContextOptions{test::testDomainId(72), false, buffer});
  dds::DomainParticipant& participant = context.participant();

  const auto& factory_default =
      dds::DomainParticipantFactory::get_instance()->get_default_participant_qos();
  ASSERT_EQ(factory_default.transport().user_transports.size(), 2u)
      << "the SHM profile was not loaded as the default, so this test would prove nothing";
  EXPECT_NE(asShm(factory_default.transport().user_transports[0]), nullptr);

  const dds::DomainParticipantQos& ours = participant.get_qos();
  EXPECT_FALSE(ours.transport().use_builtin_transports);
  ASSERT_EQ(ours.transport().user_transports.size(), 1u);
  const auto* udp = asUdp(ours.transport().user_transports[0]);
  ASSERT_NE(udp, nullptr);
  EXPECT_EQ(udp->sendBufferSize, buffer);
  EXPECT_EQ(udp->receiveBufferSize, buffer);
}

}  // namespace
}  // namespace orchard_nav
