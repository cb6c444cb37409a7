#include "control/kinematics/serial_kinematics.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "control/kinematics/orientation_error.hpp"
#include "control/models/kinematics.hpp"

namespace motion::control {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("serial kinematics: " + what);
}

bool positive(double x) { return std::isfinite(x) && x > 0.0; }

constexpr double kTurn = 2.0 * std::numbers::pi;

}  // namespace

SerialKinematics::SerialKinematics(const ChainModel& model, const SerialKinematicsConfig& config)
    : model_(model), data_(model_), config_(config), eigen_(kMaxTaskDim) {
  const Eigen::Index n = model_.dof();
  require(config_.task_dim == 3 || config_.task_dim == 6,
          "task_dim must be 3 (position) or 6 (pose), got " + std::to_string(config_.task_dim));
  require(config_.tool.matrix().allFinite(), "the tool frame must be finite");
  require(config_.max_iterations > 0, "max_iterations must be > 0");
  require(positive(config_.position_tolerance_m), "position_tolerance_m must be > 0");
  require(positive(config_.orientation_tolerance_rad), "orientation_tolerance_rad must be > 0");
  require(positive(config_.max_step), "max_step must be > 0");
  require(positive(config_.min_damping), "min_damping must be > 0");
  require(positive(config_.characteristic_length_m), "characteristic_length_m must be > 0");
  require(positive(config_.singular_threshold) && config_.singular_threshold < 1.0,
          "singular_threshold must be in (0, 1)");
  if (config_.lower_limit.size() == 0 && config_.upper_limit.size() == 0) {
    config_.lower_limit = JointVector::Constant(n, -std::numeric_limits<double>::infinity());
    config_.upper_limit = JointVector::Constant(n, std::numeric_limits<double>::infinity());
  }
  require(config_.lower_limit.size() == n && config_.upper_limit.size() == n,
          "lower_limit and upper_limit need one entry per joint (" + std::to_string(n) + ")");
  for (Eigen::Index i = 0; i < n; ++i) {
    const double lo = config_.lower_limit[i], hi = config_.upper_limit[i];
    require(!std::isnan(lo) && !std::isnan(hi) && lo <= hi,
            "joint " + std::to_string(i) + " ('" + model_.spec(i).name + "'): lower limit " + std::to_string(lo) +
                " must be <= upper limit " + std::to_string(hi));
  }

  // Reach bound: every link offset and prismatic stroke at full length, from joint 1's origin
  // (fixed when joint 1 turns) or from the base (when it slides).
  reach_m_ = config_.tool.translation().norm();
  for (Eigen::Index i = 0; i < n; ++i) {
    if (i > 0 || model_.type(0) == JointType::kPrismatic) reach_m_ += model_.origin_translation(i).norm();
    if (model_.type(i) == JointType::kPrismatic) {
      reach_m_ += std::fmax(std::abs(config_.lower_limit[i]), std::abs(config_.upper_limit[i]));
    }
  }

  const Eigen::Index m = config_.task_dim;
  j6_.setZero(6, n);
  j_.setZero(m, n);
  e_.setZero(m);
  y_.setZero(m);
  a_.setZero(m, m);
  q_.setZero(n);
  dq_.setZero(n);
  ldlt_.compute(TaskMatrix::Identity(m, m));
}

KinematicsStatus SerialKinematics::forward(const JointVector& q, TaskPose& pose) noexcept {
  if (!q.allFinite()) return KinematicsStatus::kNonFinite;
  forward_kinematics(model_, q, data_);
  const Eigen::Index last = model_.dof() - 1;
  pose.position_m = data_.world_p[last] + data_.world_r[last] * config_.tool.translation();
  pose.rotation = data_.world_r[last] * config_.tool.linear();
  return KinematicsStatus::kOk;
}

KinematicsStatus SerialKinematics::jacobian(const JointVector& q, TaskJacobian& j) noexcept {
  if (!q.allFinite()) return KinematicsStatus::kNonFinite;
  forward_kinematics(model_, q, data_);
  control::jacobian(model_, data_, config_.tool.translation(), j6_);
  j = j6_.topRows(config_.task_dim);
  return KinematicsStatus::kOk;
}

KinematicsStatus SerialKinematics::jacobian_dot_times_qdot(const JointVector& q, const JointVector& qd,
                                                           TaskVector& jdot_qd) noexcept {
  if (!q.allFinite() || !qd.allFinite()) return KinematicsStatus::kNonFinite;
  forward_kinematics(model_, q, data_);
  // Acceleration of each frame origin and angular acceleration at q̈ = 0, base frame: the
  // velocity-product terms of ẍ = J q̈ + J̇q̇.
  Vec3 omega = Vec3::Zero(), alpha = Vec3::Zero(), accel = Vec3::Zero(), origin = Vec3::Zero();
  for (Eigen::Index i = 0; i < model_.dof(); ++i) {
    const Vec3 r = data_.world_p[i] - origin;
    accel += alpha.cross(r) + omega.cross(omega.cross(r));
    // The joint axis is fixed in the parent frame, so it turns at the parent's rate.
    const Vec3 axis_rate = (data_.world_r[i] * model_.axis(i)) * qd[i];
    if (model_.type(i) == JointType::kRevolute) {
      alpha += omega.cross(axis_rate);
      omega += axis_rate;
    } else {
      accel += 2.0 * omega.cross(axis_rate);  // Coriolis of the sliding origin
    }
    origin = data_.world_p[i];
  }
  const Eigen::Index last = model_.dof() - 1;
  const Vec3 r = data_.world_r[last] * config_.tool.translation();
  accel += alpha.cross(r) + omega.cross(omega.cross(r));
  jdot_qd.resize(config_.task_dim);
  jdot_qd.head<3>() = accel;
  if (config_.task_dim == 6) jdot_qd.tail<3>() = alpha;
  return KinematicsStatus::kOk;
}

