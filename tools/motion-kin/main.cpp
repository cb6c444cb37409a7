// motion-kin: a delta-3 robot file's kinematics by hand, one answer per call.
//   motion-kin --robot FILE ik X Y Z          joint angles (rad) on one line
//   motion-kin --robot FILE fk T1 T2 T3       platform position x y z (m)
//   motion-kin --robot FILE jacobian T1 T2 T3 the 9 entries of J (ẋ = J θ̇), row by row
// Exit status: 0 with an answer, 1 for a bad robot file or command line, 2 when the geometry
// has no answer (out of reach, outside the joint limits, singular), with the reason.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "control/io/delta3_loader.hpp"
#include "control/kinematics/delta3_kinematics.hpp"

namespace {

using motion::control::KinematicsStatus;

constexpr int kNoAnswer = 2;

int refuse(const std::string& what, KinematicsStatus status) {
  std::cerr << "motion-kin: " << what << ": " << motion::control::to_string(status) << "\n";
  return kNoAnswer;
}

motion::control::JointVector joints(const std::vector<double>& v) {
  motion::control::JointVector q(3);
  q << v[0], v[1], v[2];
  return q;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"motion-kin: inverse and forward kinematics and the Jacobian of a delta-3 robot file"};
  std::string robot_file;
  app.add_option("--robot", robot_file, "robot file (kind: delta3)")->required();
  app.require_subcommand(1);
  std::vector<double> xyz, t_ik, t_j;
  CLI::App* ik = app.add_subcommand("ik", "joint angles (rad) that put the platform at X Y Z (m)");
  ik->add_option("xyz", xyz, "X Y Z (m)")->expected(3)->required();
  CLI::App* fk = app.add_subcommand("fk", "platform position (m) at joint angles T1 T2 T3 (rad)");
  fk->add_option("theta", t_ik, "T1 T2 T3 (rad)")->expected(3)->required();
  CLI::App* jac = app.add_subcommand("jacobian", "J at T1 T2 T3 (rad), row by row: d(x,y,z)/d(T1,T2,T3)");
  jac->add_option("theta", t_j, "T1 T2 T3 (rad)")->expected(3)->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    motion::control::Delta3Kinematics kin(motion::control::load_delta3_robot(robot_file).geometry);
    if (ik->parsed()) {
      motion::control::TaskPose pose;
      pose.position_m = motion::control::Vec3(xyz[0], xyz[1], xyz[2]);
      motion::control::JointVector q;
      const KinematicsStatus s = kin.inverse(pose, motion::control::JointVector::Zero(3), q);
      if (s != KinematicsStatus::kOk) return refuse("ik", s);
      std::printf("%.12g %.12g %.12g\n", q[0], q[1], q[2]);
    } else if (fk->parsed()) {
      motion::control::TaskPose pose;
      const KinematicsStatus s = kin.forward(joints(t_ik), pose);
      if (s != KinematicsStatus::kOk) return refuse("fk", s);
      std::printf("%.12g %.12g %.12g\n", pose.position_m.x(), pose.position_m.y(), pose.position_m.z());
    } else {
      const motion::control::JointVector q = joints(t_j);
      motion::control::TaskJacobian j;
      KinematicsStatus s = kin.jacobian(q, j);
      if (s == KinematicsStatus::kOk && kin.singularity(q).singular) s = KinematicsStatus::kSingular;
      if (s != KinematicsStatus::kOk) return refuse("jacobian", s);
      for (int r = 0; r < 3; ++r) std::printf("%.12g %.12g %.12g\n", j(r, 0), j(r, 1), j(r, 2));
    }
  } catch (const std::exception& e) {
    std::cerr << "motion-kin: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
