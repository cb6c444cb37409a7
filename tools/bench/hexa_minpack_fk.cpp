#include "tools/bench/hexa_minpack_fk.hpp"

#include <cmath>

#include <Eigen/Geometry>
#include <unsupported/Eigen/NonLinearOptimization>
#include <unsupported/Eigen/NumericalDiff>

namespace motion::bench {
namespace {

using control::Vec3;

/// The six constraints in the functor form MINPACK's port expects.
struct HexaResiduals {
  using Scalar = double;
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
  int inputs() const { return 6; }
  int values() const { return 6; }
  static Eigen::Matrix3d rotation(const Eigen::VectorXd& x) {
    const Vec3 rv = x.tail<3>();
    const double a = rv.norm();
    return a > 0.0 ? Eigen::AngleAxisd(a, rv / a).toRotationMatrix() : Eigen::Matrix3d::Identity();
  }
  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& f) const {
    const Eigen::Matrix3d r = rotation(x);
    for (int i = 0; i < 6; ++i) f[i] = (x.head<3>() + r * kin->platform_joint(i) - elbows[i]).squaredNorm() - lf2;
    return 0;
  }
  const control::HexaKinematics* kin = nullptr;
  Vec3 elbows[6];
  double lf2 = 0.0;
};

}  // namespace

bool minpack_hexa_fk(const control::HexaKinematics& kin, const control::JointVector& q, control::TaskPose& pose) {
  HexaResiduals f;
  f.kin = &kin;
  f.lf2 = kin.geometry().forearm_m * kin.geometry().forearm_m;
  const double lu = kin.geometry().upper_arm_m;
  for (int i = 0; i < 6; ++i) {
    f.elbows[i] = kin.shoulder(i) + lu * (std::cos(q[i]) * kin.arm_direction(i) + Vec3(0.0, 0.0, std::sin(q[i])));
  }
  Eigen::NumericalDiff<HexaResiduals> numeric(f);
  Eigen::HybridNonLinearSolver<Eigen::NumericalDiff<HexaResiduals>> solver(numeric);
  const Eigen::AngleAxisd start(pose.rotation);
  Eigen::VectorXd x(6);
  x << pose.position_m, start.angle() * start.axis();
  solver.parameters.xtol = 1e-13;
  solver.solveNumericalDiff(x);
  Eigen::VectorXd residual(6);
  f(x, residual);
  if (!(residual.cwiseAbs().maxCoeff() <= 2.0 * kin.geometry().forearm_m * 1e-12)) return false;
  pose.position_m = x.head<3>();
  pose.rotation = HexaResiduals::rotation(x);
  return true;
}

}  // namespace motion::bench
