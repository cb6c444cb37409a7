// The flight recorder's RT side allocates nothing (the allocation trap counts every heap call).
#include <gtest/gtest.h>

#include "daemon/cycle/flight_recorder.hpp"
#include "tests/support/alloc_trap.hpp"

namespace motion::daemon {
namespace {

TEST(FlightRecorder, RecordingDoesNotAllocate) {
  FlightRecorder r(1, 1000);
  CycleSample s;
  s.axis_count = 2;
  test::arm_alloc_trap();
  for (int i = 0; i < 100000; ++i) r.record(s);
  EXPECT_EQ(test::disarm_alloc_trap(), 0u);
}

}  // namespace
}  // namespace motion::daemon
