#include "config/yaml_reader.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>

#include "config/suggest.hpp"

namespace motion::config {
namespace {

constexpr std::size_t kQuoteLimit = 40;

std::string quoted(const std::string& text) {
  if (text.size() <= kQuoteLimit) return "'" + text + "'";
  return "'" + text.substr(0, kQuoteLimit) + "...'";
}

/// A plain scalar is one written without quotes or a non-numeric tag; only plain scalars (or
/// ones explicitly tagged !!int / !!float) may be read as numbers or booleans, so "125" in
/// quotes stays the string it is in YAML.
bool is_plain(const YAML::Node& node) { return node.Tag() == "?"; }

bool has_tag(const YAML::Node& node, std::string_view name) {
  return node.Tag() == std::string("tag:yaml.org,2002:") + std::string(name);
}

bool is_bool_text(const std::string& s, bool& value) {
  static constexpr std::array<std::string_view, 3> kTrue{"true", "True", "TRUE"};
  static constexpr std::array<std::string_view, 3> kFalse{"false", "False", "FALSE"};
  if (std::find(kTrue.begin(), kTrue.end(), s) != kTrue.end()) {
    value = true;
    return true;
  }
  if (std::find(kFalse.begin(), kFalse.end(), s) != kFalse.end()) {
    value = false;
    return true;
  }
  return false;
}

/// YAML's and C's spellings of NaN and infinity, with or without a sign.
bool is_non_finite_text(std::string_view s) {
  if (!s.empty() && (s.front() == '+' || s.front() == '-')) s.remove_prefix(1);
  std::string lower(s);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](char c) {
    return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  });
  return lower == ".nan" || lower == ".inf" || lower == "nan" || lower == "inf" ||
         lower == "infinity";
}

/// from_chars takes no '+', YAML does: drop one, but only in front of a digit or a point, so
/// "+-5" and "+" stay what they are, not numbers.
bool strip_plus(std::string_view& s) {
  if (s.empty()) return false;
  if (s.front() != '+') return true;
  s.remove_prefix(1);
  return !s.empty() && (std::isdigit(static_cast<unsigned char>(s.front())) || s.front() == '.');
}

enum class NumberParse { kOk, kNotANumber, kNonFinite, kOutOfRange };

NumberParse parse_double(std::string_view s, double& out) {
  if (is_non_finite_text(s)) return NumberParse::kNonFinite;
  if (!strip_plus(s)) return NumberParse::kNotANumber;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  if (ec == std::errc::result_out_of_range) return NumberParse::kOutOfRange;
  if (ec != std::errc{} || end != s.data() + s.size()) return NumberParse::kNotANumber;
  if (!std::isfinite(out)) return NumberParse::kNonFinite;
  return NumberParse::kOk;
}

/// YAML 1.2's core schema: decimal with an optional sign, 0x hexadecimal (COB-IDs, object
/// indices) and 0o octal, both unsigned.
NumberParse parse_integer(std::string_view s, std::int64_t& out) {
  int base = 10;
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'o')) {
    base = s[1] == 'x' ? 16 : 8;
    s.remove_prefix(2);
    if (s.front() == '-' || s.front() == '+') return NumberParse::kNotANumber;
  } else if (!strip_plus(s)) {
    return NumberParse::kNotANumber;
  }
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out, base);
  if (ec == std::errc::result_out_of_range) return NumberParse::kOutOfRange;
  if (ec != std::errc{} || end != s.data() + s.size()) return NumberParse::kNotANumber;
  return NumberParse::kOk;
}

bool numeric_candidate(const YAML::Node& node) {
  return node.IsScalar() && (is_plain(node) || has_tag(node, "int") || has_tag(node, "float"));
}

}  // namespace

Location location_of(const YAML::Mark& mark) {
  if (mark.is_null() || mark.line < 0 || mark.column < 0) return {};
  return {mark.line + 1, mark.column + 1};
}

Location value_location(const YAML::Node& node, Location fallback) {
  if (!node.IsDefined() || node.IsNull()) return fallback;
  return location_of(node.Mark());
}

void Diagnostics::error(Location where, std::string key, std::string reason) {
  errors_.push_back({file_, where.line, where.column, std::move(key), std::move(reason)});
}

void Diagnostics::remember(const std::string& path, Location where) {
  locations_.insert_or_assign(path, where);
}

Location Diagnostics::where(std::string_view path) const {
  std::string p(path);
  while (!p.empty()) {
    if (const auto it = locations_.find(p); it != locations_.end()) return it->second;
    const auto cut = p.find_last_of(".[");
    if (cut == std::string::npos) break;
    p.resize(cut);
  }
  if (const auto it = locations_.find(""); it != locations_.end()) return it->second;
  return {};
}

