#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "drivers/canopen/sdo_server.hpp"
#include "drivers/cia402/drive_model.hpp"
#include "drivers/ethercat/pdo_layout.hpp"
#include "tools/motion-ecat-sim/sii_image.hpp"

namespace motion::ecatsim {

/// The application behind one simulated ESC: a CiA 402 servo drive (the shared drive model of
/// drivers/cia402) with its CoE object dictionary, the PDO mapping and assignment objects
/// (1600h/1A00h, 1C12h/1C13h), the sync manager parameters (1C32h/1C33h) and process data that
/// moves at SYNC0. The dictionary uses std::map: only mailbox traffic touches it, never a SYNC0.
class DriveApplication final : public drivers::canopen::ObjectAccess {
 public:
  DriveApplication(const SlaveIdentity& id, const drivers::cia402::DrivePlantParams& plant);

  std::uint32_t read(std::uint16_t index, std::uint8_t sub, std::vector<std::uint8_t>& out) override;
  std::uint32_t write(std::uint16_t index, std::uint8_t sub, const std::vector<std::uint8_t>& in) override;

  /// PRE-OP → SAFE-OP: compiles the assigned PDOs and checks them against the SyncManagers and the
  /// synchronisation the master set up. Returns 0 or the AL status code that refuses the state.
  std::uint16_t prepare_process_data(std::uint16_t sm2_length, std::uint16_t sm3_length, bool sync0_active,
                                     std::uint32_t sync0_cycle_ns);
  std::uint16_t rx_length() const noexcept { return rx_.length(); }
  std::uint16_t tx_length() const noexcept { return tx_.length(); }

  /// Power-up at `now`.
  void power_up(rt::Nanos now) noexcept;
  /// SYNC0 at `now`: the outputs (when in OP, else null) apply and the inputs are sampled. Allocation-free.
  void on_sync0(rt::Nanos now, const std::uint8_t* outputs, std::uint8_t* inputs) noexcept;
  /// Outputs go to their safe state (leaving OP): quick stop, or disable when not enabled.
  void outputs_lost() noexcept { drive_.quick_stop_or_disable(); }
  void raise_fault(std::uint16_t code) noexcept { drive_.raise_fault(code); }
  const drivers::cia402::DriveModel& drive() const noexcept { return drive_; }

 private:
  struct Entry {
    std::uint8_t bytes = 4;
    std::int64_t value = 0;
    bool writable = true;
    bool is_signed = false;
    std::vector<std::uint8_t> blob;  ///< strings and domains
  };
  static std::uint32_t key(std::uint16_t i, std::uint8_t s) { return (std::uint32_t{i} << 8) | s; }
  void define(std::uint16_t i, std::uint8_t s, std::uint8_t bytes, std::int64_t v, bool writable = true, bool is_signed = false);
  std::int64_t get(std::uint16_t i, std::uint8_t s) const;
  drivers::ethercat::PdoLayout layout_of(std::uint16_t map_index, bool rx, std::uint32_t& al_code) const;
  drivers::cia402::DriveObjects objects() const;

  std::map<std::uint32_t, Entry> od_;
  drivers::cia402::DriveModel drive_;
  drivers::ethercat::PdoLayout rx_, tx_;
  drivers::cia402::DriveObjects objects_{};
};

}  // namespace motion::ecatsim
