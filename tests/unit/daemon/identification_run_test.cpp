// motiond's identification run on its own, without the cycle or DDS: the excitation it sends,
// then samples made from the two-link arm's own inverse dynamics along that very series (an
// exact machine with viscous friction), fed as the supervisor feeds them. Checked: a run that
// ends written, with the NaN cycles named and kept out; a stop; a run too poorly excited.
#include "daemon/service/identification_run.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <thread>

#include "config/loader.hpp"
#include "control/io/urdf_loader.hpp"
#include "control/models/chain_dynamics.hpp"
#include "daemon/service/identification_setup.hpp"

namespace motion::daemon {
namespace {

using dds::IdentificationPhase;

constexpr double kPeriod = 1e-3;
constexpr double kViscous = 0.3;  // N m s, on both joints of the machine the samples come from

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("ident_run_" + std::to_string(::getpid()) + "_" + name)).string();
}

class Run : public ::testing::Test {
 protected:
  Run() : model_(control::load_urdf(MOTION_ROBOTS_DIR "/two_link.urdf")) {
    IdentificationRun::Setup s(model_);
    const Eigen::Index n = model_.dof();
    s.limits.position_min_rad = control::JointVector::Constant(n, -2.0);
    s.limits.position_max_rad = control::JointVector::Constant(n, 2.0);
    s.limits.velocity_rad_s = control::JointVector::Constant(n, 2.0);
    s.limits.acceleration_rad_s2 = control::JointVector::Constant(n, 8.0);
    s.move_limits.velocity = s.limits.velocity_rad_s;
    s.move_limits.acceleration = s.limits.acceleration_rad_s2;
    s.move_limits.jerk = control::JointVector::Constant(n, 80.0);
    s.cycle_period_s = kPeriod;
    s.send = [this](const GroupCommand& c) {
      std::lock_guard<std::mutex> lock(mutex_);
      sent_.push_back(c);
      return true;
    };
    run_ = std::make_unique<IdentificationRun>(std::move(s));
  }

  /// Waits for the excitation command; false if none comes.
  bool sent(GroupCommand& out) {
    for (int i = 0; i < 3000; ++i) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!sent_.empty()) {
          out = sent_.front();
          return true;
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }

