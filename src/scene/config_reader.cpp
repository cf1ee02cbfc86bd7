#include "scene/config_reader.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <fmt/format.h>

namespace shearbox {
namespace {
std::string show(const toml::node& node) {
  std::ostringstream out;
  if (const auto* s = node.as_string()) return "\"" + s->get() + "\"";
  if (const auto* f = node.as_floating_point()) return fmt::format("{}", f->get());  // shortest exact
  node.visit([&](auto&& n) { out << n; });
  return out.str();
}
const char* type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    default: return "a date or time";
  }
}
}  // namespace

std::string Range::describe() const {
  const bool lo = std::isfinite(min), hi = std::isfinite(max);
  if (lo && hi && min_open) return fmt::format("greater than {:g} and at most {:g}", min, max);
  if (lo && hi) return fmt::format("between {:g} and {:g}", min, max);
  if (lo) return fmt::format("{} {:g}", min_open ? "greater than" : "at least", min);
  if (hi) return fmt::format("at most {:g}", max);
  return "finite";
}

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (min_open ? !(v > min) : !(v >= min)) return false;
  return v <= max;
}

ConfigTable::ConfigTable(const toml::table& table, std::string path, std::string file, Diagnostics& diagnostics,
                         toml::table& resolved)
    : table_(table), path_(std::move(path)), file_(std::move(file)), diagnostics_(diagnostics), resolved_(resolved) {}

// The node of `key`, or of the array `key` is an element of ("region[2]").
static const toml::node* node_of(const toml::table& table, const std::string& key) {
  if (const toml::node* n = table.get(key)) return n;
  return table.get(key.substr(0, key.find('[')));
}

std::int64_t ConfigTable::line_of(const std::string& key) const {
  if (const toml::node* n = node_of(table_, key)) return n->source().begin.line;
  return table_.source().begin.line;
}

// The --set that gave a node: its own source (apply_override makes "--set ..." a value's source),
// or, for a table the override made to hold its value, that of a value within.
static const std::string* override_of(const toml::node& n) {
  const auto& source = n.source().path;
  if (source) return source->starts_with("--set ") ? source.get() : nullptr;  // from the file
  if (const auto* t = n.as_table())
    for (auto&& [k, child] : *t)
      if (const std::string* s = override_of(child)) return s;
  return nullptr;
}

void ConfigTable::error(const std::string& key, const std::string& message) {
  // A value given on the command line says so.
  std::string from;
  if (const toml::node* n = node_of(table_, key))
    if (const std::string* source = override_of(*n)) from = " (given by " + *source + ")";
  diagnostics_.add({file_, line_of(key), key_path(key), message + from});
}

const toml::node* ConfigTable::fetch(const std::string& key) {
  asked_.insert(key);
  return table_.get(key);
}

std::optional<double> ConfigTable::as_number(const std::string& key, const toml::node& node, Range range) {
  std::optional<double> v;
  if (const auto* f = node.as_floating_point()) v = f->get();
  if (const auto* i = node.as_integer()) v = double(i->get());
  if (!v) {
    error(key, fmt::format("must be a number, got {} ({})", type_name(node), show(node)));
    return std::nullopt;
  }
  if (!range.contains(*v)) {
    error(key, fmt::format("is {}, must be {}", show(node), range.describe()));
    return std::nullopt;
  }
  return v;
}

double ConfigTable::number(const std::string& key, double fallback, Range range) {
  double value = fallback;
  if (const toml::node* n = fetch(key))
    if (auto v = as_number(key, *n, range)) value = *v;
  resolve(key, value);
  return value;
}

double ConfigTable::required_number(const std::string& key, Range range) {
  if (!table_.contains(key)) {
    asked_.insert(key);
    error(key, fmt::format("is missing: a number {} is required", range.describe()));
    return std::isfinite(range.min) ? range.min + (range.min_open ? 1.0 : 0.0) : 0.0;
  }
  return number(key, 0.0, range);
}

