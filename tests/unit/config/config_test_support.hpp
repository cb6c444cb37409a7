#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "config/errors.hpp"
#include "config/loader.hpp"

namespace motion::config::test {

/// The file on disk the embedded default was built from.
inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

inline std::string default_path() {
  return std::string(MOTION_CONFIG_SOURCE_DIR) + "/motiond.yaml";
}

inline std::string default_text() { return std::string(embedded_default_yaml()); }

/// `text` with the single occurrence of `from` replaced; fails the test if it is not unique,
/// so an edit of motiond.yaml cannot silently make a test edit nothing.
/// a followed by b. Reserved first: GCC 12 reads `std::string(literal) + literal`, inlined, as a
/// copy into the 16-byte local buffer and warns (-Wstringop-overflow, a known false positive).
inline std::string concat(std::string_view a, std::string_view b) {
  std::string out;
  out.reserve(a.size() + b.size());
  out.append(a).append(b);
  return out;
}

inline std::string replace_once(const std::string& text, std::string_view from,
                                std::string_view to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "not found: " << from;
  if (at == std::string::npos) return text;
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "not unique: " << from;
  std::string out = text;
  out.replace(at, from.size(), to);
  return out;
}

struct Place {
  int line = 0;
  int column = 0;
};

/// 1-based line and column of byte `index` of `text`.
inline Place place_of(const std::string& text, std::size_t index) {
  Place p{1, 1};
  for (std::size_t i = 0; i < index && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++p.line;
      p.column = 1;
    } else {
      ++p.column;
    }
  }
  return p;
}

/// Byte index of the `occurrence`-th (0-based) `needle` in `text`; fails the test if absent.
inline std::size_t find_nth(const std::string& text, std::string_view needle, int occurrence) {
  std::size_t at = text.find(needle);
  for (int i = 0; i < occurrence && at != std::string::npos; ++i) at = text.find(needle, at + 1);
  EXPECT_NE(at, std::string::npos) << "not found: " << needle << " #" << occurrence;
  return at == std::string::npos ? text.size() : at;
}

/// Where the `occurrence`-th `needle` starts, computed from the text itself, independently of
/// yaml-cpp's marks.
inline Place locate(const std::string& text, std::string_view needle, int occurrence = 0) {
  return place_of(text, find_nth(text, needle, occurrence));
}

/// Where the text just after the `occurrence`-th `needle` starts (the value after "key: ").
inline Place locate_after(const std::string& text, std::string_view needle, int occurrence = 0) {
  return place_of(text, find_nth(text, needle, occurrence) + needle.size());
}

/// The errors load_string reports; empty if it loads.
inline std::vector<ConfigError> errors_of(const std::string& yaml,
                                          const std::string& name = "t.yaml") {
  try {
    (void)load_string(yaml, name);
  } catch (const ConfigException& e) {
    return e.errors();
  }
  return {};
}

/// A case's edit as one printable line, for the test's name (the value index otherwise shows as
/// raw bytes): line breaks and tabs spelled out.
inline std::string one_line(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else out += c;
  }
  return out;
}

inline std::string dump(const std::vector<ConfigError>& errors) {
  std::string out;
  for (const auto& e : errors) out += e.to_string() + "\n";
  return out;
}

/// Exactly one error, at `where`, for `key`, whose reason contains `reason_part`.
inline void expect_single_error(const std::string& yaml, Place where, const std::string& key,
                                const std::string& reason_part) {
  const auto errors = errors_of(yaml);
  ASSERT_EQ(errors.size(), 1U) << dump(errors);
  const ConfigError& e = errors.front();
  EXPECT_EQ(e.line, where.line) << e.to_string();
  EXPECT_EQ(e.column, where.column) << e.to_string();
  EXPECT_EQ(e.key, key) << e.to_string();
  EXPECT_NE(e.reason.find(reason_part), std::string::npos)
      << "reason '" << e.reason << "' lacks '" << reason_part << "'";
  EXPECT_EQ(e.file, "t.yaml");
}

/// The error for `key` among several, or nullptr.
inline const ConfigError* find_error(const std::vector<ConfigError>& errors,
                                     const std::string& key) {
  const auto it = std::find_if(errors.begin(), errors.end(),
                               [&key](const ConfigError& e) { return e.key == key; });
  return it == errors.end() ? nullptr : &*it;
}

}  // namespace motion::config::test
