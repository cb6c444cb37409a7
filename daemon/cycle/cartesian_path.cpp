#include "daemon/cycle/cartesian_path.hpp"

#include <stdexcept>
#include <string>

namespace motion::daemon {
namespace {

control::Vec3 vec(const std::array<double, 3>& a) { return control::Vec3(a[0], a[1], a[2]); }

}  // namespace

void make_circle(const CircleParams& c, control::CartesianCurve& curve, control::ArcTimeLaw& law) {
  constexpr double kFullTurn_rad = 6.283185307179586;
  curve = control::CartesianCurve::circle(vec(c.centre_m), c.radius_m, vec(c.normal), vec(c.start_direction), kFullTurn_rad);
  const control::PlanStatus s = c.trapezoid ? law.plan_trapezoid(curve.length_m(), c.speed_m_s, c.acceleration_m_s2)
                                            : law.plan_quintic(curve.length_m(), c.duration_s);
  if (s != control::PlanStatus::kOk) throw std::invalid_argument("circle: its time law cannot be planned");
}

bool make_line(const control::Vec3& from_m, const control::Vec3& to_m, double duration_s, control::CartesianCurve& curve,
               control::ArcTimeLaw& law) noexcept {
  if (!from_m.allFinite() || !to_m.allFinite()) return false;  // the only inputs line() refuses
  const double length = (to_m - from_m).norm();
  control::ArcTimeLaw planned;
  if (planned.plan_quintic(length, duration_s) != control::PlanStatus::kOk) return false;
  curve = control::CartesianCurve::line(from_m, to_m);
  law = planned;
  return true;
}

CartesianPath::CartesianPath(control::Kinematics& kinematics) : kin_(kinematics) {}

void CartesianPath::prepare_circle(const CircleParams& circle, const control::JointVector& seed) {
  control::CartesianCurve curve = control::CartesianCurve::line(control::Vec3::Zero(), control::Vec3::Zero());
  control::ArcTimeLaw law;
  try {
    make_circle(circle, curve, law);
    circle_.emplace(kin_, curve, law);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("program circle: ") + e.what());
  }
  const control::PathCheck check = circle_->check(seed);
  if (check.status != control::KinematicsStatus::kOk) {
    circle_.reset();
    throw std::runtime_error("program circle refused: " + control::describe(check));
  }
}

void CartesianPath::start_circle() noexcept {
  if (circle_) active_ = &*circle_;
}

control::KinematicsStatus CartesianPath::start_line(const control::JointVector& from, const control::Vec3& target_m,
                                                    double duration_s) noexcept {
  // A robot with fewer joints than task coordinates has no line to follow (and the trajectory's
  // constructor would refuse it by throwing): refused here, as the command check refuses it.
  if (kin_.dof() < kin_.task_dim() || from.size() != kin_.dof()) return control::KinematicsStatus::kSingular;
  control::KinematicsStatus s = kin_.forward(from, pose_);
  if (s != control::KinematicsStatus::kOk) return s;
  control::CartesianCurve curve = control::CartesianCurve::line(pose_.position_m, pose_.position_m);
  control::ArcTimeLaw law;
  if (!make_line(pose_.position_m, target_m, duration_s, curve, law)) return control::KinematicsStatus::kNonFinite;
  line_.emplace(kin_, curve, law);  // a position task: the orientation is free
  s = line_->accept_walked(from);
  active_ = s == control::KinematicsStatus::kOk ? &*line_ : nullptr;
  return s;
}

control::KinematicsStatus CartesianPath::sample(double t_s, control::JointReference& out) noexcept {
  if (active_ == nullptr) return control::KinematicsStatus::kUnreachable;
  return active_->sample(t_s, out);
}

double CartesianPath::duration_s() const noexcept { return active_ != nullptr ? active_->duration_s() : 0.0; }

}  // namespace motion::daemon
