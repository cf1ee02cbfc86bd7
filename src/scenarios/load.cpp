#include "scenarios/load.hpp"

#include "scene/config_file.hpp"

namespace shearbox {

Scene load_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  toml::table table = parse_config_file(file);
  Diagnostics d;
  for (const std::string& o : overrides) apply_override(table, o, d);
  if (!d.empty()) throw ConfigError(d);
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

bool is_shear_box_config(const std::filesystem::path& file) {
  const toml::table table = parse_config_file(file);
  return table.contains("shear_box");
}

}  // namespace shearbox
