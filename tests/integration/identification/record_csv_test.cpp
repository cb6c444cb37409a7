// The recording format: what motionctl record writes, motion-ident fit reads: the drive's torque
// reading (<axis>_tau_meas) as the measured torque, NaN where a drive reports none.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "control/identification/identification_error.hpp"
#include "dds/telemetry_types.hpp"
#include "drivers/cia402/drive_state.hpp"
#include "tools/motion-ident/record_csv.hpp"
#include "tools/motionctl/recording.hpp"

namespace motion::ident_tool {
namespace {

std::string temp_file(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("motion_ident_" + std::to_string(::getpid()) + "_" + name)).string();
}

constexpr auto kEnabled = static_cast<std::uint8_t>(drivers::cia402::DriveState::kOperationEnabled);

TEST(RecordCsv, ReadsWhatMotionctlRecordWrites) {
  std::vector<dds::CycleTelemetry> cycles(5);
  for (std::size_t k = 0; k < cycles.size(); ++k) {
    cycles[k].cycle = 40 + k;
    cycles[k].t_k = static_cast<rt::Nanos>(k) * 2 * rt::kNanosPerMilli;
    cycles[k].axis_count = 2;
    for (std::size_t i = 0; i < 2; ++i) {
      cycles[k].axes[i].position_rad = 0.1 * static_cast<double>(k) + static_cast<double>(i);
      cycles[k].axes[i].torque_nm = -3.0 * static_cast<double>(k) + static_cast<double>(i);
      cycles[k].axes[i].reference_rad = 0.1 * static_cast<double>(k) - static_cast<double>(i);
      cycles[k].axes[i].torque_measured_nm = 7.0 * static_cast<double>(k) - static_cast<double>(i);
      cycles[k].axes[i].drive_state = k == 2 && i == 1 ? 3 : kEnabled;
    }
  }
  cycles[3].axes[0].torque_measured_nm = std::nan("");  // a drive with no reading in that cycle
  const std::string path = temp_file("motionctl.csv");
  motionctl::write_csv(path, {"a", "b"}, cycles);
  const ident::Recording r = read_recording_csv(path, {"a", "b"});
  std::filesystem::remove(path);
  ASSERT_EQ(r.rows(), 5);
  // The drive's reading, not the command, is the measured torque.
  EXPECT_EQ(r.torque_timing, ident::TorqueTiming::kMeasured);
  EXPECT_NEAR(r.period_s, 2e-3, 1e-12);
  for (Eigen::Index k = 0; k < 5; ++k) {
    EXPECT_EQ(r.cycle[static_cast<std::size_t>(k)], 40u + static_cast<std::uint64_t>(k));
    EXPECT_EQ(r.enabled[static_cast<std::size_t>(k)], k != 2);
    for (Eigen::Index i = 0; i < 2; ++i) {
      EXPECT_DOUBLE_EQ(r.position_rad(k, i), cycles[static_cast<std::size_t>(k)].axes[static_cast<std::size_t>(i)].position_rad);
      // The reference, the fit's instruments.
      EXPECT_DOUBLE_EQ(r.reference_rad(k, i), cycles[static_cast<std::size_t>(k)].axes[static_cast<std::size_t>(i)].reference_rad);
      const double measured = cycles[static_cast<std::size_t>(k)].axes[static_cast<std::size_t>(i)].torque_measured_nm;
      if (std::isnan(measured)) {
        EXPECT_TRUE(std::isnan(r.torque_nm(k, i)));
      } else {
        EXPECT_DOUBLE_EQ(r.torque_nm(k, i), measured);
      }
    }
  }
}

TEST(RecordCsv, PrefersTheDrivesTorqueReadingAndKeepsNans) {
  std::vector<RecordedCycle> cycles(4);
  for (std::size_t k = 0; k < cycles.size(); ++k) {
    cycles[k].cycle = k;
    cycles[k].t_k = static_cast<rt::Nanos>(k) * rt::kNanosPerMilli;
    cycles[k].q = {0.5, 1.5};
    cycles[k].tau = {1.0, 2.0};
    cycles[k].tau_measured = {10.0, 20.0};
    cycles[k].drive_state = {kEnabled, kEnabled};
  }
  cycles[2].q[1] = std::nan("");
  const std::string path = temp_file("ident.csv");
  write_recording_csv(path, {"a", "b"}, cycles);
  const ident::Recording r = read_recording_csv(path, {"a", "b"});
  EXPECT_EQ(r.torque_timing, ident::TorqueTiming::kMeasured);
  EXPECT_DOUBLE_EQ(r.torque_nm(0, 1), 20.0);
  EXPECT_TRUE(std::isnan(r.position_rad(2, 1)));
  // The robot's joints are not in the file: refused, and the file's axes named.
  try {
    read_recording_csv(path, {"a", "c"});
    FAIL();
  } catch (const ident::IdentificationError& e) {
    EXPECT_NE(std::string(e.what()).find("axes are [a, b]"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_recording_csv(path, {"a"}), ident::IdentificationError);
  std::filesystem::remove(path);
}

TEST(RecordCsv, NamesTheLineOfAMalformedNumber) {
  const std::string path = temp_file("bad.csv");
  {
    std::ofstream out(path);
    out << "cycle,t_s,a_q,a_qd,a_tau,a_ref,a_ferr,a_state\n0,0,1,0,0,0,0,4\n1,0.001,x1,0,0,0,0,4\n";
  }
  try {
    read_recording_csv(path, {"a"});
    FAIL();
  } catch (const ident::IdentificationError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":3: column 3: 'x1'"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace motion::ident_tool
