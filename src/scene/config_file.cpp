#include "scene/config_file.hpp"

#include <fmt/format.h>

namespace shearbox {

toml::table parse_config_file(const std::filesystem::path& file) {
  Diagnostics d;
  if (!std::filesystem::exists(file)) {
    d.add({file.string(), 0, "", "no such file"});
    throw ConfigError(d);
  }
  if (std::filesystem::is_directory(file)) {
    d.add({file.string(), 0, "", "is a folder, not a configuration file (TOML)"});
    throw ConfigError(d);
  }
  try {
    return toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    d.add({file.string(), e.source().begin.line, "", fmt::format("not valid TOML: {}", e.description())});
    throw ConfigError(d);
  }
}

void apply_override(toml::table& root, const std::string& assignment, Diagnostics& d) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    d.add({"--set", 0, assignment, "must have the form section.key=value"});
    return;
  }
  const std::string path = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  // Walk to the parent, creating tables as needed.
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const auto dot = path.find('.', start);
    parts.push_back(path.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  toml::node* node = &root;
  for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
    if (auto* t = node->as_table()) {
      if (!t->contains(parts[k])) t->insert(parts[k], toml::table{});
      node = t->get(parts[k]);
    } else if (auto* a = node->as_array()) {
      char* end = nullptr;
      const long index = std::strtol(parts[k].c_str(), &end, 10);
      if (*end != '\0' || index < 0 || std::size_t(index) >= a->size()) {
        d.add({"--set", 0, path, fmt::format("'{}' must be an index from 0 to {}", parts[k], a->size() - 1)});
        return;
      }
      node = a->get(std::size_t(index));
    } else {
      d.add({"--set", 0, path, fmt::format("'{}' is a value, not a table", parts[k])});
      return;
    }
  }
  auto* parent = node->as_table();
  if (!parent) {
    d.add({"--set", 0, path, "does not name a key of a table"});
    return;
  }
  // The value is parsed as if it stood on the line of the key it replaces (or of its table), with
  // "--set ..." as its source, so that a problem with it names that line and the override.
  const toml::node* old = parent->get(parts.back());
  const auto line = (old ? old->source() : parent->source()).begin.line;
  const std::string source = "--set " + assignment;
  toml::table parsed;
  const std::string before(line > 1 ? std::size_t(line - 1) : 0, '\n');
  try {
    parsed = toml::parse(before + "value = " + text, std::string_view(source));
  } catch (const toml::parse_error&) {
    try {  // a bare word: a string
      parsed = toml::parse(before + "value = '" + text + "'", std::string_view(source));
    } catch (const toml::parse_error&) {
      parsed = toml::table{{"value", text}};
    }
  }
  parsed.get("value")->visit([&](auto&& value) { parent->insert_or_assign(parts.back(), std::move(value)); });
}

}  // namespace shearbox