bool Diagnostics::failed(std::string_view path) const {
  return std::any_of(errors_.begin(), errors_.end(), [path](const ConfigError& e) {
    if (e.key.size() < path.size() || e.key.compare(0, path.size(), path) != 0) return false;
    return e.key.size() == path.size() || e.key[path.size()] == '.' || e.key[path.size()] == '[';
  });
}

std::vector<ConfigError> Diagnostics::sorted_errors() const {
  std::vector<ConfigError> out = errors_;
  std::stable_sort(out.begin(), out.end(), [](const ConfigError& a, const ConfigError& b) {
    return a.line != b.line ? a.line < b.line : a.column < b.column;
  });
  return out;
}

std::string format_number(double value) {
  std::array<char, 32> buffer{};
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  if (ec != std::errc{}) return "?";
  return std::string(buffer.data(), end);
}

std::string format_number(std::int64_t value) { return std::to_string(value); }

Check<double> positive() {
  return [](const double& v) -> std::optional<std::string> {
    if (v > 0.0) return std::nullopt;
    return "must be > 0, got " + format_number(v);
  };
}

Check<double> non_negative() {
  return [](const double& v) -> std::optional<std::string> {
    if (v >= 0.0) return std::nullopt;
    return "must be >= 0, got " + format_number(v);
  };
}

Check<std::string> non_empty() {
  return [](const std::string& v) -> std::optional<std::string> {
    if (!v.empty()) return std::nullopt;
    return std::string("must not be empty");
  };
}

Check<std::string> one_of(std::vector<std::string> allowed) {
  return [allowed = std::move(allowed)](const std::string& v) -> std::optional<std::string> {
    if (std::find(allowed.begin(), allowed.end(), v) != allowed.end()) return std::nullopt;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    return "must be one of: " + list + "; got " + quoted(v) + did_you_mean(v, allowed);
  };
}

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "null";
  if (node.IsSequence()) return "a sequence";
  if (node.IsMap()) return "a map";
  const std::string& s = node.Scalar();
  if (numeric_candidate(node)) {
    bool b = false;
    if (is_bool_text(s, b)) return "a boolean " + quoted(s);
    double d = 0.0;
    if (parse_double(s, d) != NumberParse::kNotANumber) return "a number " + quoted(s);
  }
  return "a string " + quoted(s);
}

bool read_node(const YAML::Node& node, Location where, const std::string& path, bool& out,
               Diagnostics& diag) {
  if (numeric_candidate(node) && is_bool_text(node.Scalar(), out)) return true;
  diag.error(where, path, "expected a boolean (true or false), got " + describe(node));
  return false;
}

bool read_node(const YAML::Node& node, Location where, const std::string& path, std::int64_t& out,
               Diagnostics& diag) {
  if (numeric_candidate(node)) {
    switch (parse_integer(node.Scalar(), out)) {
      case NumberParse::kOk:
        return true;
      case NumberParse::kOutOfRange:
        diag.error(where, path, "integer " + quoted(node.Scalar()) + " is out of range");
        return false;
      case NumberParse::kNonFinite:
      case NumberParse::kNotANumber:
        break;
    }
    if (is_non_finite_text(node.Scalar())) {
      diag.error(where, path,
                 "expected an integer, got " + quoted(node.Scalar()) +
                     " (NaN and infinity are not allowed)");
      return false;
    }
  }
  diag.error(where, path, "expected an integer, got " + describe(node));
  return false;
}

bool read_node(const YAML::Node& node, Location where, const std::string& path, int& out,
               Diagnostics& diag) {
  std::int64_t wide = 0;
  if (!read_node(node, where, path, wide, diag)) return false;
  if (wide < std::numeric_limits<int>::min() || wide > std::numeric_limits<int>::max()) {
    diag.error(where, path, "integer " + quoted(node.Scalar()) + " is out of range");
    return false;
  }
  out = static_cast<int>(wide);
  return true;
}

bool read_node(const YAML::Node& node, Location where, const std::string& path, double& out,
               Diagnostics& diag) {
  if (numeric_candidate(node)) {
    switch (parse_double(node.Scalar(), out)) {
      case NumberParse::kOk:
        return true;
      case NumberParse::kNonFinite:
        diag.error(where, path,
                   "expected a finite number, got " + quoted(node.Scalar()) +
                       " (NaN and infinity are not allowed)");
        return false;
      case NumberParse::kOutOfRange:
        diag.error(where, path, "number " + quoted(node.Scalar()) + " is out of range");
        return false;
      case NumberParse::kNotANumber:
        break;
    }
  }
  diag.error(where, path, "expected a number, got " + describe(node));
  return false;
}

