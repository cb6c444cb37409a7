#include "control/compliant/compliant_chain_plant.hpp"

#include <stdexcept>

#include "control/models/kinematics.hpp"

namespace motion::control {

CompliantChainPlant::CompliantChainPlant(const ChainModel& model, const JointFriction& friction,
                                         const CompliantMountParams& mount, const Eigen::Isometry3d& mount_in_last_link,
                                         const ContactPlane* contact)
    : dyn_(model), kin_(model), friction_(friction), mount_(mount), mount_frame_(mount_in_last_link), contact_(contact) {
  if (!mount_in_last_link.matrix().allFinite()) throw std::invalid_argument("compliant chain: the mount frame must be finite");
  const Eigen::Index n = dyn_.dof();
  for (JointVector* v : {&q_, &qd_, &fric_, &net_, &stage_.q, &stage_.qd}) v->setZero(n);
  for (Rate* r : {&k1_, &k2_, &k3_, &k4_, &sum_}) {
    r->qd.setZero(n);
    r->qdd.setZero(n);
  }
  j_.setZero(6, n);
  reset(q_, qd_);
}

FlangeMotion CompliantChainPlant::flange_at(const JointVector& q, const JointVector& qd) noexcept {
  forward_kinematics(dyn_.model(), q, kin_);
  const Eigen::Isometry3d pose = tip_pose(dyn_.model(), kin_, mount_frame_);
  jacobian(dyn_.model(), kin_, mount_frame_.translation(), j_);
  FlangeMotion f;
  f.position_m = pose.translation();
  f.rotation = pose.linear();
  const Vec6 twist = j_ * qd;
  f.velocity_m_s = twist.head<3>();
  f.angular_velocity_rad_s = twist.tail<3>();
  return f;
}

void CompliantChainPlant::reset(const JointVector& q, const JointVector& qd, const ToolState& tool) noexcept {
  q_ = q;
  qd_ = qd;
  tool_ = tool;
}

void CompliantChainPlant::reset(const JointVector& q, const JointVector& qd) noexcept {
  FlangeMotion f = flange_at(q, qd);
  const Vec3 v = f.velocity_m_s, w = f.angular_velocity_rad_s;
  f.velocity_m_s.setZero();
  f.angular_velocity_rad_s.setZero();
  ToolState tool = mount_.equilibrium(f, gravity());
  tool.com_velocity_m_s = v + w.cross(tool.com_m - f.position_m);
  tool.angular_velocity_rad_s = w;
  reset(q, qd, tool);
}

FlangeMotion CompliantChainPlant::flange() noexcept { return flange_at(q_, qd_); }

ContactForce CompliantChainPlant::contact() const noexcept {
  if (contact_ == nullptr) return ContactForce{};
  return contact_->force(mount_.tcp_position(tool_), mount_.tcp_velocity(tool_));
}

Vec3 CompliantChainPlant::virtual_tcp() noexcept {
  const FlangeMotion f = flange_at(q_, qd_);
  return f.position_m + f.rotation * mount_.params().tcp_m;
}

Vec6 CompliantChainPlant::sensor_displacement() noexcept {
  const FlangeMotion f = flange_at(q_, qd_);
  Vec6 s;
  s.head<3>() = f.rotation.transpose() * (mount_.tcp_position(tool_) - (f.position_m + f.rotation * mount_.params().tcp_m));
  s.tail<3>() = mount_.deflection(f, tool_).tail<3>();
  return s;
}

JointVector CompliantChainPlant::holding_torque() noexcept {
  const FlangeMotion f = flange_at(q_, JointVector::Zero(q_.size()));
  const ToolRate t = mount_.rate(f, tool_, gravity(), Vec3::Zero());
  Vec6 wrench;
  wrench << t.flange_force_n, t.flange_torque_nm;
  JointVector g;
  dyn_.gravity(q_, g);
  g -= j_.transpose() * wrench;
  return g;
}

void CompliantChainPlant::rate(const State& s, const JointVector& tau, Rate& r) noexcept {
  const FlangeMotion f = flange_at(s.q, s.qd);
  Vec3 tcp_force = Vec3::Zero();
  if (contact_ != nullptr) tcp_force = contact_->force(mount_.tcp_position(s.tool), mount_.tcp_velocity(s.tool)).force_n;
  r.tool = mount_.rate(f, s.tool, gravity(), tcp_force);
  Vec6 wrench;
  wrench << r.tool.flange_force_n, r.tool.flange_torque_nm;
  friction_.torque(s.qd, fric_);
  net_ = tau - fric_;
  net_.noalias() += j_.transpose() * wrench;
  r.qd = s.qd;
  dyn_.forward_dynamics(s.q, s.qd, net_, r.qdd);
}

void CompliantChainPlant::advance(const State& s, const Rate& r, double h, State& out) noexcept {
  out.q = s.q + h * r.qd;
  out.qd = s.qd + h * r.qdd;
  out.tool = advance_tool(s.tool, r.tool, h);
}

void CompliantChainPlant::step(double dt_s, const JointVector& tau) noexcept {
  const State s0{q_, qd_, tool_};
  rate(s0, tau, k1_);
  advance(s0, k1_, 0.5 * dt_s, stage_);
  rate(stage_, tau, k2_);
  advance(s0, k2_, 0.5 * dt_s, stage_);
  rate(stage_, tau, k3_);
  advance(s0, k3_, dt_s, stage_);
  rate(stage_, tau, k4_);
  sum_.qd = (k1_.qd + 2.0 * k2_.qd + 2.0 * k3_.qd + k4_.qd) / 6.0;
  sum_.qdd = (k1_.qdd + 2.0 * k2_.qdd + 2.0 * k3_.qdd + k4_.qdd) / 6.0;
  auto mix = [](const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) -> Vec3 { return (a + 2.0 * b + 2.0 * c + d) / 6.0; };
  sum_.tool.com_velocity_m_s =
      mix(k1_.tool.com_velocity_m_s, k2_.tool.com_velocity_m_s, k3_.tool.com_velocity_m_s, k4_.tool.com_velocity_m_s);
  sum_.tool.com_acceleration_m_s2 = mix(k1_.tool.com_acceleration_m_s2, k2_.tool.com_acceleration_m_s2,
                                        k3_.tool.com_acceleration_m_s2, k4_.tool.com_acceleration_m_s2);
  sum_.tool.angular_acceleration_rad_s2 = mix(k1_.tool.angular_acceleration_rad_s2, k2_.tool.angular_acceleration_rad_s2,
                                              k3_.tool.angular_acceleration_rad_s2, k4_.tool.angular_acceleration_rad_s2);
  sum_.tool.orientation_rate = (k1_.tool.orientation_rate + 2.0 * k2_.tool.orientation_rate + 2.0 * k3_.tool.orientation_rate +
                                k4_.tool.orientation_rate) /
                               6.0;
  advance(s0, sum_, dt_s, stage_);
  q_ = stage_.q;
  qd_ = stage_.qd;
  tool_ = stage_.tool;
}

double CompliantChainPlant::energy() noexcept {
  const FlangeMotion f = flange_at(q_, qd_);
  return dyn_.energy(q_, qd_) + mount_.energy(f, tool_, gravity());
}

}  // namespace motion::control
