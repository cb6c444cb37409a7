#include "control/models/dh_frames.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "control/models/chain_model.hpp"
#include "control/models/model_error.hpp"

namespace motion::control {
namespace {

Mat3 rot_x(double c, double s) {
  Mat3 r;
  r << 1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c;
  return r;
}

Mat3 rot_z(double c, double s) {
  Mat3 r;
  r << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return r;
}

/// A unit vector perpendicular to the unit vector z: the coordinate axis least aligned with z,
/// made orthogonal to it.
Vec3 any_perpendicular(const Vec3& z) {
  Eigen::Index k = 0;
  z.cwiseAbs().minCoeff(&k);
  const Vec3 e = Vec3::Unit(k);
  return (e - e.dot(z) * z).normalized();
}

/// Frame i' in link i's frame: z along joint i's axis a (through the link origin), x along the
/// common normal towards the next joint's axis (through p along b), origin where that normal
/// meets axis a. Nearly parallel axes keep the link origin (the normal's foot runs off to
/// infinity there); the kernels carry the full origin offset, so that choice stays exact.
struct PrimedFrame {
  Mat3 rotation;
  double along_axis_m;
};

PrimedFrame frame_towards(const Vec3& a, const Vec3& p, const Vec3& b) {
  const Vec3 n = a.cross(b);
  const double sin_angle = n.norm();
  Vec3 x;
  double lambda = 0.0;
  if (sin_angle > 1e-12) {
    x = n / sin_angle;
    if (sin_angle > 1e-6) {
      const double ab = a.dot(b);
      lambda = (a.dot(p) - ab * b.dot(p)) / (sin_angle * sin_angle);
    }
  } else {
    x = p - a.dot(p) * a;  // parallel axes: the normal through the origin
    x = x.norm() > 1e-12 ? Vec3(x.normalized()) : any_perpendicular(a);
  }
  x = (x - x.dot(a) * a).normalized();
  Mat3 q;
  q.col(0) = x;
  q.col(1) = a.cross(x);
  q.col(2) = a;
  return {q, lambda};
}

}  // namespace

DhChain make_dh_chain(const ChainModel& model) {
  DhChain dh;
  const Eigen::Index n = model.dof();
  dh.dof = static_cast<int>(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Vec3& a = model.axis(i);
    PrimedFrame f{Mat3::Identity(), 0.0};
    if (i + 1 < n) {
      f = frame_towards(a, model.origin_translation(i + 1), model.origin_rotation(i + 1) * model.axis(i + 1));
    } else {
      const Vec3 x = any_perpendicular(a);
      f.rotation.col(0) = x;
      f.rotation.col(1) = a.cross(x);
      f.rotation.col(2) = a;
    }
    dh.frame_rotation[i] = f.rotation;
    dh.frame_origin_m[i] = f.along_axis_m * a;
  }
  dh.base_rotation = model.origin_rotation(0) * dh.frame_rotation[0];
  dh.base_origin_m = model.origin_translation(0) + model.origin_rotation(0) * dh.frame_origin_m[0];
  dh.gravity_m_s2 = dh.base_rotation.transpose() * model.gravity();

  for (Eigen::Index i = 0; i < n; ++i) {
    DhJoint& j = dh.joint[i];
    j.revolute = model.type(i) == JointType::kRevolute;
    Mat3 c = Mat3::Identity();
    Vec3 p = Vec3::Zero();
    if (i > 0) {
      const Mat3& parent = dh.frame_rotation[i - 1];
      c = parent.transpose() * model.origin_rotation(i) * dh.frame_rotation[i];
      p = parent.transpose() * (model.origin_translation(i) + model.origin_rotation(i) * dh.frame_origin_m[i] -
                                dh.frame_origin_m[i - 1]);
    }
    const double alpha = std::atan2(-c(1, 2), c(2, 2));
    j.cos_alpha = std::cos(alpha);
    j.sin_alpha = std::sin(alpha);
    j.cos_2alpha = std::cos(2.0 * alpha);
    j.sin_2alpha = std::sin(2.0 * alpha);
    const Mat3 rx = rot_x(j.cos_alpha, j.sin_alpha);
    const Mat3 turn = rx.transpose() * c;  // Rz(θ₀) when x is the common normal
    j.theta0_rad = std::atan2(turn(1, 0), turn(0, 0));
    j.cos_theta0 = std::cos(j.theta0_rad);
    j.sin_theta0 = std::sin(j.theta0_rad);
    if ((turn - rot_z(j.cos_theta0, j.sin_theta0)).cwiseAbs().maxCoeff() > 1e-9) {
      throw ModelError("joint '" + model.spec(i).name + "': its frame is not a twist and a turn of its parent's");
    }
    j.origin_m = p;
    j.slide_axis = rx.col(2);

    // The link in frame i': centre of mass and inertia moved to its origin and axes.
    const Mat3& q = dh.frame_rotation[i];
    const double m = model.mass(i);
    const Vec3 com = q.transpose() * (model.com(i) - dh.frame_origin_m[i]);
    const Mat3 cx = skew(com);
    j.mass_kg = m;
    j.first_moment = m * com;
    j.inertia = Sym3::from(q.transpose() * model.inertia_com(i) * q - m * (cx * cx));
    j.armature_kgm2 = model.armature(i);
  }
  return dh;
}

}  // namespace motion::control
