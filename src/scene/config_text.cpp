#include "scene/config_text.hpp"

#include <sstream>
#include <string_view>

#include <fmt/format.h>

namespace shearbox {
namespace {

bool bare_key(std::string_view key) {
  if (key.empty()) return false;
  for (char c : key)
    if (!((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-'))
      return false;
  return true;
}

// A key as TOML reads it back: bare where it can be, else a basic string.
std::string key_text(std::string_view key) {
  if (bare_key(key)) return std::string(key);
  std::string out = "\"";
  for (char c : key) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      out += fmt::format("\\u{:04X}", static_cast<unsigned char>(c));
    } else {
      out += c;
    }
  }
  return out + '"';
}

std::string float_text(double v) {
  std::string s = fmt::format("{}", v);  // shortest round trip; "inf", "-inf", "nan" as TOML spells them
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // 3 is an integer in TOML, 3.0 a float
  return s;
}

void write_value(std::string& out, const toml::node& node);

void write_inline_table(std::string& out, const toml::table& table) {
  out += "{ ";
  bool first = true;
  for (auto&& [key, node] : table) {
    if (!first) out += ", ";
    first = false;
    out += key_text(key.str()) + " = ";
    write_value(out, node);
  }
  out += first ? "}" : " }";
}

void write_value(std::string& out, const toml::node& node) {
  if (const auto* f = node.as_floating_point()) {
    out += float_text(f->get());
  } else if (const auto* a = node.as_array()) {
    out += "[";
    for (std::size_t k = 0; k < a->size(); ++k) {
      out += k ? ", " : " ";
      write_value(out, *a->get(k));
    }
    out += a->empty() ? "]" : " ]";
  } else if (const auto* t = node.as_table()) {
    write_inline_table(out, *t);
  } else {
    std::ostringstream text;
    node.visit([&](const auto& value) { text << value; });
    out += text.str();
  }
}

// The table's own values first (a header would claim them), then its tables, then its arrays of
// tables, each under its full dotted name.
void write_table(std::string& out, const std::string& path, const toml::table& table) {
  for (auto&& [key, node] : table)
    if (!node.is_table() && !node.is_array_of_tables()) {
      out += key_text(key.str()) + " = ";
      write_value(out, node);
      out += '\n';
    }
  for (auto&& [key, node] : table)
    if (const auto* t = node.as_table()) {
      const std::string name = path.empty() ? key_text(key.str()) : path + '.' + key_text(key.str());
      out += (out.empty() ? "[" : "\n[") + name + "]\n";
      write_table(out, name, *t);
    }
  for (auto&& [key, node] : table)
    if (node.is_array_of_tables()) {
      const std::string name = path.empty() ? key_text(key.str()) : path + '.' + key_text(key.str());
      for (const toml::node& element : *node.as_array()) {
        out += (out.empty() ? "[[" : "\n[[") + name + "]]\n";
        write_table(out, name, *element.as_table());
      }
    }
}

}  // namespace

std::string config_text(const toml::table& table) {
  std::string out;
  write_table(out, "", table);
  return out;
}

}  // namespace shearbox
