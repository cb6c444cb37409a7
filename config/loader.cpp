#include "config/loader.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "config/schema.hpp"
#include "config/yaml_reader.hpp"

namespace motion::config {
namespace {

[[noreturn]] void throw_one(const std::string& file, Location where, std::string reason) {
  throw ConfigException({ConfigError{file, where.line, where.column, "", std::move(reason)}});
}

/// Counts documents and keeps where the second and third begin; ignores everything else.
class DocumentCounter final : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (count_ < starts_.size()) starts_[count_] = mark;
    ++count_;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}

  std::size_t count() const noexcept { return count_; }
  const YAML::Mark& start(std::size_t i) const { return starts_.at(i); }

 private:
  std::size_t count_ = 0;
  std::array<YAML::Mark, 3> starts_{};
};

/// The one document of the source; a syntax error, an empty source or a second document is
/// thrown straight away, since nothing can be read past them.
YAML::Node parse_document(std::string_view yaml, const std::string& source_name) {
  const std::string text(yaml);
  YAML::Node root;
  try {
    root = YAML::Load(text);
    // Never YAML::LoadAll: yaml-cpp 0.7 loops forever, allocating, on a stray ',' outside a
    // flow collection, because it yields an empty document without consuming the token. Three
    // bounded steps tell a real second document from that stall.
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentCounter counter;
    for (int i = 0; i < 3 && parser.HandleNextDocument(counter); ++i) {
    }
    if (counter.count() >= 3 && counter.start(1).pos == counter.start(2).pos) {
      const auto pos = static_cast<std::size_t>(counter.start(1).pos);
      const char c = pos < text.size() ? text[pos] : ' ';
      throw_one(source_name, location_of(counter.start(1)),
                std::string("YAML syntax error: unexpected '") + c + "'");
    }
    if (counter.count() > 1) {
      throw_one(source_name, location_of(counter.start(1)),
                "only one YAML document is allowed, found another");
    }
  } catch (const YAML::Exception& e) {
    throw_one(source_name, location_of(e.mark), "YAML syntax error: " + e.msg);
  }
  if (!root.IsDefined() || root.IsNull()) throw_one(source_name, {}, "the config is empty");
  return root;
}

}  // namespace

Config load_string(std::string_view yaml, const std::string& source_name, const std::vector<ExtraCheck>& extra) {
  const YAML::Node root = parse_document(yaml, source_name);
  Diagnostics diag(source_name);
  Config config;
  try {
    config = read_config(root, diag);
    cross_check(config, diag);  // quiet about values read_config already reported
    for (std::size_t i = 0; i < extra.size() && diag.ok(); ++i) {
      for (Finding& f : extra[i](config)) diag.error(diag.where(f.key), f.key, std::move(f.reason));
    }
  } catch (const YAML::Exception& e) {
    // yaml-cpp may still refuse a node it parsed; keep its place and whatever came before.
    diag.error(location_of(e.mark), "", "YAML error: " + e.msg);
  }
  if (!diag.ok()) throw ConfigException(diag.sorted_errors());
  return config;
}

Config load_file(const std::string& path, const std::vector<ExtraCheck>& extra) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ConfigException({ConfigError{path, 0, 0, "", "cannot read: it is a directory"}});
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw ConfigException(
        {ConfigError{path, 0, 0, "", std::string("cannot read: ") + std::strerror(err)}});
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    throw ConfigException({ConfigError{path, 0, 0, "", "cannot read: I/O error"}});
  }
  return load_string(text.str(), path, extra);
}

Config load_embedded_default(const std::vector<ExtraCheck>& extra) {
  return load_string(embedded_default_yaml(), std::string(kEmbeddedSourceName), extra);
}

}  // namespace motion::config
