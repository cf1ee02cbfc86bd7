#pragma once
// Reading a configuration file: TOML syntax errors become problems with their line, and
// `--set section.key=value` overrides are applied before anything reads the table.
#include <filesystem>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "scene/diagnostics.hpp"

namespace shearbox {

// Parses the file; throws ConfigError (with the line) if it cannot be read or is not TOML.
toml::table parse_config_file(const std::filesystem::path& file);

// Applies "a.b.c=value" (value in TOML syntax; a bare word is taken as a string). Array-of-tables
// elements are addressed by index: "grains.0.count=500". Problems go to `diagnostics`.
void apply_override(toml::table& root, const std::string& assignment, Diagnostics& diagnostics);

}  // namespace shearbox
