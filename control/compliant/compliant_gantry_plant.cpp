#include "control/compliant/compliant_gantry_plant.hpp"

namespace motion::control {

namespace {

FlangeMotion flange_at(const Vec3& q, const Vec3& qd) noexcept {
  FlangeMotion f;
  f.position_m = q;
  f.velocity_m_s = qd;
  return f;
}

}  // namespace

CompliantGantryPlant::CompliantGantryPlant(const GantryParams& gantry, const CompliantMountParams& mount,
                                           const ContactPlane* contact)
    : gantry_(gantry), mount_(mount), contact_(contact) {
  validate(gantry);
  q_.setZero(3);
  qd_.setZero(3);
  reset(q_, qd_);
}

void CompliantGantryPlant::reset(const JointVector& q, const JointVector& qd) noexcept {
  q_ = q.head<3>();
  qd_ = qd.head<3>();
  tool_ = mount_.equilibrium(flange_at(q_.head<3>(), Vec3::Zero()), gravity());
  tool_.com_velocity_m_s = qd_.head<3>();
  tool_.angular_velocity_rad_s.setZero();
}

FlangeMotion CompliantGantryPlant::flange() const noexcept { return flange_at(q_.head<3>(), qd_.head<3>()); }

ContactForce CompliantGantryPlant::contact() const noexcept {
  if (contact_ == nullptr) return ContactForce{};
  return contact_->force(mount_.tcp_position(tool_), mount_.tcp_velocity(tool_));
}

Vec3 CompliantGantryPlant::virtual_tcp() const noexcept { return q_.head<3>() + mount_.params().tcp_m; }

Vec6 CompliantGantryPlant::displacement() const noexcept {
  Vec6 s;
  s.head<3>() = mount_.tcp_position(tool_) - virtual_tcp();
  s.tail<3>() = rotation_vector(tool_.orientation);  // the gantry's flange never rotates
  return s;
}

CompliantGantryPlant::Rate CompliantGantryPlant::rate(const State& s, const Vec3& force_n) const noexcept {
  Vec3 tcp_force = Vec3::Zero();
  if (contact_ != nullptr) {
    tcp_force = contact_->force(mount_.tcp_position(s.tool), mount_.tcp_velocity(s.tool)).force_n;
  }
  Rate r;
  r.tool = mount_.rate(flange_at(s.q, s.qd), s.tool, gravity(), tcp_force);
  r.qd = s.qd;
  r.qdd = gantry_acceleration(gantry_, s.qd, force_n, r.tool.flange_force_n);
  return r;
}

CompliantGantryPlant::State CompliantGantryPlant::advance(const State& s, const Rate& r, double h) noexcept {
  State out;
  out.q = s.q + h * r.qd;
  out.qd = s.qd + h * r.qdd;
  out.tool = advance_tool(s.tool, r.tool, h);
  return out;
}

void CompliantGantryPlant::step(double dt_s, const JointVector& force_n) noexcept {
  const Vec3 u = force_n.head<3>();
  const State s0{q_.head<3>(), qd_.head<3>(), tool_};
  const Rate k1 = rate(s0, u);
  const Rate k2 = rate(advance(s0, k1, 0.5 * dt_s), u);
  const Rate k3 = rate(advance(s0, k2, 0.5 * dt_s), u);
  const Rate k4 = rate(advance(s0, k3, dt_s), u);
  Rate sum;
  sum.qd = (k1.qd + 2.0 * k2.qd + 2.0 * k3.qd + k4.qd) / 6.0;
  sum.qdd = (k1.qdd + 2.0 * k2.qdd + 2.0 * k3.qdd + k4.qdd) / 6.0;
  sum.tool.com_velocity_m_s =
      (k1.tool.com_velocity_m_s + 2.0 * k2.tool.com_velocity_m_s + 2.0 * k3.tool.com_velocity_m_s + k4.tool.com_velocity_m_s) / 6.0;
  sum.tool.com_acceleration_m_s2 = (k1.tool.com_acceleration_m_s2 + 2.0 * k2.tool.com_acceleration_m_s2 +
                                    2.0 * k3.tool.com_acceleration_m_s2 + k4.tool.com_acceleration_m_s2) /
                                   6.0;
  sum.tool.angular_acceleration_rad_s2 = (k1.tool.angular_acceleration_rad_s2 + 2.0 * k2.tool.angular_acceleration_rad_s2 +
                                          2.0 * k3.tool.angular_acceleration_rad_s2 + k4.tool.angular_acceleration_rad_s2) /
                                         6.0;
  sum.tool.orientation_rate =
      (k1.tool.orientation_rate + 2.0 * k2.tool.orientation_rate + 2.0 * k3.tool.orientation_rate + k4.tool.orientation_rate) / 6.0;
  const State s1 = advance(s0, sum, dt_s);
  q_.head<3>() = s1.q;
  qd_.head<3>() = s1.qd;
  tool_ = s1.tool;
}

double CompliantGantryPlant::energy() noexcept {
  return gantry_energy(gantry_, q_.head<3>(), qd_.head<3>()) + mount_.energy(flange(), tool_, gravity());
}

}  // namespace motion::control
