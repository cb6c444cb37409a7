#include "tests/netns/veth_pair.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <stdexcept>

namespace motion::netns {
namespace {
constexpr const char* kPrefix = "mecat-";
std::atomic<int> g_counter{0};
}  // namespace

void sh(const std::string& command) {
  const std::string full = command + " 2>&1";
  std::FILE* p = ::popen(full.c_str(), "r");
  if (p == nullptr) throw std::runtime_error("cannot run: " + command);
  std::string out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, p) != nullptr) out += buf;
  const int rc = ::pclose(p);
  if (rc != 0) throw std::runtime_error("'" + command + "' failed: " + out);
}

VethPair::VethPair() {
  remove_stale();
  const std::string id = std::to_string(::getpid()) + "-" + std::to_string(g_counter++);
  master_ns_ = kPrefix + id + "-m";
  segment_ns_ = kPrefix + id + "-s";
  // Interface names are at most 15 characters.
  const std::string short_id = std::to_string(::getpid() % 100000) + std::to_string(g_counter.load() % 10);
  master_if_ = "ecm" + short_id;
  segment_if_ = "ecs" + short_id;
  try {
    sh("ip netns add " + master_ns_);
    sh("ip netns add " + segment_ns_);
    sh("ip link add " + master_if_ + " netns " + master_ns_ + " type veth peer name " + segment_if_ + " netns " + segment_ns_);
    for (const auto& [ns, itf] : {std::pair{master_ns_, master_if_}, std::pair{segment_ns_, segment_if_}}) {
      sh("ip netns exec " + ns + " sysctl -q -w net.ipv6.conf." + itf + ".disable_ipv6=1");
      sh("ip -n " + ns + " link set " + itf + " up");
    }
  } catch (...) {
    ::system(("ip netns del " + master_ns_ + " 2>/dev/null; ip netns del " + segment_ns_ + " 2>/dev/null").c_str());
    throw;
  }
}

VethPair::~VethPair() {
  // Deleting the namespaces removes the pair; a failure here leaves them to remove_stale().
  (void)::system(("ip netns del " + master_ns_ + " 2>/dev/null").c_str());
  (void)::system(("ip netns del " + segment_ns_ + " 2>/dev/null").c_str());
}

std::unique_ptr<drivers::ethercat::RawSocketPort> VethPair::open_master_port() const {
  const int self = ::open("/proc/self/ns/net", O_RDONLY | O_CLOEXEC);
  const int target = ::open(("/run/netns/" + master_ns_).c_str(), O_RDONLY | O_CLOEXEC);
  if (self < 0 || target < 0 || ::setns(target, CLONE_NEWNET) != 0) {
    if (self >= 0) ::close(self);
    if (target >= 0) ::close(target);
    throw std::runtime_error("cannot enter network namespace " + master_ns_);
  }
  std::unique_ptr<drivers::ethercat::RawSocketPort> port;
  std::string error;
  try {
    port = std::make_unique<drivers::ethercat::RawSocketPort>(master_if_);
  } catch (const std::exception& e) {
    error = e.what();
  }
  const bool back = ::setns(self, CLONE_NEWNET) == 0;
  ::close(self);
  ::close(target);
  if (!back) throw std::runtime_error("cannot return to the test's network namespace");
  if (!port) throw std::runtime_error(error);
  return port;
}

void VethPair::remove_stale() {
  DIR* d = ::opendir("/run/netns");
  if (d == nullptr) return;
  while (const dirent* e = ::readdir(d)) {
    const std::string name = e->d_name;
    if (name.rfind(kPrefix, 0) != 0) continue;
    const long pid = std::strtol(name.c_str() + 6, nullptr, 10);
    if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0) (void)::system(("ip netns del " + name + " 2>/dev/null").c_str());
  }
  ::closedir(d);
}

}  // namespace motion::netns
