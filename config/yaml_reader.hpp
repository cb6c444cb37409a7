#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "config/errors.hpp"

namespace motion::config {

/// Generic, schema-free helpers for reading YAML into plain structs while collecting every
/// error with its place. A schema section is a function that takes a MapReader and asks for
/// its keys one by one; whatever it never asked for is an unknown key. Not RT-safe.

/// 1-based place in the source, as editors show it.
struct Location {
  int line = 1;
  int column = 1;
};

/// yaml-cpp marks are 0-based; a null mark (a node built in memory) becomes 1:1.
Location location_of(const YAML::Mark& mark);

/// Whether a key must be present.
enum class Need { kOptional, kRequired };

/// Every error of one load, and where each value was read so cross-checks can point at it.
class Diagnostics {
 public:
  explicit Diagnostics(std::string file) : file_(std::move(file)) {}

  void error(Location where, std::string key, std::string reason);
  /// Records that the value at `path` (dotted, e.g. "axes[1].name") is at `where`.
  void remember(const std::string& path, Location where);
  /// Where `path` was read, else where its nearest recorded parent was, else 1:1: a default
  /// value that fails a cross-check is reported at the section that left it out.
  Location where(std::string_view path) const;
  /// True if an error was reported at `path` or inside it, so a cross-check can stay quiet
  /// about a value that is already known to be wrong or missing.
  bool failed(std::string_view path) const;

  bool ok() const noexcept { return errors_.empty(); }
  const std::string& file() const noexcept { return file_; }
  const std::vector<ConfigError>& errors() const noexcept { return errors_; }
  /// The errors in source order (line, then column); equal places keep their report order.
  std::vector<ConfigError> sorted_errors() const;

 private:
  std::string file_;
  std::vector<ConfigError> errors_;
  std::unordered_map<std::string, Location> locations_;
};

/// A value check: nullopt if fine, else the reason ("must be in [1, 99], got 120").
template <class T>
using Check = std::function<std::optional<std::string>(const T&)>;

/// Shortest text that reads back as the same double ("0.1", "1e-06", "125").
std::string format_number(double value);
std::string format_number(std::int64_t value);
inline std::string format_number(int value) { return format_number(std::int64_t{value}); }

template <class T>
Check<T> in_range(T lo, T hi) {
  return [lo, hi](const T& v) -> std::optional<std::string> {
    if (v >= lo && v <= hi) return std::nullopt;
    return "must be in [" + format_number(lo) + ", " + format_number(hi) + "], got " +
           format_number(v);
  };
}

template <class T>
Check<T> at_least(T lo) {
  return [lo](const T& v) -> std::optional<std::string> {
    if (v >= lo) return std::nullopt;
    return "must be >= " + format_number(lo) + ", got " + format_number(v);
  };
}

Check<double> positive();
Check<double> non_negative();
Check<std::string> non_empty();
/// The value must be one of `allowed`; the reason lists them and suggests the nearest.
Check<std::string> one_of(std::vector<std::string> allowed);
/// A sequence with at least `n` items.
template <class T>
Check<std::vector<T>> min_items(std::size_t n) {
  return [n](const std::vector<T>& v) -> std::optional<std::string> {
    if (v.size() >= n) return std::nullopt;
    return "must have at least " + std::to_string(n) + (n == 1 ? " item" : " items") + ", got " +
           std::to_string(v.size());
  };
}

/// Short description of what a node is, for "expected X, got Y" ("a string 'abc'", "a map").
std::string describe(const YAML::Node& node);

/// Converts one node into a typed value, reporting at `where` under `path` when it cannot.
/// Numbers must be plain (unquoted) scalars and finite; integers must be written as integers;
/// booleans are true/false. Sequences convert item by item, each item's place remembered.
bool read_node(const YAML::Node& node, Location where, const std::string& path, bool& out,
               Diagnostics& diag);
bool read_node(const YAML::Node& node, Location where, const std::string& path, int& out,
               Diagnostics& diag);
bool read_node(const YAML::Node& node, Location where, const std::string& path, std::int64_t& out,
               Diagnostics& diag);
bool read_node(const YAML::Node& node, Location where, const std::string& path, double& out,
               Diagnostics& diag);
bool read_node(const YAML::Node& node, Location where, const std::string& path, std::string& out,
               Diagnostics& diag);

/// Where a node's errors belong: its own mark, or `fallback` when it has none (a null value
/// such as `key:` with nothing after it is marked at the next token, not at the key).
Location value_location(const YAML::Node& node, Location fallback);

template <class T>
bool read_node(const YAML::Node& node, Location where, const std::string& path, std::vector<T>& out,
               Diagnostics& diag) {
  if (!node.IsSequence()) {
    diag.error(where, path, "expected a sequence, got " + describe(node));
    return false;
  }
  std::vector<T> items;
  items.reserve(node.size());
  bool ok = true;
  std::size_t index = 0;
  for (const auto& item : node) {
    const std::string item_path = path + "[" + std::to_string(index++) + "]";
    const Location item_where = value_location(item, where);
    diag.remember(item_path, item_where);
    T value{};
    ok = read_node(item, item_where, item_path, value, diag) && ok;
    items.push_back(std::move(value));
  }
  if (ok) out = std::move(items);
  return ok;
}

/// Reads one YAML map at `path` ("" for the document root). On construction it checks the
/// node is a map, that every key is a plain string, and that no key appears twice (yaml-cpp
/// keeps both silently); each read then marks its key as known. finish() reports the keys no
/// read asked for, with the nearest known key as a suggestion.
class MapReader {
 public:
  MapReader(const YAML::Node& node, std::string path, Location where, Diagnostics& diag);

