#include "control/compliant/compliant_mount.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

namespace motion::control {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("compliant mount: " + what);
}

bool positive(const Vec3& v) { return v.allFinite() && (v.array() > 0.0).all(); }
bool non_negative(const Vec3& v) { return v.allFinite() && (v.array() >= 0.0).all(); }

/// J_l(θ)⁻ᵀ for SO(3)'s left Jacobian: the spring torque conjugate to the relative angular
/// velocity is −J_l⁻ᵀ K_r θ (power τ·ω = −dU/dt). For small θ it is I + ½[θ]× + [θ]×²/12.
Mat3 left_jacobian_inverse_transpose(const Vec3& theta) noexcept {
  const double a = theta.norm();
  const Mat3 s = skew(theta);
  double c = 1.0 / 12.0 + a * a / 720.0;
  if (a > 1e-4) c = 1.0 / (a * a) - (1.0 + std::cos(a)) / (2.0 * a * std::sin(a));
  return Mat3::Identity() + 0.5 * s + c * s * s;
}

Mat3 rotation_matrix(const Vec3& theta) noexcept {
  const double a = theta.norm();
  return a > 0.0 ? Mat3(Eigen::AngleAxisd(a, theta / a)) : Mat3::Identity();
}

}  // namespace

ToolState advance_tool(const ToolState& s, const ToolRate& r, double h) noexcept {
  ToolState out;
  out.com_m = s.com_m + h * r.com_velocity_m_s;
  out.com_velocity_m_s = s.com_velocity_m_s + h * r.com_acceleration_m_s2;
  out.angular_velocity_rad_s = s.angular_velocity_rad_s + h * r.angular_acceleration_rad_s2;
  out.orientation.coeffs() = s.orientation.coeffs() + h * r.orientation_rate;
  out.orientation.normalize();
  return out;
}

Vec3 rotation_vector(const Eigen::Quaterniond& q) noexcept {
  Eigen::Quaterniond u = q;
  if (u.w() < 0.0) u.coeffs() = -u.coeffs();
  const Vec3 v = u.vec();
  const double n = v.norm();
  if (n < 1e-12) return 2.0 * v / u.w();
  return (2.0 * std::atan2(n, u.w()) / n) * v;
}

CompliantMount::CompliantMount(const CompliantMountParams& params) : params_(params) {
  require(positive(params.stiffness_n_m), "stiffness_n_m must be > 0 on every axis");
  require(non_negative(params.damping_n_s_m), "damping_n_s_m must be >= 0");
  require(positive(params.rotational_stiffness_nm_rad), "rotational_stiffness_nm_rad must be > 0 on every axis");
  require(non_negative(params.rotational_damping_nm_s_rad), "rotational_damping_nm_s_rad must be >= 0");
  require(std::isfinite(params.tool_mass_kg) && params.tool_mass_kg > 0.0, "tool_mass_kg must be > 0");
  require(params.com_m.allFinite() && params.tcp_m.allFinite(), "com_m and tcp_m must be finite");
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(params.inertia_kgm2);
  require(params.inertia_kgm2.allFinite() && (params.inertia_kgm2 - params.inertia_kgm2.transpose()).norm() < 1e-12 &&
              eig.eigenvalues().minCoeff() > 0.0,
          "inertia_kgm2 must be symmetric positive definite");
  inertia_inverse_ = params.inertia_kgm2.inverse();
}

Vec6 CompliantMount::deflection(const FlangeMotion& flange, const ToolState& tool) const noexcept {
  const Mat3 r = tool.orientation.toRotationMatrix();
  const Vec3 origin = tool.com_m - r * params_.com_m;
  Vec6 d;
  d.head<3>() = flange.rotation.transpose() * (origin - flange.position_m);
  d.tail<3>() = rotation_vector(Eigen::Quaterniond(flange.rotation.transpose() * r));
  return d;
}

Vec3 CompliantMount::tcp_position(const ToolState& tool) const noexcept {
  return tool.com_m + tool.orientation * (params_.tcp_m - params_.com_m);
}

Vec3 CompliantMount::tcp_velocity(const ToolState& tool) const noexcept {
  return tool.com_velocity_m_s + tool.angular_velocity_rad_s.cross(tool.orientation * (params_.tcp_m - params_.com_m));
}

