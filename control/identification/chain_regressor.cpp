#include "control/identification/chain_regressor.hpp"

#include <cmath>

#include "control/models/kinematics.hpp"

namespace motion::ident {

using control::JointType;
using control::Mat3;
using control::skew;
using control::Vec3;

namespace {

/// L(v) with I v = L(v) [Ixx Ixy Ixz Iyy Iyz Izz]ᵀ for a symmetric I.
Eigen::Matrix<double, 3, 6> inertia_action(const Vec3& v) {
  Eigen::Matrix<double, 3, 6> l;
  l << v.x(), v.y(), v.z(), 0.0, 0.0, 0.0,  //
      0.0, v.x(), 0.0, v.y(), v.z(), 0.0,   //
      0.0, 0.0, v.x(), 0.0, v.y(), v.z();
  return l;
}

}  // namespace

ChainRegressor::ChainRegressor(const control::ChainModel& model, const ParameterLayout& layout)
    : model_(model), layout_(layout), data_(model_) {
  if (layout_.dof() != model_.dof()) throw std::invalid_argument("regressor: layout and chain differ in joints");
}

void ChainRegressor::compute(const control::JointVector& q, const control::JointVector& qd,
                             const control::JointVector& qdd, Eigen::Ref<Eigen::MatrixXd> y) {
  const Eigen::Index n = model_.dof();
  y.setZero();
  control::joint_transforms(model_, q, data_);

  // Forward: each link's ω, ω̇ and origin acceleration in its own frame, as in RNEA.
  Vec3 w_prev = Vec3::Zero();
  Vec3 wd_prev = Vec3::Zero();
  Vec3 a_prev = -model_.gravity();
  std::array<LinkBlock, kMaxJoints> block{};
  for (Eigen::Index i = 0; i < n; ++i) {
    const Mat3& r = data_.parent_r[i];
    const Vec3& p = data_.parent_p[i];
    const Vec3& z = model_.axis(i);
    Vec3 w = r.transpose() * w_prev;
    Vec3 wd = r.transpose() * wd_prev;
    Vec3 a = r.transpose() * (a_prev + wd_prev.cross(p) + w_prev.cross(w_prev.cross(p)));
    if (model_.type(i) == JointType::kRevolute) {
      wd += w.cross(z * qd[i]) + z * qdd[i];
      w += z * qd[i];
    } else {
      a += 2.0 * w.cross(z * qd[i]) + z * qdd[i];
    }
    const Mat3 wx = skew(w);
    LinkBlock& b = block[static_cast<std::size_t>(i)];
    b.setZero();
    b.block<3, 1>(0, 0) = a;                             // f ← m a
    b.block<3, 3>(0, 1) = skew(wd) + wx * wx;            // f ← (ω̇× + ω×ω×) h
    b.block<3, 3>(3, 1) = -skew(a);                      // n ← −a × h
    b.block<3, 6>(3, 4) = inertia_action(wd) + wx * inertia_action(w);  // n ← I ω̇ + ω × I ω
    w_prev = w;
    wd_prev = wd;
    a_prev = a;
  }

  // Backward: link i's wrench reaches every joint j ≤ i through the frames between them.
  for (Eigen::Index i = 0; i < n; ++i) {
    LinkBlock w = block[static_cast<std::size_t>(i)];
    for (Eigen::Index j = i; j >= 0; --j) {
      const Vec3& z = model_.axis(j);
      const auto rows = model_.type(j) == JointType::kRevolute ? w.bottomRows<3>() : w.topRows<3>();
      y.block(j, i * kInertialPerLink, 1, kInertialPerLink) = z.transpose() * rows;
      if (j == 0) break;
      const Mat3& r = data_.parent_r[j];
      const Eigen::Matrix<double, 3, kInertialPerLink> f = r * w.topRows<3>();
      w.bottomRows<3>() = r * w.bottomRows<3>() + skew(data_.parent_p[j]) * f;
      w.topRows<3>() = f;
    }
  }

  for (Eigen::Index j = 0; j < n; ++j) {
    const JointTerms& t = layout_.terms(j);
    const double v = qd[j];
    const double sign = std::tanh(v / t.smoothing_rad_s);
    const double ratio = v / t.stribeck_velocity_rad_s;
    const double column[kJointTermCount] = {sign, v, 1.0, std::exp(-ratio * ratio) * sign, qdd[j]};
    for (int k = 0; k < kJointTermCount; ++k) {
      const Eigen::Index c = layout_.term(j, static_cast<JointTerm>(k));
      if (c >= 0) y(j, c) = column[k];
    }
  }
}

}  // namespace motion::ident
