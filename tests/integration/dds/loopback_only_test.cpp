// The transport profile on the wire: the sockets Fast DDS opens for this domain are bound to
// 127.0.0.1 and none listens on the domain's multicast discovery port.

#include <fstream>
#include <set>
#include <sstream>

#include "dds_fixture.hpp"

namespace motion::dds::testing {
namespace {

struct UdpSocket {
  std::string local_address_hex;  // as in /proc/net/udp, e.g. 0100007F for 127.0.0.1
  int port = 0;
};

std::vector<UdpSocket> udp_sockets() {
  std::vector<UdpSocket> out;
  std::ifstream in("/proc/net/udp");
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    std::string slot, local;
    ss >> slot >> local;
    const auto colon = local.find(':');
    out.push_back(UdpSocket{local.substr(0, colon), std::stoi(local.substr(colon + 1), nullptr, 16)});
  }
  return out;
}

TEST_F(DdsTest, SocketsAreLoopbackOnlyAndThereIsNoMulticastListener) {
  start_daemon();
  MotionClient& c = start_client();
  ASSERT_TRUE(c.wait_for_daemon(kDiscoveryTimeout));
  // RTPS well-known ports (PB 7400, DG 250, PG 2, d0 0, d1 10, d2 1, d3 11).
  const int base = 7400 + 250 * domain_;
  const int multicast_meta = base + 0, multicast_user = base + 1;
  int unicast_seen = 0;
  for (const auto& s : udp_sockets()) {
    EXPECT_NE(s.port, multicast_meta) << "a multicast discovery listener exists";
    EXPECT_NE(s.port, multicast_user);
    const bool ours = s.port >= base + 10 && s.port < base + 250;
    if (!ours) continue;
    ++unicast_seen;
    EXPECT_EQ(s.local_address_hex, "0100007F") << "port " << s.port << " is not bound to 127.0.0.1";
  }
  EXPECT_GE(unicast_seen, 2);  // at least the two participants' metatraffic unicast ports
}

}  // namespace
}  // namespace motion::dds::testing