ToolRate CompliantMount::rate(const FlangeMotion& flange, const ToolState& tool, const Vec3& gravity_m_s2,
                              const Vec3& tcp_force_n) const noexcept {
  const Mat3 r = tool.orientation.toRotationMatrix();
  const Mat3& rf = flange.rotation;
  const Vec3 rho = r * params_.com_m;  // CoM from the tool's compliance centre
  const Vec3 origin = tool.com_m - rho;
  const Vec3& w = tool.angular_velocity_rad_s;

  const Vec3 dp = rf.transpose() * (origin - flange.position_m);
  const Vec3 theta = rotation_vector(Eigen::Quaterniond(rf.transpose() * r));
  const Vec3 origin_velocity = tool.com_velocity_m_s - w.cross(rho);
  const Vec3 dp_rate =
      rf.transpose() * (origin_velocity - flange.velocity_m_s - flange.angular_velocity_rad_s.cross(origin - flange.position_m));
  const Vec3 w_rel = rf.transpose() * (w - flange.angular_velocity_rad_s);

  const Vec3 force = rf * (-(params_.stiffness_n_m.cwiseProduct(dp)) - params_.damping_n_s_m.cwiseProduct(dp_rate));
  const Vec3 torque = rf * (-(left_jacobian_inverse_transpose(theta) * params_.rotational_stiffness_nm_rad.cwiseProduct(theta)) -
                            params_.rotational_damping_nm_s_rad.cwiseProduct(w_rel));
  const Vec3 tcp_arm = r * (params_.tcp_m - params_.com_m);  // TCP from the CoM

  const double m = params_.tool_mass_kg;
  const Vec3 torque_at_com = torque + (-rho).cross(force) + tcp_arm.cross(tcp_force_n);
  const Mat3 inertia_world = r * params_.inertia_kgm2 * r.transpose();
  const Mat3 inertia_world_inverse = r * inertia_inverse_ * r.transpose();

  ToolRate out;
  out.com_velocity_m_s = tool.com_velocity_m_s;
  out.com_acceleration_m_s2 = (force + tcp_force_n) / m + gravity_m_s2;
  out.angular_acceleration_rad_s2 = inertia_world_inverse * (torque_at_com - w.cross(inertia_world * w));
  const Eigen::Quaterniond omega(0.0, w.x(), w.y(), w.z());
  out.orientation_rate = 0.5 * (omega * tool.orientation).coeffs();
  out.flange_force_n = -force;
  out.flange_torque_nm = -torque - (origin - flange.position_m).cross(force);
  return out;
}

ToolState CompliantMount::equilibrium(const FlangeMotion& flange, const Vec3& gravity_m_s2) const noexcept {
  const Mat3& rf = flange.rotation;
  const Vec3 weight = params_.tool_mass_kg * gravity_m_s2;
  // The springs carry the weight: K δp = R_fᵀ m g, and the tilt balances the weight's moment
  // about the compliance centre, J_l⁻ᵀ K_r θ = R_fᵀ (R r_c × m g).
  const Vec3 load_flange_axes = rf.transpose() * weight;
  Vec3 theta = Vec3::Zero();
  for (int it = 0; it < 60; ++it) {
    const Mat3 r = rf * rotation_matrix(theta);
    const Vec3 moment = rf.transpose() * (r * params_.com_m).cross(weight);
    const Vec3 next = (left_jacobian_inverse_transpose(theta) * params_.rotational_stiffness_nm_rad.asDiagonal())
                          .partialPivLu()
                          .solve(moment);
    const bool done = (next - theta).norm() < 1e-15;
    theta = next;
    if (done) break;
  }
  ToolState tool;
  const Mat3 r = rf * rotation_matrix(theta);
  tool.orientation = Eigen::Quaterniond(r).normalized();
  const Vec3 origin = flange.position_m + rf * load_flange_axes.cwiseQuotient(params_.stiffness_n_m);
  tool.com_m = origin + r * params_.com_m;
  return tool;
}

double CompliantMount::energy(const FlangeMotion& flange, const ToolState& tool, const Vec3& gravity_m_s2) const noexcept {
  const Vec6 d = deflection(flange, tool);
  const Mat3 r = tool.orientation.toRotationMatrix();
  const Vec3& w = tool.angular_velocity_rad_s;
  const double kinetic = 0.5 * params_.tool_mass_kg * tool.com_velocity_m_s.squaredNorm() +
                         0.5 * w.dot(r * params_.inertia_kgm2 * r.transpose() * w);
  const double springs = 0.5 * d.head<3>().dot(params_.stiffness_n_m.cwiseProduct(d.head<3>())) +
                         0.5 * d.tail<3>().dot(params_.rotational_stiffness_nm_rad.cwiseProduct(d.tail<3>()));
  return kinetic + springs - params_.tool_mass_kg * gravity_m_s2.dot(tool.com_m);
}

}  // namespace motion::control
