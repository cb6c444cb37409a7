#include "config/loader.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "config/schema.hpp"
#include "config/yaml_reader.hpp"

namespace motion::config {
namespace {

[[noreturn]] void throw_one(const std::string& file, Location where, std::string reason) {
  throw ConfigException({ConfigError{file, where.line, where.column, "", std::move(reason)}});
}

/// The one document of the source; a syntax error, an empty source or a second document is
/// thrown straight away, since nothing can be read past them.
YAML::Node parse_document(std::string_view yaml, const std::string& source_name) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(std::string(yaml));
  } catch (const YAML::Exception& e) {
    throw_one(source_name, location_of(e.mark), "YAML syntax error: " + e.msg);
  }
  if (documents.size() > 1) {
    throw_one(source_name, location_of(documents[1].Mark()),
              "only one YAML document is allowed, found " + std::to_string(documents.size()));
  }
  if (documents.empty() || documents.front().IsNull()) {
    throw_one(source_name, {}, "the config is empty");
  }
  return documents.front();
}

}  // namespace

Config load_string(std::string_view yaml, const std::string& source_name) {
  const YAML::Node root = parse_document(yaml, source_name);
  Diagnostics diag(source_name);
  Config config = read_config(root, diag);
  cross_check(config, diag);  // quiet about values read_config already reported
  if (!diag.ok()) throw ConfigException(diag.sorted_errors());
  return config;
}

Config load_file(const std::string& path) {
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
  return load_string(text.str(), path);
}

Config load_embedded_default() {
  return load_string(embedded_default_yaml(), std::string(kEmbeddedSourceName));
}

}  // namespace motion::config