void SerialKinematics::task_error(const TaskPose& target) noexcept {
  TaskPose now;
  forward(q_, now);
  e_.head<3>() = target.position_m - now.position_m;
  // The base-frame rotation that carries the current tool frame onto the target.
  if (config_.task_dim == 6) e_.tail<3>() = orientation_error(target.rotation, now.rotation);
}

bool SerialKinematics::within_limits(const JointVector& q) const noexcept {
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    if (q[i] < config_.lower_limit[i] || q[i] > config_.upper_limit[i]) return false;
  }
  return true;
}

void SerialKinematics::wrap_into_limits(JointVector& q) const noexcept {
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    if (model_.type(i) != JointType::kRevolute) continue;
    const double lo = config_.lower_limit[i], hi = config_.upper_limit[i];
    if (q[i] > hi && std::isfinite(hi)) {
      const double shifted = q[i] - kTurn * std::ceil((q[i] - hi) / kTurn);
      if (shifted >= lo) q[i] = shifted;
    } else if (q[i] < lo && std::isfinite(lo)) {
      const double shifted = q[i] + kTurn * std::ceil((lo - q[i]) / kTurn);
      if (shifted <= hi) q[i] = shifted;
    }
  }
}

SerialKinematics::Search SerialKinematics::search(const TaskPose& target, bool clamp) noexcept {
  const Eigen::Index m = config_.task_dim;
  double best_error = std::numeric_limits<double>::infinity();
  int idle = 0;  // iterations in a row without progress
  for (int it = 0; it < config_.max_iterations; ++it) {
    task_error(target);  // also leaves the chain's frames at q_ for the Jacobian
    const double pos_err = e_.head<3>().norm();
    const double rot_err = m == 6 ? e_.tail<3>().norm() : 0.0;
    if (pos_err <= config_.position_tolerance_m && rot_err <= config_.orientation_tolerance_rad) {
      return Search::kConverged;
    }
    const double error = e_.squaredNorm();
    // A few steps in a row without relative progress worth a double: the search sits at a
    // minimum of the residual (a single step may overshoot and still recover).
    if (error < best_error * (1.0 - 1e-12)) {
      best_error = error;
      idle = 0;
    } else if (++idle >= 3) {
      return Search::kStalled;
    }
    control::jacobian(model_, data_, config_.tool.translation(), j6_);
    j_ = j6_.topRows(m);
    a_.noalias() = j_ * j_.transpose();
    a_.diagonal().array() += config_.min_damping + 0.5 * error;
    ldlt_.compute(a_);
    y_ = ldlt_.solve(e_);
    dq_.noalias() = j_.transpose() * y_;
    const double largest = dq_.cwiseAbs().maxCoeff();
    if (largest > config_.max_step) dq_ *= config_.max_step / largest;
    q_ += dq_;
    if (clamp) q_ = q_.cwiseMax(config_.lower_limit).cwiseMin(config_.upper_limit);
  }
  task_error(target);
  const bool done = e_.head<3>().norm() <= config_.position_tolerance_m &&
                    (m == 3 || e_.tail<3>().norm() <= config_.orientation_tolerance_rad);
  return done ? Search::kConverged : Search::kCapped;
}

KinematicsStatus SerialKinematics::inverse(const TaskPose& pose, const JointVector& seed, JointVector& q) noexcept {
  if (!pose.position_m.allFinite() || !pose.rotation.allFinite() || !seed.allFinite()) {
    return KinematicsStatus::kNonFinite;
  }
  const Vec3 centre = model_.type(0) == JointType::kRevolute ? model_.origin_translation(0) : Vec3::Zero();
  if ((pose.position_m - centre).norm() > reach_m_ + config_.position_tolerance_m) return KinematicsStatus::kUnreachable;

  q_ = seed.cwiseMax(config_.lower_limit).cwiseMin(config_.upper_limit);
  const Search limited = search(pose, true);
  if (limited == Search::kConverged) {
    q = q_;
    return KinematicsStatus::kOk;
  }
  // Without the limits: either a solution the limits exclude, or none near this seed at all.
  q_ = seed;
  const Search free = search(pose, false);
  if (free == Search::kConverged) {
    wrap_into_limits(q_);
    if (!within_limits(q_)) return KinematicsStatus::kOutsideLimits;
    q = q_;
    return KinematicsStatus::kOk;
  }
  if (free == Search::kStalled || limited == Search::kStalled) return KinematicsStatus::kUnreachable;
  return KinematicsStatus::kNoConvergence;
}

SingularityMeasure SerialKinematics::singularity(const JointVector& q) noexcept {
  SingularityMeasure out;
  out.singular = true;
  if (jacobian(q, j_) != KinematicsStatus::kOk) return out;
  if (config_.task_dim == 6) j_.bottomRows<3>() *= config_.characteristic_length_m;
  a_.noalias() = j_ * j_.transpose();
  eigen_.compute(a_, Eigen::EigenvaluesOnly);
  const double largest = eigen_.eigenvalues()[config_.task_dim - 1];
  const double smallest = std::fmax(0.0, eigen_.eigenvalues()[0]);
  out.inverse_condition = largest > 0.0 ? std::sqrt(smallest / largest) : 0.0;
  out.singular = !(out.inverse_condition >= config_.singular_threshold);
  return out;
}

}  // namespace motion::control
