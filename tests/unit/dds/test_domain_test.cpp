// The test processes' DDS domain reservation: concurrent processes never share a domain.

#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "tests/support/dds_domain.hpp"

namespace {

TEST(ReservedDdsDomain, IsInRangeAndTheSameOnEveryCall) {
  const int d = motion::test::reserved_dds_domain();
  EXPECT_GE(d, motion::test::kFirstTestDomain);
  EXPECT_LE(d, motion::test::kLastTestDomain);
  EXPECT_EQ(motion::test::reserved_dds_domain(), d);
}

// Processes that each reserve while the others still hold theirs get different domains, even
// when their pids would have picked the same one.
TEST(ReservedDdsDomain, ConcurrentProcessesGetDistinctDomains) {
  constexpr int kChildren = 4;
  int report[2];
  int release[2];
  ASSERT_EQ(::pipe(report), 0);
  ASSERT_EQ(::pipe(release), 0);
  pid_t children[kChildren];
  for (pid_t& child : children) {
    child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      ::close(release[1]);  // else this child's own copy keeps the pipe open
      const int d = motion::test::reserve_dds_domain();  // not the parent's inherited lease
      (void)!::write(report[1], &d, sizeof d);
      char c;
      (void)!::read(release[0], &c, 1);  // hold the lease until the parent has seen all
      ::_exit(0);
    }
  }
  std::vector<int> seen;
  for (int i = 0; i < kChildren; ++i) {
    int d = 0;
    ASSERT_EQ(::read(report[0], &d, sizeof d), static_cast<ssize_t>(sizeof d));
    seen.push_back(d);
  }
  const int mine = motion::test::reserved_dds_domain();
  for (int d : seen) {  // each child's domain is leased: nobody else can take its lock now
    const std::string path = "/tmp/motiond-test-dds-domain-" + std::to_string(d) + ".lock";
    const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
    ASSERT_GE(fd, 0) << path;
    EXPECT_NE(::flock(fd, LOCK_EX | LOCK_NB), 0) << "domain " << d << " is not held";
    ::close(fd);
  }
  ::close(release[1]);  // every child's read returns 0: they exit and drop their leases
  for (pid_t child : children) {
    int status = 0;
    ::waitpid(child, &status, 0);
  }
  seen.push_back(mine);
  for (std::size_t i = 0; i < seen.size(); ++i) {
    for (std::size_t j = i + 1; j < seen.size(); ++j) EXPECT_NE(seen[i], seen[j]) << i << " and " << j;
  }
}

}  // namespace
