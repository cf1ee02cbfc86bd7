#include "scenarios/world_setup.hpp"

#include <cmath>
#include <cstdio>
#include <omp.h>

#include "engine/memory_reuse.hpp"

namespace shearbox {

namespace {
StabilityReport refuse_beyond_limit(const Scene& scene) {
  const StabilityReport rep = stability_limits(scene.grains, scene.walls, scene.laws, scene.settings);
  if (!rep.stable && !scene.run_beyond_stability_limit) {
    Diagnostics d;
    d.add({scene.source.string(), scene.time_step_line, "simulation.time_step",
           "is beyond the stability limit of the integrator: " + rep.explanation +
               " (integrator.stability_limit = \"warn\" runs it anyway)"});
    throw ConfigError(d);
  }
  return rep;
}
}  // namespace

StabilityReport check_time_step(const Scene& scene) {
  const StabilityReport rep = refuse_beyond_limit(scene);
  if (!rep.stable)
    std::fprintf(stderr, "%s: warning: simulation.time_step is beyond the stability limit, run as asked "
                         "(integrator.stability_limit = \"warn\"): %s\n",
                 scene.source.string().c_str(), rep.explanation.c_str());
  return rep;
}

namespace {
bool threads_fixed = false;  // set_threads() was given a count
}  // namespace

World make_world(const Scene& scene) {
  refuse_beyond_limit(scene);
  WorldSettings settings = scene.settings;
  settings.adapt_threads = !threads_fixed;
  keep_freed_memory_for_reuse(scene.grains.size());  // the rebuilds' arrays reused, not faulted in again
  return World(scene.grains, scene.walls, scene.laws, settings);
}

void apply_stage(World& world, const Scene& scene, const Stage& stage) {
  for (std::size_t w = 0; w < world.walls().size(); ++w) {
    const auto it = stage.velocity.find(scene.wall_body[w]);
    world.walls()[w].velocity = it != stage.velocity.end() ? it->second : scene.walls[w].velocity;
  }
}

std::uint64_t stage_steps(const Stage& stage, double dt) {
  return std::uint64_t(std::llround(stage.duration / dt));
}

void set_threads(int threads) {
  threads_fixed = threads > 0;
  if (threads_fixed) omp_set_num_threads(threads);
}

}  // namespace shearbox