std::int64_t ConfigTable::integer(const std::string& key, std::int64_t fallback, Range range) {
  std::int64_t value = fallback;
  if (const toml::node* n = fetch(key)) {
    if (const auto* i = n->as_integer()) {
      if (range.contains(double(i->get())))
        value = i->get();
      else
        error(key, fmt::format("is {}, must be {}", i->get(), range.describe()));
    } else {
      error(key, fmt::format("must be an integer, got {} ({})", type_name(*n), show(*n)));
    }
  }
  resolve(key, value);
  return value;
}

std::int64_t ConfigTable::required_integer(const std::string& key, Range range) {
  if (!table_.contains(key)) {
    asked_.insert(key);
    error(key, fmt::format("is missing: an integer {} is required", range.describe()));
    return std::isfinite(range.min) ? std::int64_t(range.min) + 1 : 0;
  }
  return integer(key, 0, range);
}

bool ConfigTable::boolean(const std::string& key, bool fallback) {
  bool value = fallback;
  if (const toml::node* n = fetch(key)) {
    if (const auto* b = n->as_boolean())
      value = b->get();
    else
      error(key, fmt::format("must be true or false, got {} ({})", type_name(*n), show(*n)));
  }
  resolve(key, value);
  return value;
}

std::string ConfigTable::text(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed) {
  std::string value = fallback;
  if (const toml::node* n = fetch(key)) {
    if (const auto* s = n->as_string()) {
      value = s->get();
      if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + ("\"" + a + "\"");
        const std::string near = closest_name(value, allowed);
        error(key, fmt::format("is \"{}\", must be one of {}{}", value, list,
                               near.empty() ? "" : fmt::format(" (did you mean \"{}\"?)", near)));
        value = fallback;
      }
    } else {
      error(key, fmt::format("must be a string, got {} ({})", type_name(*n), show(*n)));
    }
  }
  resolve(key, value);
  return value;
}

std::string ConfigTable::required_text(const std::string& key, const std::vector<std::string>& allowed) {
  if (!table_.contains(key)) {
    asked_.insert(key);
    error(key, "is missing: a string is required");
    return allowed.empty() ? std::string{} : allowed.front();
  }
  return text(key, allowed.empty() ? std::string{} : allowed.front(), allowed);
}

std::vector<double> ConfigTable::numbers(const std::string& key, std::vector<double> fallback, Range range) {
  std::vector<double> value = fallback;
  if (const toml::node* n = fetch(key)) {
    if (const auto* a = n->as_array()) {
      value.clear();
      for (std::size_t k = 0; k < a->size(); ++k) {
        const toml::node& item = *a->get(k);
        if (auto v = as_number(fmt::format("{}[{}]", key, k), item, range)) value.push_back(*v);
      }
    } else {
      error(key, fmt::format("must be an array of numbers, got {} ({})", type_name(*n), show(*n)));
    }
  }
  toml::array out;
  for (double v : value) out.push_back(v);
  resolve(key, out);
  return value;
}

std::vector<std::int64_t> ConfigTable::integers(const std::string& key, std::vector<std::int64_t> fallback, Range range) {
  std::vector<std::int64_t> value = fallback;
  if (const toml::node* n = fetch(key)) {
    if (const auto* a = n->as_array()) {
      value.clear();
      for (std::size_t k = 0; k < a->size(); ++k) {
        const auto* i = a->get(k)->as_integer();
        if (!i || !range.contains(double(i->get())))
          error(fmt::format("{}[{}]", key, k), fmt::format("is {}, must be an integer {}", show(*a->get(k)), range.describe()));
        else
          value.push_back(i->get());
      }
    } else {
      error(key, fmt::format("must be an array of integers, got {} ({})", type_name(*n), show(*n)));
    }
  }
  toml::array out;
  for (auto v : value) out.push_back(v);
  resolve(key, out);
  return value;
}

