// The flight recorder: the last N cycles in order, the freeze handshake, allocation-free
// recording, consistency under a concurrent writer (run under TSan in CI), and the CSV dump.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <unistd.h>

#include "daemon/service/fault_dump.hpp"
#include "daemon/cycle/flight_recorder.hpp"

namespace motion::daemon {
namespace {

CycleSample sample(std::uint8_t group, std::uint64_t cycle) {
  CycleSample s;
  s.group = group;
  s.cycle = cycle;
  s.axis_count = 2;
  s.position_rad[0] = static_cast<double>(cycle);
  s.position_rad[1] = -static_cast<double>(cycle);
  return s;
}

TEST(FlightRecorder, KeepsTheLastNCyclesOldestFirst) {
  FlightRecorder r(2, 100);
  for (std::uint64_t c = 0; c < 250; ++c) {
    r.record(sample(0, c));
    if (c < 30) r.record(sample(1, c));
  }
  r.request_freeze();
  r.record(sample(0, 250));  // the RT side sees the request at its next record
  ASSERT_TRUE(r.frozen());
  const auto g0 = r.snapshot(0);
  ASSERT_EQ(g0.size(), 100u);
  for (std::size_t i = 0; i < g0.size(); ++i) EXPECT_EQ(g0[i].cycle, 150 + i);
  const auto g1 = r.snapshot(1);
  ASSERT_EQ(g1.size(), 30u);
  EXPECT_EQ(g1.front().cycle, 0u);
  EXPECT_EQ(r.skipped(), 1u);
  r.release();
  r.record(sample(0, 251));
  EXPECT_FALSE(r.frozen());
}

TEST(FlightRecorder, SnapshotsUnderAConcurrentWriterAreOrderedAndUntorn) {
  FlightRecorder r(1, 256);
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (std::uint64_t c = 0; !done.load(std::memory_order_relaxed); ++c) r.record(sample(0, c));
  });
  for (int round = 0; round < 50; ++round) {
    r.request_freeze();
    while (!r.frozen()) std::this_thread::yield();
    const auto snap = r.snapshot(0);
    // Oldest first; a gap only where samples arrived while frozen (the writer counts on).
    for (std::size_t i = 1; i < snap.size(); ++i) {
      ASSERT_GT(snap[i].cycle, snap[i - 1].cycle);
      ASSERT_EQ(snap[i].position_rad[0], static_cast<double>(snap[i].cycle));  // no torn sample
      ASSERT_EQ(snap[i].position_rad[1], -static_cast<double>(snap[i].cycle));
    }
    r.release();
  }
  done = true;
  writer.join();
}

TEST(FaultDumper, OneFileForACascadeNamedBeforeItIsWritten) {
  const auto dir = std::filesystem::temp_directory_path() / ("motiond_dump_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  FlightRecorder r(1, 50);
  for (std::uint64_t c = 0; c < 80; ++c) r.record(sample(0, c));
  FaultDumper d(r, dir.string(), {"arm"}, {{"shoulder", "elbow"}});
  rt::Event a;
  a.sequence = 7;
  a.cycle = 79;
  a.code = rt::EventCode::kDriveFault;
  rt::Event b = a;
  b.sequence = 8;
  b.code = rt::EventCode::kFollowingError;
  const std::string path = d.on_fault(a);
  EXPECT_EQ(d.on_fault(b), path);  // the cascade shares the dump
  EXPECT_NE(path.find("flight-7-cycle79-drive_fault.csv"), std::string::npos);
  EXPECT_EQ(d.poll(), "");  // the RT side has not frozen yet
  r.record(sample(0, 80));  // ... now it has
  EXPECT_EQ(d.poll(), path);
  EXPECT_FALSE(r.frozen());  // released after the copy
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("cycle,t_k_ns,", 0), 0u);
  std::size_t rows = 0;
  std::uint64_t first_cycle = 0;
  while (std::getline(in, line)) {
    if (rows == 0) first_cycle = std::stoull(line);
    ++rows;
  }
  EXPECT_EQ(rows, 100u);  // 50 cycles × 2 axes
  EXPECT_EQ(first_cycle, 30u);
  EXPECT_EQ(d.dumps_written(), 1u);
  std::filesystem::remove_all(dir);
}

TEST(FaultDumper, StateDirectoryFromConfigThenSystemdThenDefault) {
  EXPECT_EQ(resolve_state_directory("/x"), "/x");
  setenv("STATE_DIRECTORY", "/var/lib/motiond:/var/lib/other", 1);
  EXPECT_EQ(resolve_state_directory(""), "/var/lib/motiond");
  unsetenv("STATE_DIRECTORY");
  EXPECT_EQ(resolve_state_directory(""), "/var/lib/motiond");
}

}  // namespace
}  // namespace motion::daemon
