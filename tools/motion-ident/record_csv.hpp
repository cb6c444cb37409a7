#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "control/identification/recording.hpp"
#include "drivers/process_image.hpp"
#include "rt/time.hpp"

namespace motion::ident_tool {

/// One cycle of one group as `motionctl record` keeps it, plus the drives' torque reading.
struct RecordedCycle {
  std::uint64_t cycle = 0;
  rt::Nanos t_k = 0;
  std::array<double, drivers::kMaxAxes> q{}, qd{}, tau{}, ref{}, ferr{}, tau_measured{};
  std::array<std::uint8_t, drivers::kMaxAxes> drive_state{};  ///< drivers::cia402::DriveState
};

/// Writes the columns of `motionctl record` (cycle,t_s, then per axis <a>_q,<a>_qd,<a>_tau,
/// <a>_ref,<a>_ferr,<a>_state) followed by one <a>_tau_meas column per axis, the drive's torque
/// reading. Throws std::runtime_error if the file cannot be written.
void write_recording_csv(const std::string& path, const std::vector<std::string>& axes,
                         const std::vector<RecordedCycle>& cycles);

/// Reads a recording of `motionctl record`'s format for the axes `axes` (column prefixes, in the
/// robot's joint order). Torque: the <a>_tau_meas columns where every axis has one (the drive's
/// reading, TorqueTiming::kMeasured), else <a>_tau (the command, kCommanded). A row is enabled
/// when every axis's <a>_state is Operation Enabled. Cells that read "nan" stay NaN (the fit
/// reports them by cycle). Throws ident::IdentificationError naming the file (and line) for a
/// missing column — listing the axes the file has — or a malformed number.
ident::Recording read_recording_csv(const std::string& path, const std::vector<std::string>& axes);

}  // namespace motion::ident_tool
