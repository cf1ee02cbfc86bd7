#pragma once
// A scene: everything the engine needs to run a system (grains, walls, materials and contact
// laws, step and gravity, stages with wall velocities) and what to record. Built from a TOML file
// (docs/scene-format.md) by the readers below; scenarios such as the shear box build one too.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "engine/contact_law.hpp"
#include "engine/grains.hpp"
#include "engine/guards.hpp"
#include "engine/walls.hpp"
#include "engine/world.hpp"
#include "scene/config_reader.hpp"

namespace shearbox {

struct Material {
  std::string name;
  double density = 0.0;  // kg/m^3; grains use it, walls ignore it
  std::int64_t line = 0; // of its [[materials]] table, for messages
};

// Where a run of grains came from ([[grains]] table k), for messages about grains given by hand.
struct GrainSource {
  std::size_t first = 0;  // index of its first grain
  std::string key;        // "grains[1]"
  std::int64_t line = 0;
};

struct Stage {
  std::string name;
  double duration = 0.0;                 // s
  std::map<std::string, Vec2> velocity;  // wall body -> velocity during this stage, m/s
};

struct RecordSettings {
  double interval = 0.01;                 // s between rows of the time series
  std::vector<std::uint32_t> track;       // grain ids whose trajectories are written
  std::uint64_t checkpoint_every = 0;     // steps between checkpoints (0: only on SIGINT/SIGTERM)
};

struct Scene {
  std::string name;                       // results go to results/<name>/ by default
  std::filesystem::path source;           // the file it came from
  std::int64_t time_step_line = 0;        // line of simulation.time_step, for the stability message
  bool run_beyond_stability_limit = false; // integrator.stability_limit = "warn": run it, say so
  std::uint64_t seed = 1;
  int threads = 0;                        // 0: all cores
  std::vector<Material> materials;
  ContactLawTable laws;
  Grains grains;
  std::vector<GrainSource> grain_sources; // ascending by first; empty for generated scenes
  Walls walls;
  std::vector<std::string> wall_body;     // per wall: the rigid body it moves with
  WorldSettings settings;
  std::vector<Stage> stages;
  RecordSettings record;
  GuardSettings guards;                   // [guards]; the domain as given, see resolved_guards
  bool guard_domain_given = false;        // false: resolved_guards derives the domain
  toml::table resolved;                   // the configuration as run, defaults filled in
};

// Readers of the sections shared by every scene. Each reports its problems to the table's
// diagnostics and leaves a usable (if wrong) value so that reading can go on.
void read_simulation(ConfigTable& root, Scene& scene);
void read_materials(ConfigTable& root, Scene& scene);
// Index of the material named `name`, or nullopt when no [[materials]] table defines it.
std::optional<std::uint32_t> find_material(const Scene& scene, const std::string& name);
// The same, or reports an error at `key` of `table` (with the nearest known name) and returns 0.
std::uint32_t material_by_name(const Scene& scene, ConfigTable& table, const std::string& key, const std::string& name);
// material_by_name() of the text at `key`.
std::uint32_t material_index(const Scene& scene, ConfigTable& table, const std::string& key);
void read_grains(ConfigTable& root, Scene& scene);
void read_walls(ConfigTable& root, Scene& scene);
void read_stages(ConfigTable& root, Scene& scene);
void read_record(ConfigTable& root, Scene& scene);
// [guards] (read by read_simulation): max_overlap_fraction, domain = [x0, y0, x1, y1] (absent or []:
// derived), check_every.
void read_guards(ConfigTable& root, Scene& scene);
// The guards of a run: the domain as given, or the bounding box of the walls (at the start and at
// the end of every stage, moved by the stages' velocities) and of the grains, grown on each side by
// 10 % of its larger side or 10 largest grain diameters, whichever is more (no bounds when the scene
// has neither walls nor grains).
GuardSettings resolved_guards(const Scene& scene);

// Checks that need the whole scene: overlapping grains given by hand, zero-length walls, bodies
// that stages name but no wall has.
void check_scene(const Scene& scene, Diagnostics& diagnostics);

}  // namespace shearbox
