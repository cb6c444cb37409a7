#include "control/io/urdf_writer.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "control/models/model_error.hpp"

namespace motion::control {

namespace {

std::string number(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

std::string vec(const Vec3& v) { return number(v.x()) + " " + number(v.y()) + " " + number(v.z()); }

std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

std::string urdf_text(const ChainModel& model, const std::string& comment) {
  if (comment.find("--") != std::string::npos) throw ModelError("URDF comment must not contain \"--\"");
  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n<!-- " << comment;
  for (Eigen::Index i = 0; i < model.dof(); ++i) {
    const ChainJointSpec& s = model.spec(i);
    if (s.armature_kgm2 > 0.0) os << "\n     joint '" << s.name << "': armature " << number(s.armature_kgm2) << " kg m2 (URDF has no field for it)";
    if (s.friction.static_nm > s.friction.coulomb_nm) {
      os << "\n     joint '" << s.name << "': breakaway torque " << number(s.friction.static_nm) << " N m at Stribeck velocity "
         << number(s.friction.stribeck_velocity_rad_s) << " rad/s (URDF has no field for it)";
    }
  }
  os << " -->\n<robot name=\"" << escaped(model.name()) << "\">\n";
  std::string parent = "base_link";
  for (Eigen::Index i = 0; i < model.dof(); ++i) {
    if (model.spec(i).link_name == parent) parent = "chain_base";
  }
  os << "  <link name=\"" << parent << "\"/>\n";
  for (Eigen::Index i = 0; i < model.dof(); ++i) {
    const ChainJointSpec& s = model.spec(i);
    const bool ranged = s.position_lower < s.position_upper;
    const char* type = s.type == JointType::kPrismatic ? "prismatic" : ranged ? "revolute" : "continuous";
    os << "  <joint name=\"" << escaped(s.name) << "\" type=\"" << type << "\">\n"
       << "    <parent link=\"" << escaped(parent) << "\"/>\n"
       << "    <child link=\"" << escaped(s.link_name) << "\"/>\n"
       << "    <origin xyz=\"" << vec(s.origin_xyz_m) << "\" rpy=\"" << vec(s.origin_rpy_rad) << "\"/>\n"
       << "    <axis xyz=\"" << vec(s.axis) << "\"/>\n"
       << "    <limit lower=\"" << number(ranged ? s.position_lower : 0.0) << "\" upper=\"" << number(ranged ? s.position_upper : 0.0)
       << "\" effort=\"" << number(s.effort_limit) << "\" velocity=\"" << number(s.velocity_limit) << "\"/>\n"
       << "    <dynamics damping=\"" << number(s.friction.viscous_nm_s) << "\" friction=\"" << number(s.friction.coulomb_nm) << "\"/>\n"
       << "  </joint>\n";
    const Mat3& in = s.link.inertia_kgm2;
    os << "  <link name=\"" << escaped(s.link_name) << "\">\n"
       << "    <inertial>\n"
       << "      <origin xyz=\"" << vec(s.link.com_m) << "\" rpy=\"0 0 0\"/>\n"
       << "      <mass value=\"" << number(s.link.mass_kg) << "\"/>\n"
       << "      <inertia ixx=\"" << number(in(0, 0)) << "\" ixy=\"" << number(in(0, 1)) << "\" ixz=\"" << number(in(0, 2))
       << "\" iyy=\"" << number(in(1, 1)) << "\" iyz=\"" << number(in(1, 2)) << "\" izz=\"" << number(in(2, 2)) << "\"/>\n"
       << "    </inertial>\n"
       << "  </link>\n";
    parent = s.link_name;
  }
  os << "</robot>\n";
  return os.str();
}

void write_urdf(const std::string& path, const ChainModel& model, const std::string& comment) {
  const std::string text = urdf_text(model, comment);
  std::ofstream out(path);
  if (!out) throw ModelError(path + ": cannot write URDF file");
  out << text;
  if (!out) throw ModelError(path + ": error writing URDF file");
}

}  // namespace motion::control
