// Distributed clocks: the delay and offset maths in closed form, the master's lock as a type-2
// loop (and what happens without it), and a drifting segment converging.
#include <gtest/gtest.h>

#include <cmath>

#include "drivers/ethercat/byte_order.hpp"
#include "drivers/ethercat/dc_delay.hpp"
#include "drivers/ethercat/dc_lock.hpp"
#include "drivers/ethercat/registers.hpp"
#include "tests/unit/ethercat/ethercat_rig.hpp"

namespace motion::drivers::ethercat {
namespace {

TEST(EthercatDc, LineDelaysFromLatchedPortTimes) {
  // Slave i sees the frame at t_i = i·h on the way out and at 2·t_last − t_i on the way back.
  const rt::Nanos h = 730;
  const std::size_t n = 5;
  std::vector<DcLatch> l(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t local0 = 0xFFFFF000u + static_cast<std::uint32_t>(i * 977);  // unrelated local clocks, some wrap
    const rt::Nanos out = static_cast<rt::Nanos>(i) * h, back = 2 * static_cast<rt::Nanos>(n - 1) * h - out;
    l[i].port_ns[0] = local0 + static_cast<std::uint32_t>(out);
    l[i].port_ns[1] = i + 1 < n ? local0 + static_cast<std::uint32_t>(back) : 0;
    l[i].processing_unit_ns = 5'000'000'000ull * (i + 1) + static_cast<std::uint64_t>(out);
  }
  const auto d = line_propagation_delays(l);
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(d[i], static_cast<rt::Nanos>(i) * h) << i;
  // Offsets make every slave's system time read the master's latch time plus its own delay.
  const rt::Nanos master = 123'456'789'000;
  const auto off = system_time_offsets(l, d, master);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(static_cast<rt::Nanos>(l[i].processing_unit_ns + off[i]), master + d[i]);
  }
}

TEST(EthercatDc, SystemTimeDifferenceRegisterSignConvention) {
  for (const std::int64_t v : {0LL, 1LL, -1LL, 1234567LL, -7654321LL}) {
    EXPECT_EQ(decode_system_time_difference(encode_system_time_difference(v)), v);
  }
  EXPECT_EQ(encode_system_time_difference(-5) & 0x80000000u, 0x80000000u) << "bit 31: local copy smaller";
}

// A reference clock running `drift` fast against CLOCK_MONOTONIC, sampled once per cycle.
struct LockRun {
  double final_error_ns = 0, max_late_error_ns = 0;
};
LockRun run_lock(double drift, bool steer, rt::Nanos period, int cycles) {
  rt::SteeredClock clock;
  DcMasterLock lock;
  lock.reset(0.0);
  LockRun out;
  for (int k = 1; k <= cycles; ++k) {
    const rt::Nanos mono = static_cast<rt::Nanos>(k) * period;
    const auto ref = static_cast<std::int64_t>(std::llround(static_cast<double>(mono) * (1.0 + drift)));
    const double e = lock.update(ref, clock.to_master(mono), mono, period, steer ? &clock : nullptr);
    out.final_error_ns = e;
    if (k > cycles / 2) out.max_late_error_ns = std::max(out.max_late_error_ns, std::abs(e));
  }
  return out;
}

TEST(EthercatDc, MasterLockRemovesAConstantDriftAndLosesWithoutSteering) {
  const rt::Nanos T = rt::kNanosPerMilli;
  for (const double drift : {100e-6, -100e-6, 37e-6}) {
    // ζ = 1: e(t) = (d/ωn)·ωn t·e^(−ωn t); at ωn = 2π·0.5 Hz after 8 s, ωn t = 25: far below 1 ns.
    const LockRun locked = run_lock(drift, true, T, 8000);
    EXPECT_LT(std::abs(locked.final_error_ns), 1.0) << drift;
    EXPECT_LT(locked.max_late_error_ns, 10.0) << drift;
    // The same clock, measured but not steered: the error grows as drift · t.
    const LockRun free = run_lock(drift, false, T, 8000);
    EXPECT_NEAR(free.final_error_ns, drift * 8e9, 2.0) << drift;
  }
}

TEST(EthercatDc, DriftingSlavesConvergeToTheReferenceAndTheMasterToo) {
  ecatsim::SegmentParams sp;
  sp.drift_ppm = {100.0, -100.0, 40.0};
  sp.hop_delay_ns = 850;
  test::Rig r(3, OperatingMode::kCyclicSyncPosition, sp);
  r.start();
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(r.bus->slave(i).dc_delay_ns, static_cast<rt::Nanos>(i) * sp.hop_delay_ns) << "ports latched with ±1 ns drift rounding";
  }
  EXPECT_NEAR(r.bus->diagnostics().initial_rate_ppm, 100.0, 1.0) << "the reference clock's rate, from the static compensation";
  ASSERT_GE(r.run_to_op(), 0);
  for (int k = 0; k < 4000; ++k) r.cycle();
  // Every slave's system time agrees with the reference at one instant, to the drift loop's residue.
  const rt::Nanos now = r.clock.now();
  const std::uint64_t ref = r.segment.slave(0).clock().system(now);
  for (std::size_t i = 1; i < 3; ++i) {
    const auto d = static_cast<std::int64_t>(r.segment.slave(i).clock().system(now) - ref);
    EXPECT_LT(std::abs(d), 50) << "slave " << i << " ns off the reference";
  }
  // SYNC0 of every slave at the same host instant, and the master's t_k on it.
  const rt::Nanos next = r.segment.slave(0).clock().mono_at_system(ref / r.params.period_ns * r.params.period_ns + r.params.period_ns);
  for (std::size_t i = 1; i < 3; ++i) {
    const rt::Nanos ni = r.segment.slave(i).clock().mono_at_system(ref / r.params.period_ns * r.params.period_ns + r.params.period_ns);
    EXPECT_LT(std::abs(ni - next), 50);
  }
  EXPECT_LT(r.bus->dc_lock().max_abs_error_ns(), 30'000.0);
  EXPECT_LT(std::abs(r.bus->dc_lock().last_error_ns()), 100.0) << "the memory port has no jitter: the lock settles exactly";
  EXPECT_NEAR(r.bus->diagnostics().rate_ppm, 100.0, 0.5) << "the master runs at the reference clock's rate";
}

}  // namespace
}  // namespace motion::drivers::ethercat