  bool finished() {
    for (int i = 0; i < 3000; ++i) {
      if (run_->status().finished()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }

  CycleSample sample(MotionSource source) {
    CycleSample s;
    s.cycle = ++cycle_;
    s.state = GroupState::kEnabled;
    s.source = source;
    s.axis_count = static_cast<std::uint8_t>(model_.dof());
    for (std::size_t i = 0; i < s.axis_count; ++i) s.statusword[i] = 0x0027;  // Operation Enabled
    return s;
  }

  /// One cycle of the series at t: q at t_k, and the torque as a drive reports it, applied over
  /// the last cycle (standing for t_k − T/2). `held` keeps joint 1 (the elbow) at the start.
  CycleSample excitation_sample(const control::FourierSeries& series, double t, bool held = false) {
    CycleSample s = sample(MotionSource::kExcitation);
    control::JointReference now, before;
    series.sample(t, now);
    series.sample(t - 0.5 * kPeriod, before);
    control::JointReference start;
    series.sample(0.0, start);
    if (held) {
      now.position[1] = before.position[1] = start.position[1];
      now.velocity[1] = before.velocity[1] = before.acceleration[1] = 0.0;
    }
    control::JointVector tau(model_.dof());
    dynamics_.inverse_dynamics(before.position, before.velocity, before.acceleration, tau);
    for (Eigen::Index i = 0; i < model_.dof(); ++i) {
      s.position_rad[static_cast<std::size_t>(i)] = now.position[i];
      s.reference_rad[static_cast<std::size_t>(i)] = now.position[i];  // on its reference
      s.torque_measured_nm[static_cast<std::size_t>(i)] = tau[i] + kViscous * before.velocity[i];
    }
    return s;
  }

  control::ChainModel model_;
  control::ChainDynamics dynamics_{model_};
  std::mutex mutex_;
  std::vector<GroupCommand> sent_;
  std::unique_ptr<IdentificationRun> run_;
  std::uint64_t cycle_ = 100;
};

// What motiond can identify: a group whose model is a serial chain; the refusals name why.
TEST(IdentificationSetup, OnlyAGroupWithASerialChainModelCanBeIdentified) {
  const auto send = [](const GroupCommand&) { return true; };
  std::string why;
  const config::Config delta = config::load_file(MOTION_EXAMPLES_DIR "/delta_circle.yaml");
  EXPECT_EQ(make_identification(delta, delta.groups[0], send, why), nullptr);
  EXPECT_NE(why.find("is a delta-3"), std::string::npos) << why;
  why.clear();
  const config::Config two_link = config::load_embedded_default();  // the 2-link plant, no robot file
  EXPECT_EQ(make_identification(two_link, two_link.groups[0], send, why), nullptr);
  EXPECT_NE(why.find("has no robot model file"), std::string::npos) << why;
  why.clear();
  const config::Config ur5 = config::load_file(MOTION_EXAMPLES_DIR "/ur5_ctc.yaml");
  EXPECT_NE(make_identification(ur5, ur5.groups[0], send, why), nullptr) << why;
  EXPECT_TRUE(why.empty()) << why;
}

TEST(IdentificationSetup, TheOutputPathMustBeWritable) {
  EXPECT_NE(output_path_refusal("/nonexistent-dir/x.urdf").find("/nonexistent-dir does not exist"), std::string::npos);
  const std::string dir = std::filesystem::temp_directory_path().string();
  EXPECT_NE(output_path_refusal(dir).find("is a directory"), std::string::npos);
  EXPECT_EQ(output_path_refusal(temp_path("fine.urdf")), "");
}

TEST(IdentificationFill, WholePeriodsOfAtMostTenSecondsFillTheDuration) {
  int periods = 0;
  double period = 0.0;
  for (double d : {0.5, 6.0, 10.0, 10.5, 30.0, 31.0}) {
    IdentificationRun::fill(d, periods, period);
    EXPECT_NEAR(periods * period, d, 1e-12) << d;
    EXPECT_LE(period, IdentificationRun::kLongestPeriodS + 1e-12) << d;
    if (periods > 1) {
      EXPECT_GT(d / (periods - 1), IdentificationRun::kLongestPeriodS) << "not one period fewer: " << d;
    }
  }
}

TEST_F(Run, WritesTheModelAndNamesTheNanCyclesItLeftOut) {
  const std::string path = temp_path("two_link_id.urdf");
  ASSERT_TRUE(run_->start(7, 4.0, path));
  EXPECT_FALSE(run_->busy().empty());
  EXPECT_FALSE(run_->start(8, 4.0, path)) << "one run at a time";
  GroupCommand c;
  ASSERT_TRUE(sent(c));
  EXPECT_EQ(c.type, GroupCommand::Type::kExcitation);
  EXPECT_EQ(c.sequence, 7u);
  EXPECT_EQ(c.periods, 1u);
  EXPECT_NEAR(c.excitation.period_s, 4.0, 1e-12);
  for (int k = 0; k < 20; ++k) run_->on_sample(sample(MotionSource::kMove));  // the move to the start
  EXPECT_EQ(run_->status().phase, IdentificationPhase::kExciting);
  const auto cycles = static_cast<int>(std::lround(c.excitation.period_s / kPeriod));
  std::vector<std::uint64_t> nan_cycles;
  for (int k = 0; k < cycles; ++k) {
    CycleSample s = excitation_sample(c.excitation, k * kPeriod);
    if (k == 1500 || k == 1501 || k == 2900) {
      s.torque_measured_nm[1] = std::numeric_limits<double>::quiet_NaN();  // a drive with no reading
      nan_cycles.push_back(s.cycle);
    }
    run_->on_sample(s);
    if (k == cycles / 2) {
      EXPECT_NEAR(run_->status().progress, 0.5, 0.01);
    }
  }
  run_->on_sample(sample(MotionSource::kHold));  // the series has ended
  ASSERT_TRUE(finished());
  const dds::IdentificationStatus st = run_->status();
  ASSERT_EQ(st.phase, IdentificationPhase::kDone) << st.message;
  EXPECT_TRUE(std::filesystem::exists(path));
  for (std::uint64_t k : nan_cycles) EXPECT_NE(st.message.find(std::to_string(k)), std::string::npos) << st.message;
  EXPECT_NE(st.message.find("in 3 cycles"), std::string::npos) << st.message;
  ASSERT_EQ(st.r_squared.size(), 2u);
  for (double r2 : st.r_squared) EXPECT_GT(r2, 0.999);
  // The file is the machine the samples came from: its friction is the viscous term.
  const control::ChainModel id = control::load_urdf(path);
  for (Eigen::Index j = 0; j < id.dof(); ++j) EXPECT_NEAR(id.spec(j).friction.viscous_nm_s, kViscous, 0.01 * kViscous) << j;
  EXPECT_TRUE(run_->busy().empty());
  std::filesystem::remove(path);
}

TEST_F(Run, AStopWhileExcitingWritesNothingAndSaysWhy) {
  const std::string path = temp_path("stopped.urdf");
  ASSERT_TRUE(run_->start(9, 4.0, path));
  GroupCommand c;
  ASSERT_TRUE(sent(c));
  for (int k = 0; k < 1000; ++k) run_->on_sample(excitation_sample(c.excitation, k * kPeriod));
  CycleSample stop = sample(MotionSource::kStopRamp);
  stop.state = GroupState::kStopping;
  run_->on_sample(stop);
  ASSERT_TRUE(finished());
  const dds::IdentificationStatus st = run_->status();
  EXPECT_EQ(st.phase, IdentificationPhase::kFailed);
  EXPECT_NE(st.message.find("left enabled (stopping) in cycle " + std::to_string(stop.cycle)), std::string::npos) << st.message;
  EXPECT_FALSE(std::filesystem::exists(path));
  // The next run may start.
  EXPECT_TRUE(run_->start(10, 4.0, path));
}

TEST_F(Run, ARunTooPoorlyExcitedIsRefusedWithTheConditionNumber) {
  const std::string path = temp_path("poor.urdf");
  ASSERT_TRUE(run_->start(11, 4.0, path));
  GroupCommand c;
  ASSERT_TRUE(sent(c));
  const auto cycles = static_cast<int>(std::lround(c.excitation.period_s / kPeriod));
  for (int k = 0; k < cycles; ++k) run_->on_sample(excitation_sample(c.excitation, k * kPeriod, true));
  run_->on_sample(sample(MotionSource::kHold));
  ASSERT_TRUE(finished());
  const dds::IdentificationStatus st = run_->status();
  EXPECT_EQ(st.phase, IdentificationPhase::kFailed);
  EXPECT_NE(st.message.find("condition number"), std::string::npos) << st.message;
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace motion::daemon