  MapReader(const MapReader&) = delete;
  MapReader& operator=(const MapReader&) = delete;

  /// Present and valid: stored in `out`, true. Missing: error, false. Invalid: error, false,
  /// `out` unchanged.
  template <class T>
  bool required(std::string_view key, T& out, const Check<T>& check = {}) {
    return read(key, Need::kRequired, out, check);
  }
  /// As required(), but a missing key is no error: `out` keeps its default, false.
  template <class T>
  bool optional(std::string_view key, T& out, const Check<T>& check = {}) {
    return read(key, Need::kOptional, out, check);
  }

  /// required() or optional(), as `need` says.
  template <class T>
  bool read(std::string_view key, Need need, T& out, const Check<T>& check = {}) {
    const Entry* entry = lookup(key, need);
    if (entry == nullptr) return false;
    const std::string path = path_of(key);
    T value{};
    if (!read_node(entry->value, entry->value_at, path, value, diag_)) return false;
    if (check) {
      if (auto why = check(value)) {
        diag_.error(entry->value_at, path, *why);
        return false;
      }
    }
    out = std::move(value);
    return true;
  }

  /// A nested map: `fn` reads it, then its unknown keys are reported. A null value (the key
  /// with nothing under it) reads as an empty map. True if the map was there.
  bool map(std::string_view key, Need need, const std::function<void(MapReader&)>& fn);
  /// A sequence of maps: `fn(item, index)` reads each item. True if the sequence was there.
  bool list(std::string_view key, Need need, const std::function<void(MapReader&, std::size_t)>& fn,
            std::size_t min_items = 0);

  bool has(std::string_view key) const;
  /// Reports every key that no read asked for. Called by map()/list() for nested maps; call
  /// it yourself for a reader you construct.
  void finish();

  std::string path_of(std::string_view key) const;
  const std::string& path() const noexcept { return path_; }
  Location location() const noexcept { return where_; }
  Diagnostics& diagnostics() noexcept { return diag_; }

 private:
  struct Entry {
    std::string key;
    YAML::Node value;
    Location key_at;
    Location value_at;
  };

  /// Marks `key` known; reports it missing if required and absent.
  const Entry* lookup(std::string_view key, Need need);

  std::string path_;
  Location where_;
  Diagnostics& diag_;
  bool is_map_ = false;
  bool finished_ = false;
  std::vector<Entry> entries_;      ///< first occurrence of each key, in source order
  std::vector<std::string> known_;  ///< every key a read asked for
};

}  // namespace motion::config
