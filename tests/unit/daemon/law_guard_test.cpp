// docs/faults.md row 11, controller side: a law that returns NaN never gets it to a drive; the group
// stops in the same cycle.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "daemon/axis_group.hpp"
#include "daemon/event_queue.hpp"
#include "drivers/cia402/drive_state.hpp"

namespace motion::daemon {
namespace {

class NanAfter final : public control::Controller {
 public:
  explicit NanAfter(int after) : after_(after) {}
  Eigen::Index dof() const noexcept override { return 1; }
  void reset(const control::JointState&) noexcept override {}
  control::LawStatus update(const control::JointReference&, const control::JointState&, double,
                            control::JointVector& tau) noexcept override {
    tau.resize(1);
    tau[0] = ++calls_ > after_ ? std::numeric_limits<double>::quiet_NaN() : 1.0;
    return control::LawStatus::kOk;  // a law that does not even notice
  }

 private:
  int after_;
  int calls_ = 0;
};

TEST(LawGuard, NanTorqueIsZeroedAndStopsTheGroupInTheSameCycle) {
  GroupParams p;
  p.name = "g";
  p.dof = 1;
  p.limits[0].torque_nm = 10.0;
  p.program.enabled = true;
  p.program.auto_enable = true;
  LawBundle law;
  law.law = std::make_unique<NanAfter>(20);
  AxisGroup g(p, std::move(law));
  drivers::AxisFeedback fb;
  drivers::AxisCommand cmd;
  g.bind(0, &fb, &cmd);
  EventQueue events;
  fb.statusword = 0x0027;  // Operation Enabled, as a drive that is already on
  fb.fresh = true;
  std::uint64_t nan_cycle = 0;
  for (std::uint64_t k = 0; k < 40; ++k) {
    rt::CycleTiming t;
    t.cycle = k;
    t.period_ns = rt::kNanosPerMilli;
    t.t_k = static_cast<rt::Nanos>(k) * t.period_ns;
    events.begin_cycle(k, t.t_k);
    g.cycle(t, false, events);
    ASSERT_TRUE(std::isfinite(cmd.target_torque_nm)) << k;
    ASSERT_TRUE(std::isfinite(cmd.target_position_rad)) << k;
    rt::Event e;
    while (events.pop(e)) {
      if (e.code == rt::EventCode::kNonFinite && nan_cycle == 0) {
        nan_cycle = e.cycle;
        EXPECT_EQ(cmd.target_torque_nm, 0.0);
        EXPECT_NE(g.state(), GroupState::kEnabled);
      }
    }
  }
  // Enabling takes one cycle (enabling → enabled on an already-on drive); the 21st law call is NaN.
  EXPECT_GT(nan_cycle, 0u);
  EXPECT_LE(nan_cycle, 21u);
}

}  // namespace
}  // namespace motion::daemon
