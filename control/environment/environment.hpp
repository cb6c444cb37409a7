#pragma once

#include <cstddef>
#include <vector>

#include "control/environment/contact_plane.hpp"

namespace motion::control {

/// Most surfaces one environment holds (a table and a few walls).
inline constexpr std::size_t kMaxContactPlanes = 8;

/// What the environment does to the tool point at one instant.
struct EnvironmentContact {
  Vec3 force_n = Vec3::Zero();   ///< sum over the planes, on the tool point, base frame
  double penetration_m = 0.0;    ///< the deepest penetration, 0 in free space
  std::size_t planes_in_contact = 0;
  bool in_contact() const noexcept { return planes_in_contact > 0; }
};

/// The simulated surroundings of a tool: up to kMaxContactPlanes planes (control/environment/
/// contact_plane.hpp), each acting on the tool point independently; their forces add, so a
/// point in a corner feels both walls. An empty environment is free space. Planes are added at
/// set-up; afterwards every method is const, allocation-free and RT-safe.
class Environment {
 public:
  Environment() { planes_.reserve(kMaxContactPlanes); }

  /// Adds a surface. Throws std::invalid_argument for invalid parameters (ContactPlane's
  /// checks) or past kMaxContactPlanes. Set-up code.
  void add(const ContactPlaneParams& params);

  std::size_t size() const noexcept { return planes_.size(); }
  const ContactPlane& plane(std::size_t i) const noexcept { return planes_[i]; }

  /// Force of every plane on a point at `position_m` moving at `velocity_m_s`. RT-safe.
  EnvironmentContact contact(const Vec3& position_m, const Vec3& velocity_m_s) const noexcept;

  /// Elastic energy stored in the planes' springs, Σ ½ k d² (J), for energy balances. RT-safe.
  double stored_energy(const Vec3& position_m) const noexcept;

 private:
  std::vector<ContactPlane> planes_;
};

}  // namespace motion::control
