#pragma once

// One DDS domain per test process, reserved on this machine for as long as the process lives.
//
// ctest runs tests in parallel, each in a process of its own. A domain picked from the pid alone
// lets two processes whose pids agree modulo the range meet on one domain and command each
// other's daemon. Here each domain d has a lock file; the process that holds the exclusive
// flock on it owns d. The kernel drops the lock when the process exits, however it exits, so a
// crashed test never leaks its domain.

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <stdexcept>
#include <string>

namespace motion::test {

/// Domain ids map to UDP ports 7400 + 250·d (+ offsets); 1..232 fit below 65535.
inline constexpr int kFirstTestDomain = 1;
inline constexpr int kLastTestDomain = 232;

/// Reserves a domain no other process holds and keeps it until this process exits.
inline int reserve_dds_domain() {
  const int span = kLastTestDomain - kFirstTestDomain + 1;
  const int start = static_cast<int>(::getpid() % span);
  for (int i = 0; i < span; ++i) {
    const int d = kFirstTestDomain + (start + i) % span;
    const std::string path = "/tmp/motiond-test-dds-domain-" + std::to_string(d) + ".lock";
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return d;  // fd stays open: the lease
    ::close(fd);
  }
  throw std::runtime_error("every DDS test domain 1..232 is held by another process");
}

/// This process's DDS domain: reserved on the first call, the same id on every later one.
inline int reserved_dds_domain() {
  static const int domain = reserve_dds_domain();
  return domain;
}

}  // namespace motion::test