std::vector<std::string> ConfigTable::texts(const std::string& key, std::size_t count) {
  std::vector<std::string> value;
  const toml::node* n = fetch(key);
  const auto* a = n ? n->as_array() : nullptr;
  bool ok = a && (count == 0 || a->size() == count);
  if (ok)
    for (std::size_t k = 0; k < a->size(); ++k) {
      const auto* s = a->get(k)->as_string();
      if (!s) {
        ok = false;
        break;
      }
      value.push_back(s->get());
    }
  if (!ok) {
    const std::string want = count ? fmt::format("an array of {} strings", count) : "an array of strings";
    error(key, n ? fmt::format("must be {}, got {}", want, show(*n)) : fmt::format("is missing: {} is required", want));
    value.assign(count, std::string{});
  }
  toml::array out;
  for (const auto& v : value) out.push_back(v);
  resolve(key, out);
  return value;
}

Vec2 ConfigTable::vec2(const std::string& key, Vec2 fallback, Range range) {
  if (!table_.contains(key)) {
    asked_.insert(key);
    resolve(key, toml::array{fallback.x, fallback.y});
    return fallback;
  }
  const toml::node* n = fetch(key);
  const auto* a = n->as_array();
  if (!a || a->size() != 2) {
    error(key, fmt::format("must be a pair of numbers [x, y], got {}", show(*n)));
    resolve(key, toml::array{fallback.x, fallback.y});
    return fallback;
  }
  Vec2 v = fallback;
  if (auto x = as_number(key + "[0]", *a->get(0), range)) v.x = *x;
  if (auto y = as_number(key + "[1]", *a->get(1), range)) v.y = *y;
  resolve(key, toml::array{v.x, v.y});
  return v;
}

Vec2 ConfigTable::required_vec2(const std::string& key, Range range) {
  if (!table_.contains(key)) {
    asked_.insert(key);
    error(key, "is missing: a pair of numbers [x, y] is required");
    return {};
  }
  return vec2(key, {}, range);
}

std::optional<ConfigTable> ConfigTable::table(const std::string& key) {
  const toml::node* n = fetch(key);
  if (!n) {
    // Absent: read defaults from an empty table so that the resolved config still lists them.
    static const toml::table empty;
    auto [it, inserted] = resolved_.insert_or_assign(key, toml::table{});
    return ConfigTable(empty, key_path(key), file_, diagnostics_, *it->second.as_table());
  }
  if (!n->is_table()) {
    error(key, fmt::format("must be a table ([{}]), got {}", key_path(key), type_name(*n)));
    return std::nullopt;
  }
  auto [it, inserted] = resolved_.insert_or_assign(key, toml::table{});
  return ConfigTable(*n->as_table(), key_path(key), file_, diagnostics_, *it->second.as_table());
}

std::vector<ConfigTable> ConfigTable::tables(const std::string& key) {
  std::vector<ConfigTable> out;
  const toml::node* n = fetch(key);
  if (!n) return out;
  const auto* a = n->as_array();
  if (!a || !a->is_array_of_tables()) {
    error(key, fmt::format("must be an array of tables ([[{}]]), got {}", key_path(key), type_name(*n)));
    return out;
  }
  auto [it, inserted] = resolved_.insert_or_assign(key, toml::array{});
  toml::array& resolved_array = *it->second.as_array();
  for (std::size_t k = 0; k < a->size(); ++k) resolved_array.push_back(toml::table{});
  for (std::size_t k = 0; k < a->size(); ++k)
    out.emplace_back(*a->get(k)->as_table(), fmt::format("{}[{}]", key_path(key), k), file_, diagnostics_,
                     *resolved_array.get(k)->as_table());
  return out;
}

std::vector<std::string> ConfigTable::keys() const {
  std::vector<std::string> out;
  for (auto&& [k, v] : table_) out.emplace_back(k.str());
  return out;
}

void ConfigTable::finish() {
  const std::vector<std::string> known(asked_.begin(), asked_.end());
  for (auto&& [k, v] : table_) {
    const std::string key(k.str());
    if (asked_.count(key)) continue;
    const std::string near = closest_name(key, known);
    error(key, "is not a known key" + (near.empty() ? std::string(" here") : " (did you mean '" + near + "'?)"));
  }
}

}  // namespace shearbox
