// Zero heap use in every elastic law's update, the plant's step, the sensor model and the
// observer, proven with the allocation trap over many cycles of the real scenario.
#include <gtest/gtest.h>

#include "control/flexible/flexible_observer.hpp"
#include "control/flexible/flexible_plant.hpp"
#include "control/flexible/flexible_reference.hpp"
#include "control/flexible/flexible_scenario.hpp"
#include "tests/support/alloc_trap.hpp"

namespace motion::control {
namespace {

TEST(FlexibleAllocation, LawsPlantSensorsAndObserverNeverAllocateInTheCycle) {
  for (LawKind law_kind : kAllLaws) {
    ElasticArmParams p;
    p.k1 = p.k2 = 1000.0;
    FlexibleTwoLinkPlant plant(p);
    const ElasticArm& arm = plant.model();
    auto law = make_law(law_kind, arm, 1e-3, 200.0);
    SensorModel sensors(SensorSpec{});
    FlexibleObserver observer(arm, sensors_for(law_kind), 1e-3, 500.0);
    JointVector q0 = JointVector::Zero(2), q1(2);
    q1 << 6.283185307179586, -3.141592653589793;
    QuinticTrajectory traj;
    traj.plan(q0, q1, 5.0);
    plant.reset_link(Vec2::Zero(), Vec2::Zero());
    observer.reset(plant.link_position(), plant.link_velocity(), plant.motor_position(), plant.motor_velocity());
    FlexibleReference ref;
    FlexibleState x;
    Vec2 tau = Vec2::Zero();
    JointVector tj(2);
    std::uint64_t count = 0;
    {
      test::AllocTrapScope trap;
      for (int k = 0; k < 5000; ++k) {
        sample_flexible_reference(traj, 1e-3 * k, ref);
        const SensorReadings r = sensors.sample(plant.motor_position(), plant.link_position(), plant.elastic_torque());
        observer.correct(r, x);
        law->update(ref, x, tau);
        tj[0] = tau[0];
        tj[1] = tau[1];
        plant.step(1e-3, tj);
        observer.predict(tau);
      }
      count = test::alloc_trap_count();
    }
    EXPECT_EQ(count, 0u) << law_name(law_kind);
  }
}

}  // namespace
}  // namespace motion::control
