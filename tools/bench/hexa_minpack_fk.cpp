#include "tools/bench/hexa_minpack_fk.hpp"

#include <cmath>

#include <Eigen/Geometry>
#include <unsupported/Eigen/NonLinearOptimization>

namespace motion::bench {
namespace {

using control::Mat3;
using control::Vec3;

Mat3 skew(const Vec3& v) {
  Mat3 s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

/// The six constraints in the functor form MINPACK's port expects, in x = (p, δ) with
/// R = exp(δ) R_warm, and their analytic Jacobian (hybrj rather than hybrd: a forward-difference
/// step relative to |xⱼ| degenerates where a coordinate passes through zero, as a path's do).
struct HexaResiduals {
  Vec3 joint_in_world(const Eigen::VectorXd& x, int i) const { return rotation(x) * kin->platform_joint(i); }
  Mat3 rotation(const Eigen::VectorXd& x) const {
    const Vec3 d = x.tail<3>();
    const double a = d.norm();
    return (a > 0.0 ? Eigen::AngleAxisd(a, d / a).toRotationMatrix() : Mat3::Identity()) * warm_rotation;
  }
  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& f) const {
    const Mat3 r = rotation(x);
    for (int i = 0; i < 6; ++i) f[i] = (x.head<3>() + r * kin->platform_joint(i) - elbows[i]).squaredNorm() - lf2;
    return 0;
  }
  /// ∂fᵢ/∂p = 2wᵢᵀ; ∂fᵢ/∂δ = 2(rᵢ × wᵢ)ᵀ J_l(δ), J_l the left Jacobian of SO(3)'s exponential.
  int df(const Eigen::VectorXd& x, Eigen::MatrixXd& jac) const {
    const Vec3 d = x.tail<3>();
    const double a = d.norm();
    const Mat3 k = skew(d);
    const Mat3 jl = a > 1e-8 ? Mat3(Mat3::Identity() + (1.0 - std::cos(a)) / (a * a) * k + (a - std::sin(a)) / (a * a * a) * k * k)
                             : Mat3(Mat3::Identity() + 0.5 * k);
    const Mat3 rot = rotation(x);
    for (int i = 0; i < 6; ++i) {
      const Vec3 r = rot * kin->platform_joint(i);
      const Vec3 w = x.head<3>() + r - elbows[i];
      jac.block<1, 3>(i, 0) = 2.0 * w.transpose();
      jac.block<1, 3>(i, 3) = 2.0 * r.cross(w).transpose() * jl;
    }
    return 0;
  }
  const control::HexaKinematics* kin = nullptr;
  Vec3 elbows[6];
  Mat3 warm_rotation = Mat3::Identity();
  double lf2 = 0.0;
};

}  // namespace

bool minpack_hexa_fk(const control::HexaKinematics& kin, const control::JointVector& q, control::TaskPose& pose) {
  HexaResiduals f;
  f.kin = &kin;
  f.lf2 = kin.geometry().forearm_m * kin.geometry().forearm_m;
  f.warm_rotation = pose.rotation;
  const double lu = kin.geometry().upper_arm_m;
  for (int i = 0; i < 6; ++i) {
    f.elbows[i] = kin.shoulder(i) + lu * (std::cos(q[i]) * kin.arm_direction(i) + Vec3(0.0, 0.0, std::sin(q[i])));
  }
  Eigen::HybridNonLinearSolver<HexaResiduals> solver(f);
  Eigen::VectorXd x(6);
  x << pose.position_m, Vec3::Zero();
  solver.parameters.xtol = 1e-13;
  solver.solve(x);
  Eigen::VectorXd residual(6);
  f(x, residual);
  if (!(residual.cwiseAbs().maxCoeff() <= 2.0 * kin.geometry().forearm_m * 1e-12)) return false;
  pose.position_m = x.head<3>();
  pose.rotation = f.rotation(x);
  return true;
}

}  // namespace motion::bench
