#include "control/identification/physical_consistency.hpp"

#include <Eigen/Eigenvalues>

namespace motion::ident {

Eigen::Matrix4d pseudo_inertia(const Eigen::VectorXd& pi, Eigen::Index link) {
  const double* p = pi.data() + link * kInertialPerLink;
  Eigen::Matrix3d io;
  io << p[4], p[5], p[6], p[5], p[7], p[8], p[6], p[8], p[9];
  Eigen::Matrix4d j;
  j.topLeftCorner<3, 3>() = 0.5 * io.trace() * Eigen::Matrix3d::Identity() - io;
  j.topRightCorner<3, 1>() = Eigen::Vector3d(p[1], p[2], p[3]);
  j.bottomLeftCorner<1, 3>() = Eigen::RowVector3d(p[1], p[2], p[3]);
  j(3, 3) = p[0];
  return j;
}

Eigen::Matrix<double, kInertialPerLink, 1> link_parameters(const Eigen::Matrix4d& j) {
  const Eigen::Matrix3d sigma = j.topLeftCorner<3, 3>();
  const Eigen::Matrix3d io = sigma.trace() * Eigen::Matrix3d::Identity() - sigma;
  Eigen::Matrix<double, kInertialPerLink, 1> p;
  p << j(3, 3), j(0, 3), j(1, 3), j(2, 3), io(0, 0), io(0, 1), io(0, 2), io(1, 1), io(1, 2), io(2, 2);
  return p;
}

bool physically_consistent(const ParameterLayout& layout, const Eigen::VectorXd& pi, double margin) {
  for (Eigen::Index i = 0; i < layout.dof(); ++i) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(pseudo_inertia(pi, i), Eigen::EigenvaluesOnly);
    const double low = eig.eigenvalues()[0], high = eig.eigenvalues()[3];
    if (!(low > margin * high) || !(high > 0.0)) return false;
    for (JointTerm t : {JointTerm::kCoulomb, JointTerm::kViscous, JointTerm::kStribeck, JointTerm::kArmature}) {
      const Eigen::Index k = layout.term(i, t);
      if (k >= 0 && !(pi[k] >= 0.0)) return false;
    }
  }
  return true;
}

}  // namespace motion::ident
