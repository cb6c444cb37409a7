#include "control/trajectory/cartesian_trajectory.hpp"

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace motion::control {
namespace {

// A joint step more than this many times the linear prediction J⁻¹Δx is a change of branch.
constexpr double kJumpFactor = 4.0;
constexpr double kJumpFloor_rad = 1e-6;
constexpr int kMaxCheckSamples = 1000000;

}  // namespace

std::string describe(const PathCheck& c) {
  if (c.status == KinematicsStatus::kOk) return "ok";
  char buf[256];
  const char* why = c.branch_jump ? "the joint solution changes branch (a singularity is crossed)" : to_string(c.status);
  std::snprintf(buf, sizeof buf, "%s at s = %.4f m, (x, y, z) = (%.4f, %.4f, %.4f) m", why, c.arc_m, c.position_m.x(),
                c.position_m.y(), c.position_m.z());
  return buf;
}

CartesianTrajectory::CartesianTrajectory(Kinematics& kinematics, const CartesianCurve& curve, const ArcTimeLaw& law,
                                         const Mat3& rotation)
    : kin_(kinematics), curve_(curve), law_(law), n_(kinematics.dof()), m_(kinematics.task_dim()),
      p_(std::min<Eigen::Index>(3, kinematics.task_dim())),
      lu_(static_cast<Eigen::Index>(kinematics.task_dim())), ldlt_(static_cast<Eigen::Index>(kinematics.task_dim())) {
  if (n_ < m_) throw std::invalid_argument("cartesian trajectory: the robot has fewer joints than task coordinates");
  if (std::abs(law.length() - curve.length_m()) > 1e-9 * std::fmax(1.0, curve.length_m())) {
    throw std::invalid_argument("cartesian trajectory: the time law's length is not the curve's");
  }
  if (!rotation.allFinite() || !(rotation.transpose() * rotation).isApprox(Mat3::Identity(), 1e-9) ||
      rotation.determinant() < 0.0) {
    throw std::invalid_argument("cartesian trajectory: the tool orientation is not a rotation");
  }
  pose_.rotation = rotation;
  last_q_.setZero(n_);
  q_.setZero(n_);
  step_.setZero(n_);
  j_.setZero(m_, n_);
  square_.setZero(m_, m_);
  xd_.setZero(m_);
  xdd_.setZero(m_);
  bias_.setZero(m_);
  dx_.setZero(m_);
}

bool CartesianTrajectory::solve_velocity(const TaskVector& rhs, JointVector& y) noexcept {
  if (n_ == m_) {
    square_ = j_;
    lu_.compute(square_);
    if (!(std::abs(lu_.determinant()) > 0.0)) return false;
    y = lu_.solve(rhs);
  } else {
    square_.noalias() = j_ * j_.transpose();
    ldlt_.compute(square_);
    if (ldlt_.info() != Eigen::Success || !(ldlt_.vectorD().minCoeff() > 0.0)) return false;
    dx_ = ldlt_.solve(rhs);
    y.noalias() = j_.transpose() * dx_;
  }
  return y.allFinite();
}

PathCheck CartesianTrajectory::check(const JointVector& seed, double max_step_m) noexcept {
  accepted_ = false;
  PathCheck out;
  if (seed.size() == n_ && seed.allFinite()) last_q_ = seed;  // a refused path holds the robot where it is
  const double length = curve_.length_m();
  if (seed.size() != n_ || !seed.allFinite() || !std::isfinite(max_step_m) || max_step_m <= 0.0) {
    out.status = KinematicsStatus::kNonFinite;
    return out;
  }
  const int intervals = length > 0.0 ? static_cast<int>(std::fmin(kMaxCheckSamples, std::ceil(length / max_step_m))) : 0;
  JointVector previous = seed;
  Vec3 previous_x = Vec3::Zero();
  for (int k = 0; k <= intervals; ++k) {
    const double s = intervals > 0 ? length * k / intervals : 0.0;
    const CurvePoint point = curve_.at(s);
    pose_.position_m = point.position_m;
    out.arc_m = s;
    out.position_m = point.position_m;
    out.samples = k + 1;
    KinematicsStatus status = kin_.inverse(pose_, previous, q_);
    if (status == KinematicsStatus::kOk) {
      const SingularityMeasure m = kin_.singularity(q_);
      out.min_inverse_condition = std::fmin(out.min_inverse_condition, m.inverse_condition);
      if (m.singular) status = KinematicsStatus::kSingular;
    }
    if (status == KinematicsStatus::kOk && k > 0) {
      // Linear prediction of the joint step from the previous sample's Jacobian.
      if (kin_.jacobian(previous, j_) != KinematicsStatus::kOk) {
        status = KinematicsStatus::kSingular;
      } else {
        dx_.setZero(m_);
        dx_.head(p_) = (point.position_m - previous_x).head(p_);
        if (!solve_velocity(dx_, step_)) {
          status = KinematicsStatus::kSingular;
        } else {
          const double predicted = step_.lpNorm<Eigen::Infinity>();
          const double actual = (q_ - previous).lpNorm<Eigen::Infinity>();
          if (actual > kJumpFactor * predicted + kJumpFloor_rad) {
            status = KinematicsStatus::kSingular;
            out.branch_jump = true;
          }
        }
      }
    }
    if (status != KinematicsStatus::kOk) {
      out.status = status;
      return out;
    }
    previous = q_;
    previous_x = point.position_m;
  }
  out.arc_m = length;
  // The cycle starts its IK from the path's start, not from wherever the robot was.
  pose_.position_m = curve_.at(0.0).position_m;
  if (kin_.inverse(pose_, seed, last_q_) != KinematicsStatus::kOk) {
    out.status = KinematicsStatus::kUnreachable;
    return out;
  }
  accepted_ = true;
  return out;
}

KinematicsStatus CartesianTrajectory::accept_walked(const JointVector& seed) noexcept {
  accepted_ = false;
  if (seed.size() != n_ || !seed.allFinite()) return KinematicsStatus::kNonFinite;
  last_q_ = seed;
  pose_.position_m = curve_.at(0.0).position_m;
  const KinematicsStatus s = kin_.inverse(pose_, seed, last_q_);
  accepted_ = s == KinematicsStatus::kOk;
  return s;
}

void CartesianTrajectory::desired(double t_s, Vec3& p, Vec3& v, Vec3& a) const noexcept {
  const ArcSample s = law_.sample(t_s);
  const CurvePoint c = curve_.at(s.s_m);
  p = c.position_m;
  v = c.tangent * s.v_m_s;
  a = c.curvature_per_m * (s.v_m_s * s.v_m_s) + c.tangent * s.a_m_s2;
}

KinematicsStatus CartesianTrajectory::sample(double t_s, JointReference& out) noexcept {
  out.position = last_q_;
  out.velocity.setZero(n_);
  out.acceleration.setZero(n_);
  if (!accepted_) return KinematicsStatus::kUnreachable;
  if (!std::isfinite(t_s)) return KinematicsStatus::kNonFinite;
  Vec3 p, v, a;
  desired(t_s, p, v, a);
  pose_.position_m = p;
  KinematicsStatus s = kin_.inverse(pose_, last_q_, q_);
  if (s != KinematicsStatus::kOk) return s;
  s = kin_.jacobian(q_, j_);
  if (s != KinematicsStatus::kOk) return s;
  xd_.setZero(m_);
  xd_.head(p_) = v.head(p_);
  if (!solve_velocity(xd_, step_)) return KinematicsStatus::kSingular;
  s = kin_.jacobian_dot_times_qdot(q_, step_, bias_);
  if (s != KinematicsStatus::kOk) return s;
  xdd_.setZero(m_);
  xdd_.head(p_) = a.head(p_);
  xdd_ -= bias_;
  JointVector& qdd = out.acceleration;
  if (!solve_velocity(xdd_, qdd)) {
    out.acceleration.setZero(n_);
    return KinematicsStatus::kSingular;
  }
  out.position = q_;
  out.velocity = step_;
  last_q_ = q_;
  return KinematicsStatus::kOk;
}

}  // namespace motion::control
