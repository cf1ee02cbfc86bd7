#pragma once
// Reading any configuration: a general scene, or a scenario (the shear box) that builds its
// scene from a few dimensions. Every problem is collected and thrown together as a ConfigError.
#include <filesystem>
#include <string>
#include <vector>

#include "scenarios/shear_box/shear_box.hpp"
#include "scene/scene.hpp"

namespace shearbox {

// Reads a general scene (docs/scene-format.md).
Scene load_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides);

// Reads a shear-box configuration file (docs/scene-format.md, [shear_box]) with --set overrides:
// its spec, the scene it builds and any warnings.
ShearBoxScene load_shear_box(const std::filesystem::path& file, const std::vector<std::string>& overrides);

// The configuration's name, simulation.name or else the file's name without .toml, with the
// overrides applied: its results' default folder, results/<name>/ (a series: <name>-sweep/).
std::string configuration_name(const std::filesystem::path& file, const std::vector<std::string>& overrides);

// True when the file describes the shear-box scenario (it has a [shear_box] table).
bool is_shear_box_config(const std::filesystem::path& file);

}  // namespace shearbox
