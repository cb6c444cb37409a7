#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace motion::config {

/// The words of the configuration that choose an implementation, as enums: the loader turns
/// each word into its value once, and nothing past config/ compares strings to decide what to
/// build. A new kind is one enumerator here, one word in its table below, and one case in the
/// switch of the daemon's factory for it (the compiler names every switch that misses it).

enum class ClockKind : std::uint8_t {
  kReal,  ///< CLOCK_MONOTONIC deadlines
  kSim,   ///< simulated time, as fast as the CPU allows
};

enum class BackendKind : std::uint8_t {
  kSim,      ///< a simulated plant behind simulated CiA 402 drives
  kCanOpen,  ///< CiA 402 drives over SocketCAN
  kEthercat, ///< CiA 402 drives over EtherCAT (CoE) on a raw Ethernet interface
};

enum class PlantKind : std::uint8_t {
  kRigid2Link,     ///< the closed-form 2-link arm
  kFlexible2Link,  ///< the 2-link arm with elastic joints
  kChain,          ///< any serial chain from a URDF or YAML robot file
  kDelta3,         ///< the delta-3 parallel robot from a `kind: delta3` robot file
  /// The compliant-sensor cell's 3-axis gantry: position-controlled drives (the cell's standard
  /// servo), a 6-D compliant mount carrying the tool, the sensor's displacement in the image.
  kCompliantGantry,
};

enum class LawKind : std::uint8_t {
  kPid,          ///< independent-joint PID with anti-windup
  kCtc,          ///< computed torque
  kRobustCtc,    ///< robust computed torque (Slotine–Li reference)
  kAdaptiveCtc,  ///< adaptive computed torque (Slotine–Li)
  kImpedance,    ///< Cartesian impedance of the tool (task-space inverse dynamics)
  kCompliantForce,  ///< force via pose through a compliant sensor, with the learned feedforward (a position law)
};

/// Where the impedance law's external wrench comes from.
enum class WrenchSourceKind : std::uint8_t {
  kSensor,  ///< the bus's force/torque sensor: apparent inertia M_d, force targets possible
  kNone,    ///< no sensor: the arm's own task inertia, passive form
};

/// CiA 402 cyclic synchronous modes (6060h).
enum class DriveMode : std::uint8_t {
  kCsp,  ///< position: the drive closes the loop on the target position
  kCsv,  ///< velocity: the drive closes the loop on the target velocity
  kCst,  ///< torque: the control law's torque goes to the drive
};

enum class AntiWindupKind : std::uint8_t {
  kNone,
  kConditional,
  kBackCalculation,
};

/// The time law on a program circle's arc.
enum class CircleTimeLaw : std::uint8_t {
  kQuintic,    ///< rest to rest in `duration_s`
  kTrapezoid,  ///< rest to rest, `speed_m_s` and `acceleration_m_s2` on the arc
};

/// One enumerator and the word the configuration writes for it.
template <class E>
struct Choice {
  E value;
  std::string_view word;
};

inline constexpr std::array<Choice<ClockKind>, 2> kClockChoices{{{ClockKind::kReal, "real"}, {ClockKind::kSim, "sim"}}};
inline constexpr std::array<Choice<BackendKind>, 3> kBackendChoices{
    {{BackendKind::kSim, "sim"}, {BackendKind::kCanOpen, "canopen"}, {BackendKind::kEthercat, "ethercat"}}};
inline constexpr std::array<Choice<PlantKind>, 5> kPlantChoices{{{PlantKind::kRigid2Link, "rigid_2link"},
                                                                 {PlantKind::kFlexible2Link, "flexible_2link"},
                                                                 {PlantKind::kChain, "chain"},
                                                                 {PlantKind::kDelta3, "delta3"},
                                                                 {PlantKind::kCompliantGantry, "compliant_gantry"}}};
inline constexpr std::array<Choice<LawKind>, 6> kLawChoices{{{LawKind::kPid, "pid"},
                                                             {LawKind::kCtc, "ctc"},
                                                             {LawKind::kRobustCtc, "robust_ctc"},
                                                             {LawKind::kAdaptiveCtc, "adaptive_ctc"},
                                                             {LawKind::kImpedance, "impedance"},
                                                             {LawKind::kCompliantForce, "compliant_force"}}};
inline constexpr std::array<Choice<WrenchSourceKind>, 2> kWrenchSourceChoices{
    {{WrenchSourceKind::kSensor, "sensor"}, {WrenchSourceKind::kNone, "none"}}};
inline constexpr std::array<Choice<DriveMode>, 3> kDriveModeChoices{
    {{DriveMode::kCsp, "csp"}, {DriveMode::kCsv, "csv"}, {DriveMode::kCst, "cst"}}};
inline constexpr std::array<Choice<AntiWindupKind>, 3> kAntiWindupChoices{{{AntiWindupKind::kNone, "none"},
                                                                           {AntiWindupKind::kConditional, "conditional"},
                                                                           {AntiWindupKind::kBackCalculation,
                                                                            "back_calculation"}}};

inline constexpr std::array<Choice<CircleTimeLaw>, 2> kCircleTimeLawChoices{
    {{CircleTimeLaw::kQuintic, "quintic"}, {CircleTimeLaw::kTrapezoid, "trapezoid"}}};

constexpr std::span<const Choice<ClockKind>> choices_of(ClockKind) { return kClockChoices; }
constexpr std::span<const Choice<BackendKind>> choices_of(BackendKind) { return kBackendChoices; }
constexpr std::span<const Choice<PlantKind>> choices_of(PlantKind) { return kPlantChoices; }
constexpr std::span<const Choice<LawKind>> choices_of(LawKind) { return kLawChoices; }
constexpr std::span<const Choice<WrenchSourceKind>> choices_of(WrenchSourceKind) { return kWrenchSourceChoices; }
constexpr std::span<const Choice<DriveMode>> choices_of(DriveMode) { return kDriveModeChoices; }
constexpr std::span<const Choice<AntiWindupKind>> choices_of(AntiWindupKind) { return kAntiWindupChoices; }
constexpr std::span<const Choice<CircleTimeLaw>> choices_of(CircleTimeLaw) { return kCircleTimeLawChoices; }

/// The configuration's word for `value` ("csp", "robust_ctc"), for logs and messages.
template <class E>
constexpr std::string_view word_of(E value) {
  for (const auto& c : choices_of(E{})) {
    if (c.value == value) return c.word;
  }
  return "?";
}

/// The value a word stands for; nullopt for a word that is not one of E's.
template <class E>
constexpr std::optional<E> parse_word(std::string_view word) {
  for (const auto& c : choices_of(E{})) {
    if (c.word == word) return c.value;
  }
  return std::nullopt;
}

/// Every word of E, in table order (the loader's "must be one of" list).
template <class E>
std::vector<std::string> words_of() {
  std::vector<std::string> out;
  for (const auto& c : choices_of(E{})) out.emplace_back(c.word);
  return out;
}

/// Whether the plant's machine is described by the bus's `robot:` file.
constexpr bool plant_has_robot(PlantKind plant) { return plant == PlantKind::kChain || plant == PlantKind::kDelta3; }

/// Joints of a simulated plant, so a bus on it lists as many axes; 0: the robot file decides.
constexpr std::size_t plant_joints(PlantKind plant) {
  switch (plant) {
    case PlantKind::kRigid2Link:
    case PlantKind::kFlexible2Link: return 2;
    case PlantKind::kDelta3:
    case PlantKind::kCompliantGantry: return 3;
    case PlantKind::kChain: return 0;
  }
  return 0;
}

}  // namespace motion::config
