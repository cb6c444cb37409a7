#pragma once
// The fixture of the vcan HIL scenarios: candump on vcan0 for each scenario, motion-drive-sim
// nodes, fault injection by a second SDO client, and the scheduling priorities inside the VM.
#include <gtest/gtest.h>

#include <pthread.h>
#include <sched.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "drivers/canopen/canopen_bus.hpp"
#include "drivers/canopen/sdo_channel.hpp"
#include "drivers/canopen/socket_can_port.hpp"
#include "drivers/cia402/drive_state.hpp"
#include "tests/hil/hil_support.hpp"

namespace motion::hil {

using namespace std::chrono_literals;
using drivers::canopen::SocketCanPort;
using drivers::cia402::DriveState;

class Hil : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = test_dir(std::string(info->test_suite_name()) + "." + info->name());
    // Priorities inside the VM, which has one CPU: the master's loop 90, the drives 80 (they
    // answer within the cycle), candump 70 (it stamps in the kernel, so it may read late but must
    // not starve), this thread 60 (fault injection must get through while the others run).
    sched_param sp{};
    sp.sched_priority = 60;
    pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);  // best effort: root in the VM
    capture(kScenarioFrames);
  }
  // The frames the scenarios read back: NMT, SYNC and EMCY, axis 0's RPDO, SDO, heartbeats and
  // error frames. The kernel filters the rest (TPDOs, the other RPDOs) out of candump's socket:
  // inside user-mode Linux each system call costs tens of µs, and candump spends two per frame.
  static constexpr const char* kScenarioFrames = "000:7FF,080:780,201:7FF,580:780,600:780,700:780,#FFFFFFFF";
  // (Re)starts candump with `filters`; returns once its socket is bound.
  void capture(const std::string& filters) {
    if (candump_) candump_->kill(SIGTERM);
    candump_.reset();
    remove_candump_logs(dir_);
    candump_ = std::make_unique<Process>(std::vector<std::string>{
        "sh", "-c", "cd " + dir_ + " && exec chrt -f 70 candump -l vcan0," + filters});
    // candump creates its log file once its socket is bound: from then on nothing is missed.
    const auto deadline = std::chrono::steady_clock::now() + 5s;
    while (!has_candump_file(dir_) && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(5ms);
    ASSERT_TRUE(has_candump_file(dir_)) << "candump did not start";
    std::this_thread::sleep_for(20ms);
  }
  void TearDown() override {
    sims_.clear();
    std::this_thread::sleep_for(50ms);
    if (candump_) candump_->kill(SIGTERM);
  }
  void sim(const std::vector<int>& nodes, std::vector<std::string> extra = {}) {
    std::vector<std::string> argv = {"chrt", "-f", "80", bin_dir() + "/motion-drive-sim", "--interface", "vcan0"};
    for (const int n : nodes) {
      argv.push_back("--node-id");
      argv.push_back(std::to_string(n));
    }
    argv.insert(argv.end(), extra.begin(), extra.end());
    const bool silent = std::find(extra.begin(), extra.end(), "--silent") != extra.end();
    SocketCanPort watch("vcan0");
    sims_.push_back(std::make_unique<Process>(argv, dir_ + "/sim.log"));
    if (silent) {
      std::this_thread::sleep_for(300ms);
      return;
    }
    // Ready when every node's boot-up message is on the bus (process start is slow in the VM).
    std::set<int> missing(nodes.begin(), nodes.end());
    const rt::Nanos deadline = rt::monotonic_now() + 5 * rt::kNanosPerSecond;
    drivers::canopen::CanFrame f;
    while (!missing.empty() && rt::monotonic_now() < deadline) {
      watch.wait_readable(10 * rt::kNanosPerMilli);
      while (watch.receive(f)) {
        if (f.id > 0x700 && f.id <= 0x77F && f.len == 1 && f.data[0] == 0) missing.erase(static_cast<int>(f.id - 0x700));
      }
    }
    ASSERT_TRUE(missing.empty()) << "motion-drive-sim did not boot within 5 s";
  }
  static std::unique_ptr<drivers::canopen::CanOpenBus> bus(const drivers::canopen::CanOpenBusParams& p) {
    return std::make_unique<drivers::canopen::CanOpenBus>(p, std::make_unique<SocketCanPort>("vcan0", SocketCanPort::Options{true, true}));
  }
  // An SDO write from a second client on the bus: the fault injection.
  static void inject(int node, std::uint16_t index, std::uint32_t value, int bytes) {
    SocketCanPort side("vcan0");
    drivers::canopen::SdoChannel sdo(side, rt::kNanosPerSecond);  // a loaded VM answers late
    sdo.write(static_cast<std::uint8_t>(node), index, 0, value, bytes);
  }
  static std::uint32_t read(int node, std::uint16_t index, std::uint8_t sub = 0) {
    SocketCanPort side("vcan0");
    drivers::canopen::SdoChannel sdo(side, rt::kNanosPerSecond);  // a loaded VM answers late
    return sdo.read_u32(static_cast<std::uint8_t>(node), index, sub);
  }
  // Runs the master; once every axis has been enabled for `settle` cycles calls `at`, then runs
  // `tail` more cycles.
  static void run_with(TestMaster& m, std::uint64_t settle, std::uint64_t tail, const std::function<void()>& at) {
    m.run([&] {
      m.wait_enabled_for(settle);
      at();
      m.stop_after(tail);
    });
  }
  std::vector<DumpFrame> dump() {
    candump_->kill(SIGTERM);
    candump_.reset();
    return read_candump(dir_);
  }
  std::string dir_;
  std::unique_ptr<Process> candump_;
  std::vector<std::unique_ptr<Process>> sims_;
};

inline bool enabled(std::uint16_t sw) { return drivers::cia402::decode_state(sw) == DriveState::kOperationEnabled; }

}  // namespace motion::hil
