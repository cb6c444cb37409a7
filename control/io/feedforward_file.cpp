#include "control/io/feedforward_file.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "control/io/yaml_reader.hpp"
#include "control/models/model_error.hpp"

namespace motion::control {
namespace {

constexpr const char* kFormat = "motiond-learned-feedforward";
constexpr int kVersion = 1;

void emit_matrix(YAML::Emitter& out, const Eigen::MatrixXd& m) {
  out << YAML::Flow << YAML::BeginSeq;
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    out << YAML::BeginSeq;
    for (Eigen::Index c = 0; c < m.cols(); ++c) out << m(r, c);
    out << YAML::EndSeq;
  }
  out << YAML::EndSeq;
}

void emit_filter(YAML::Emitter& out, const char* key, const PreviewFilter& f) {
  out << YAML::Key << key << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "past" << YAML::Value << f.past;
  out << YAML::Key << "future" << YAML::Value << f.future;
  out << YAML::Key << "gain" << YAML::Value << YAML::BeginSeq;
  for (const auto& k : f.gain) emit_matrix(out, k);
  out << YAML::EndSeq << YAML::EndMap;
}

class Reader : public YamlReader {
 public:
  using YamlReader::YamlReader;

  Eigen::MatrixXd matrix(const YAML::Node& node, Eigen::Index rows, Eigen::Index cols, const std::string& where) const {
    if (!node.IsSequence() || static_cast<Eigen::Index>(node.size()) != rows) {
      fail(node, where + ": expected " + std::to_string(rows) + " rows");
    }
    Eigen::MatrixXd m(rows, cols);
    for (Eigen::Index r = 0; r < rows; ++r) {
      const YAML::Node row = node[static_cast<std::size_t>(r)];
      if (!row.IsSequence() || static_cast<Eigen::Index>(row.size()) != cols) {
        fail(row, where + ": expected rows of " + std::to_string(cols) + " numbers");
      }
      for (Eigen::Index c = 0; c < cols; ++c) m(r, c) = number(row[static_cast<std::size_t>(c)], where);
    }
    return m;
  }

  PreviewFilter filter(const YAML::Node& node, Eigen::Index p, const std::string& where) const {
    only_keys(node, {"past", "future", "gain"}, where);
    PreviewFilter f;
    const YAML::Node past = required(node, "past", where);
    const YAML::Node future = required(node, "future", where);
    const long long n1 = integer(past, where + ".past");
    const long long n2 = integer(future, where + ".future");
    if (n1 < 0 || n1 > 1000) fail(past, where + ".past: must be 0 … 1000");
    if (n2 < 0 || n2 > 1000) fail(future, where + ".future: must be 0 … 1000");
    f.past = static_cast<int>(n1);
    f.future = static_cast<int>(n2);
    const YAML::Node gain = required(node, "gain", where);
    if (!gain.IsSequence() || static_cast<long long>(gain.size()) != n1 + n2) {
      fail(gain, where + ".gain: expected past + future = " + std::to_string(n1 + n2) + " matrices");
    }
    for (const auto& k : gain) f.gain.push_back(matrix(k, p, p, where + ".gain"));
    return f;
  }

};

}  // namespace

void save_feedforward(const std::string& path, const LearnedFeedforward& ff) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << kFormat;
  out << YAML::Key << "version" << YAML::Value << kVersion;
  out << YAML::Key << "robot" << YAML::Value << ff.robot;
  out << YAML::Key << "axes" << YAML::Value << YAML::Flow << ff.axes;
  out << YAML::Key << "period_ns" << YAML::Value << ff.period_ns;
  out << YAML::Key << "sensor_compliance_m_n" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < 3; ++i) out << ff.sensor_compliance_m_n[i];
  out << YAML::EndSeq;
  out << YAML::Key << "tool" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "span" << YAML::Value << ff.tool.span;
  out << YAML::Key << "rest" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < 6; ++i) out << ff.tool.rest[i];
  out << YAML::EndSeq;
  out << YAML::Key << "acceleration_gain" << YAML::Value;
  emit_matrix(out, ff.tool.acceleration_gain);
  out << YAML::EndMap;
  emit_filter(out, "robot_level", ff.robot_level);
  emit_filter(out, "end_effector", ff.end_effector);
  out << YAML::EndMap;
  std::ofstream file(path);
  file << "# Learned feedforward (motion-sim compliant --save): valid only for this robot and period.\n"
       << out.c_str() << '\n';
  if (!file) throw ModelError(path + ": cannot write the learned feedforward");
}

