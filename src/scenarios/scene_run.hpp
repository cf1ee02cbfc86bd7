#pragma once
// Runs a general scene (any grains and walls, stage by stage) and records what it asks for:
// walls.csv (every wall's force), trajectories.csv (the tracked grains), energy.csv (the energy
// budget) and summary.json.
#include <filesystem>

#include "engine/stability.hpp"
#include "scene/scene.hpp"

namespace shearbox {

struct RunOptions {
  std::filesystem::path out;
  bool force = false;  // replace a non-empty output folder
  bool quiet = false;  // no progress output
  int parallel_runs = 0;  // a series (--seeds, sweep): how many runs at once, one thread each (0: one a core)
};

struct RunResult {
  std::filesystem::path out;
  std::uint64_t steps = 0;
  double wall_time_s = 0.0;
  double particle_steps_per_second = 0.0;
  // Of the wall time: the neighbour rebuilds, and the recording between the steps (summary.json's
  // neighbor_rebuild_wall_time_s and recording_wall_time_s).
  double rebuild_wall_time_s = 0.0;
  double recording_wall_time_s = 0.0;
};

class ByteReader;
// With `resume` (the rest of a checkpoint's payload, scenarios/checkpoint.hpp), continues the run
// saved in options.out instead of starting one.
RunResult run_scene(const Scene& scene, const RunOptions& options, ByteReader* resume = nullptr);

// What every run does before its world is built: the step checked against the stability limit
// (refused, or warned with stability_limit = "warn"), and, unless it resumes, the output folder
// made ready and the configuration as run written into it (config.toml).
StabilityReport begin_run(const Scene& scene, const RunOptions& options, bool resuming);

}  // namespace shearbox
