#include "scenarios/load.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "scene/config_file.hpp"

namespace shearbox {
namespace {

// The file parsed, with the --set overrides applied: a bad override stops here.
toml::table open_config(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  toml::table table = parse_config_file(file);
  Diagnostics d;
  for (const std::string& o : overrides) apply_override(table, o, d);
  if (!d.empty()) throw ConfigError(d);
  return table;
}

}  // namespace

Scene load_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  toml::table table = open_config(file, overrides);
  Diagnostics d;
  Scene scene;
  scene.source = file;
  scene.name = file.stem().string();
  ConfigTable root(table, "", file.string(), d, scene.resolved);
  read_simulation(root, scene);
  read_materials(root, scene);
  read_walls(root, scene);
  read_grains(root, scene);
  read_stages(root, scene);
  read_record(root, scene);
  root.finish();
  if (scene.stages.empty()) root.error("stages", "is missing: at least one [[stages]] table (duration) is required");
  if (d.empty()) check_scene(scene, d);
  if (!d.empty()) throw ConfigError(d);
  return scene;
}

ShearBoxScene load_shear_box(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  toml::table table = open_config(file, overrides);
  Diagnostics d;
  ShearBoxScene out;
  Scene& scene = out.scene;
  scene.source = file;
  scene.name = file.stem().string();
  ConfigTable root(table, "", file.string(), d, scene.resolved);
  read_simulation(root, scene);
  read_materials(root, scene);
  auto box = root.table("shear_box");
  if (!box) throw ConfigError(d);  // not a table ([[shear_box]], a number...): the error is in d
  out.spec = read_shear_box(*box);
  if (d.empty() && out.spec.lid.mode != LidSpec::Mode::none && out.spec.lid.scale_stiffness)
    scale_for_load(out.spec, scene);
  if (!scene.materials.empty()) {
    material_by_name(scene, *box, "grain_material", out.spec.grain_material);
    material_by_name(scene, *box, "wall_material", out.spec.wall_material);
  }
  if (d.empty()) out.walls = build_shear_box(out.spec, scene, *box);
  box->finish();
  root.finish();
  if (d.empty()) check_scene(scene, d);
  if (!d.empty()) throw ConfigError(d);
  // A reduced run (a shorter shear by --set) keeps the full run's snapshot list: its snapshots
  // beyond the shear are left out, and said so rather than refused.
  std::vector<std::string> beyond;
  for (double at : out.spec.snapshot_at)
    if (!out.spec.shear_reaches(at)) beyond.push_back(fmt::format("{:g}", at));
  if (!beyond.empty())
    out.warnings.push_back(fmt::format("{}: warning: shear_box.record.snapshots_at: {} m {} beyond shear_box.shear_distance, "
                                       "{:g} m: no snapshot is taken there",
                                       file.string(), fmt::join(beyond, ", "), beyond.size() == 1 ? "is" : "are",
                                       out.spec.shear_distance));
  return out;
}

std::string configuration_name(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  const toml::table table = open_config(file, overrides);
  if (const auto name = table["simulation"]["name"].value<std::string>()) return *name;
  return file.stem().string();
}

bool is_shear_box_config(const std::filesystem::path& file) {
  const toml::table table = parse_config_file(file);
  return table.contains("shear_box");
}

}  // namespace shearbox
