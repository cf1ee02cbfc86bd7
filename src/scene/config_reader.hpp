#pragma once
// Typed, range-checked reading of one TOML table. Every problem (wrong type, missing value, out
// of range, unknown key with a did-you-mean) is collected with its file, line, key, value and
// limit instead of stopping at the first, and every value read, defaults included, is copied to
// a "resolved" table: the configuration as run, which each run writes beside its results.
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "engine/vec2.hpp"
#include "scene/diagnostics.hpp"

namespace shearbox {

struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;  // min itself is not allowed
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true}; }
  static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false}; }
  static Range between(double lo, double hi) { return {lo, hi, false}; }
  // A grain's radius, m: above 0, and small enough that its mass and inertia stay finite numbers
  // (a radius of 1e200 m passed as positive, then made every energy NaN in the run).
  static Range radius() { return {0.0, kLargestRadius, true}; }
  static constexpr double kLargestRadius = 1e3;
  std::string describe() const;
  bool contains(double v) const;
};

class ConfigTable {
 public:
  ConfigTable(const toml::table& table, std::string path, std::string file, Diagnostics& diagnostics,
              toml::table& resolved);

  double number(const std::string& key, double fallback, Range range = {});
  double required_number(const std::string& key, Range range = {});
  std::int64_t integer(const std::string& key, std::int64_t fallback, Range range = {});
  std::int64_t required_integer(const std::string& key, Range range = {});
  bool boolean(const std::string& key, bool fallback);
  std::string text(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed = {});
  std::string required_text(const std::string& key, const std::vector<std::string>& allowed = {});
  Vec2 vec2(const std::string& key, Vec2 fallback, Range range = {});
  Vec2 required_vec2(const std::string& key, Range range = {});
  std::vector<double> numbers(const std::string& key, std::vector<double> fallback, Range range = {});
  std::vector<std::int64_t> integers(const std::string& key, std::vector<std::int64_t> fallback, Range range = {});
  // An array of exactly `count` strings (count 0: any length).
  std::vector<std::string> texts(const std::string& key, std::size_t count);
  bool has(const std::string& key) const { return table_.contains(key); }

  std::optional<ConfigTable> table(const std::string& key);
  std::vector<ConfigTable> tables(const std::string& key);  // an array of tables
  // A table whose keys are free names (e.g. body -> velocity); the caller reads each key.
  std::vector<std::string> keys() const;

  // Reports the keys of this table that nothing asked for. Call once all reading is done.
  void finish();

  void error(const std::string& key, const std::string& message);
  const std::string& path() const { return path_; }
  std::int64_t line_of(const std::string& key) const;

 private:
  std::string key_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const toml::node* fetch(const std::string& key);
  template <class T>
  void resolve(const std::string& key, T value) {
    resolved_.insert_or_assign(key, value);
  }
  std::optional<double> as_number(const std::string& key, const toml::node& node, Range range);

  const toml::table& table_;
  std::string path_;
  std::string file_;
  Diagnostics& diagnostics_;
  toml::table& resolved_;
  std::set<std::string> asked_;
};

}  // namespace shearbox
