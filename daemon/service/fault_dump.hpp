#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "daemon/cycle/flight_recorder.hpp"
#include "rt/event.hpp"

namespace motion::daemon {

/// The state directory for dumps: `configured` if set, else the first entry of
/// $STATE_DIRECTORY (systemd's StateDirectory=), else /var/lib/motiond.
std::string resolve_state_directory(const std::string& configured);

/// Turns faults into flight-recorder dumps on the non-RT side. `on_fault` names the CSV file
/// at once (so the fault's log line can carry it); `poll` then freezes the recorder, copies,
/// releases and writes the file. Faults that arrive while a dump is pending share its file,
/// so a cascade (drive fault → group stop → following error) gives one dump. Not RT-safe.
class FaultDumper {
 public:
  /// `axis_names[g]` names group g's axes, for the CSV header.
  FaultDumper(FlightRecorder& recorder, std::string directory, std::vector<std::string> group_names,
              std::vector<std::vector<std::string>> axis_names);

  /// The file this fault will be dumped to.
  std::string on_fault(const rt::Event& fault);
  /// Advances a pending dump; returns the path of a file it finished writing, else "".
  std::string poll();

  /// After the loop has ended: writes a pending dump without waiting for the RT side.
  std::string flush_after_loop();

  std::uint64_t dumps_written() const noexcept { return written_; }
  std::uint64_t dumps_failed() const noexcept { return failed_; }
  const std::string& directory() const noexcept { return directory_; }

 private:
  bool write_csv(const std::string& path);

  FlightRecorder& recorder_;
  std::string directory_;
  std::vector<std::string> group_names_;
  std::vector<std::vector<std::string>> axis_names_;
  std::string pending_;
  std::uint64_t written_ = 0;
  std::uint64_t failed_ = 0;
};

}  // namespace motion::daemon
