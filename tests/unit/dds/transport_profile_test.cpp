#include <gtest/gtest.h>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include "dds/participant.hpp"

namespace motion::dds {
namespace {

using eprosima::fastrtps::rtps::IPLocator;

TEST(TransportProfile, DefaultIsShmPlusLoopbackUdpWithoutMulticast) {
  ParticipantConfig config;
  auto qos = make_participant_qos(config);
  EXPECT_FALSE(qos.transport().use_builtin_transports);
  ASSERT_EQ(qos.transport().user_transports.size(), 2u);
  EXPECT_NE(dynamic_cast<eprosima::fastdds::rtps::SharedMemTransportDescriptor*>(qos.transport().user_transports[0].get()), nullptr);
  auto* udp = dynamic_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor*>(qos.transport().user_transports[1].get());
  ASSERT_NE(udp, nullptr);
  EXPECT_EQ(udp->interfaceWhiteList, std::vector<std::string>{"127.0.0.1"});

  const auto& builtin = qos.wire_protocol().builtin;
  EXPECT_TRUE(builtin.metatrafficMulticastLocatorList.empty());
  EXPECT_TRUE(qos.wire_protocol().default_multicast_locator_list.empty());
  ASSERT_EQ(builtin.metatrafficUnicastLocatorList.size(), 1u);
  EXPECT_EQ(IPLocator::ip_to_string(*builtin.metatrafficUnicastLocatorList.begin()), "127.0.0.1");
  ASSERT_EQ(builtin.initialPeersList.size(), 1u);
  EXPECT_EQ(IPLocator::ip_to_string(*builtin.initialPeersList.begin()), "127.0.0.1");
  for (const auto& p : qos.properties().properties()) {
    EXPECT_NE(p.name().rfind("dds.sec.", 0), 0u) << "security is off unless asked for: " << p.name();
  }
}

TEST(TransportProfile, DeploymentInterfacesComeFromConfig) {
  ParticipantConfig config;
  config.transport.shared_memory = false;
  config.transport.udp_interfaces = {"127.0.0.1", "10.1.2.3"};
  config.transport.initial_peers = {"10.1.2.4"};
  auto qos = make_participant_qos(config);  // only built, never used to open sockets
  ASSERT_EQ(qos.transport().user_transports.size(), 1u);
  auto* udp = dynamic_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor*>(qos.transport().user_transports[0].get());
  ASSERT_NE(udp, nullptr);
  EXPECT_EQ(udp->interfaceWhiteList, config.transport.udp_interfaces);
  EXPECT_EQ(qos.wire_protocol().builtin.metatrafficUnicastLocatorList.size(), 2u);
  EXPECT_EQ(IPLocator::ip_to_string(*qos.wire_protocol().builtin.initialPeersList.begin()), "10.1.2.4");
}

TEST(TransportProfile, BadSettingsThrow) {
  ParticipantConfig config;
  config.transport.udp_interfaces.clear();
  EXPECT_THROW(make_participant_qos(config), std::invalid_argument);
  config = ParticipantConfig{};
  config.transport.initial_peers = {"localhost:7400"};
  EXPECT_THROW(make_participant_qos(config), std::invalid_argument);
  config = ParticipantConfig{};
  config.security = SecurityConfig::from_pki_dir("/nonexistent", "operator");
  EXPECT_THROW(make_participant_qos(config), std::invalid_argument);
}

TEST(TransportProfile, SecurityPropertiesNameTheBuiltinPlugins) {
  ParticipantConfig config;
  config.security.enabled = true;
  // Any readable files do for building the QoS; the plugins read them only at creation.
  config.security.ca_certificate = config.security.certificate = config.security.private_key =
      config.security.governance = config.security.permissions = "/proc/self/status";
  auto qos = make_participant_qos(config);
  auto find = [&](const std::string& name) -> std::string {
    for (const auto& p : qos.properties().properties()) {
      if (p.name() == name) return p.value();
    }
    return {};
  };
  EXPECT_EQ(find("dds.sec.auth.plugin"), "builtin.PKI-DH");
  EXPECT_EQ(find("dds.sec.access.plugin"), "builtin.Access-Permissions");
  EXPECT_EQ(find("dds.sec.crypto.plugin"), "builtin.AES-GCM-GMAC");
  EXPECT_EQ(find("dds.sec.auth.builtin.PKI-DH.identity_ca"), "file:///proc/self/status");
}

}  // namespace
}  // namespace motion::dds
