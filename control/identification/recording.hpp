#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace motion::ident {

/// Where a recorded torque sample sits in time relative to its row's position sample. With a
/// zero-order hold, the torque commanded in cycle k acts over [t_k, t_k+1] (it stands for
/// t_k + T/2), while a drive that reports the torque it applied since the last cycle stands for
/// t_k − T/2.
enum class TorqueTiming : std::uint8_t {
  kCommanded,  ///< +½ cycle
  kMeasured,   ///< −½ cycle
};

/// One recorded run of a group, a row per cycle (as `motionctl record` writes it).
struct Recording {
  std::vector<std::string> joints;
  std::vector<std::uint64_t> cycle;
  double period_s = 1e-3;
  Eigen::MatrixXd position_rad;  ///< rows × joints
  Eigen::MatrixXd torque_nm;     ///< rows × joints
  /// rows × joints, or empty: the reference position the group followed in each cycle. Free of
  /// the measurement's noise, it gives the fit its instruments (FitOptions::instruments).
  Eigen::MatrixXd reference_rad;
  std::vector<bool> enabled;     ///< every drive of the group in Operation Enabled
  TorqueTiming torque_timing = TorqueTiming::kMeasured;

  Eigen::Index rows() const noexcept { return position_rad.rows(); }
};

}  // namespace motion::ident