LearnedFeedforward load_feedforward_string(const std::string& text, const std::string& source,
                                           const FeedforwardExpectation& expected) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ModelError(source + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) + ": " +
                     e.msg);
  }
  const Reader in(source);
  in.only_keys(root, {"format", "version", "robot", "axes", "period_ns", "sensor_compliance_m_n", "tool", "robot_level",
                      "end_effector"},
               "learned feedforward");
  const YAML::Node format = in.required(root, "format", "learned feedforward");
  if (in.text(format, "format") != kFormat) in.fail(format, std::string("format: expected '") + kFormat + "'");
  const YAML::Node version = in.required(root, "version", "learned feedforward");
  if (in.integer(version, "version") != kVersion) in.fail(version, "version: only version 1 is understood");

  LearnedFeedforward ff;
  const YAML::Node robot = in.required(root, "robot", "learned feedforward");
  ff.robot = in.text(robot, "robot");
  if (ff.robot != expected.robot) {
    in.fail(robot, "robot: learned for '" + ff.robot + "', but the group drives '" + expected.robot + "'");
  }
  const YAML::Node axes = in.required(root, "axes", "learned feedforward");
  if (!axes.IsSequence()) in.fail(axes, "axes: expected a list of axis names");
  for (const auto& a : axes) ff.axes.push_back(in.text(a, "axes"));
  if (ff.axes != expected.axes) {
    std::string want, got;
    for (const auto& a : expected.axes) want += (want.empty() ? "" : ", ") + a;
    for (const auto& a : ff.axes) got += (got.empty() ? "" : ", ") + a;
    in.fail(axes, "axes: learned for [" + got + "], but the group's axes are [" + want + "]");
  }
  const YAML::Node period = in.required(root, "period_ns", "learned feedforward");
  ff.period_ns = in.integer(period, "period_ns");
  if (ff.period_ns != expected.period_ns) {
    in.fail(period, "period_ns: learned at " + std::to_string(ff.period_ns) + " ns, but the group runs at " +
                        std::to_string(expected.period_ns) + " ns");
  }
  const auto p = static_cast<Eigen::Index>(ff.axes.size());
  const YAML::Node compliance = in.required(root, "sensor_compliance_m_n", "learned feedforward");
  if (!compliance.IsSequence() || compliance.size() != 3) in.fail(compliance, "sensor_compliance_m_n: expected 3 numbers");
  for (std::size_t i = 0; i < 3; ++i) {
    const double v = in.number(compliance[i], "sensor_compliance_m_n");
    if (!(v > 0.0)) in.fail(compliance[i], "sensor_compliance_m_n: must be > 0");
    ff.sensor_compliance_m_n[static_cast<Eigen::Index>(i)] = v;
  }

  const YAML::Node tool = in.required(root, "tool", "learned feedforward");
  in.only_keys(tool, {"span", "rest", "acceleration_gain"}, "tool");
  const YAML::Node span = in.required(tool, "span", "tool");
  const long long span_samples = in.integer(span, "tool.span");
  if (span_samples < 1 || span_samples > kMaxAccelerationSpan) in.fail(span, "tool.span: must be 1 … 16");
  ff.tool.span = static_cast<int>(span_samples);
  const YAML::Node rest = in.required(tool, "rest", "tool");
  if (!rest.IsSequence() || rest.size() != 6) in.fail(rest, "tool.rest: expected 6 numbers");
  for (std::size_t i = 0; i < 6; ++i) ff.tool.rest[static_cast<Eigen::Index>(i)] = in.number(rest[i], "tool.rest");
  ff.tool.acceleration_gain = in.matrix(in.required(tool, "acceleration_gain", "tool"), 6, 3, "tool.acceleration_gain");

  ff.robot_level = in.filter(in.required(root, "robot_level", "learned feedforward"), p, "robot_level");
  // The end-effector level acts on the TCP's three translations.
  ff.end_effector = in.filter(in.required(root, "end_effector", "learned feedforward"), 3, "end_effector");
  return ff;
}

LearnedFeedforward load_feedforward(const std::string& path, const FeedforwardExpectation& expected) {
  std::ifstream file(path);
  if (!file) throw ModelError(path + ": cannot open the learned feedforward file");
  std::ostringstream text;
  text << file.rdbuf();
  return load_feedforward_string(text.str(), path, expected);
}

}  // namespace motion::control