bool read_node(const YAML::Node& node, Location where, const std::string& path, std::string& out,
               Diagnostics& diag) {
  if (node.IsScalar()) {
    out = node.Scalar();
    return true;
  }
  diag.error(where, path, "expected a string, got " + describe(node));
  return false;
}

MapReader::MapReader(const YAML::Node& node, std::string path, Location where, Diagnostics& diag)
    : path_(std::move(path)), where_(where), diag_(diag) {
  diag_.remember(path_, where_);
  if (node.IsDefined() && node.IsNull()) {
    is_map_ = true;  // `section:` with nothing under it: an empty map
    return;
  }
  if (!node.IsMap()) {
    diag_.error(where_, path_.empty() ? std::string("<top level>") : path_,
                "expected a map, got " + describe(node));
    return;
  }
  is_map_ = true;
  for (const auto& pair : node) {
    const Location key_at = location_of(pair.first.Mark());
    if (!pair.first.IsScalar() || pair.first.Scalar().empty()) {
      diag_.error(key_at, path_of(""), "a key must be a plain name, got " + describe(pair.first));
      continue;
    }
    const std::string& key = pair.first.Scalar();
    const auto first = std::find_if(entries_.begin(), entries_.end(),
                                    [&key](const Entry& e) { return e.key == key; });
    if (first != entries_.end()) {
      diag_.error(key_at, path_of(key),
                  "duplicate key; first defined at line " + std::to_string(first->key_at.line) +
                      ", column " + std::to_string(first->key_at.column));
      continue;
    }
    entries_.push_back({key, pair.second, key_at, value_location(pair.second, key_at)});
  }
}

std::string MapReader::path_of(std::string_view key) const {
  if (path_.empty()) return std::string(key);
  if (key.empty()) return path_;
  return path_ + "." + std::string(key);
}

bool MapReader::has(std::string_view key) const {
  return std::any_of(entries_.begin(), entries_.end(),
                     [key](const Entry& e) { return e.key == key; });
}

const MapReader::Entry* MapReader::lookup(std::string_view key, Need need) {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.emplace_back(key);
  if (!is_map_) return nullptr;
  const auto it = std::find_if(entries_.begin(), entries_.end(),
                               [key](const Entry& e) { return e.key == key; });
  if (it == entries_.end()) {
    if (need == Need::kRequired) {
      diag_.error(where_, path_of(key), "missing required key '" + std::string(key) + "'");
    }
    return nullptr;
  }
  diag_.remember(path_of(key), it->value_at);
  return &*it;
}

bool MapReader::map(std::string_view key, Need need, const std::function<void(MapReader&)>& fn) {
  const Entry* entry = lookup(key, need);
  if (entry == nullptr) return false;
  MapReader child(entry->value, path_of(key), entry->value_at, diag_);
  if (child.is_map_) fn(child);
  child.finish();
  return child.is_map_;
}

bool MapReader::list(std::string_view key, Need need,
                     const std::function<void(MapReader&, std::size_t)>& fn,
                     std::size_t min_items) {
  const Entry* entry = lookup(key, need);
  if (entry == nullptr) return false;
  const std::string path = path_of(key);
  if (!entry->value.IsSequence()) {
    diag_.error(entry->value_at, path, "expected a sequence, got " + describe(entry->value));
    return false;
  }
  if (entry->value.size() < min_items) {
    diag_.error(entry->value_at, path,
                "must have at least " + std::to_string(min_items) +
                    (min_items == 1 ? " item" : " items") + ", got " +
                    std::to_string(entry->value.size()));
  }
  std::size_t index = 0;
  for (const auto& item : entry->value) {
    const std::string item_path = path + "[" + std::to_string(index) + "]";
    MapReader child(item, item_path, value_location(item, entry->value_at), diag_);
    if (child.is_map_) fn(child, index);
    child.finish();
    ++index;
  }
  return true;
}

void MapReader::finish() {
  if (finished_) return;
  finished_ = true;
  for (const auto& entry : entries_) {
    if (std::find(known_.begin(), known_.end(), entry.key) != known_.end()) continue;
    diag_.error(entry.key_at, path_of(entry.key), "unknown key" + did_you_mean(entry.key, known_));
  }
}

}  // namespace motion::config
