#pragma once
// From a scene to a running world: the stability check that refuses a step the integrator cannot
// take, the thread count, and the wall velocities of each stage.
#include <cstdint>

#include "engine/stability.hpp"
#include "engine/world.hpp"
#include "scene/scene.hpp"

namespace shearbox {

// Throws ConfigError naming simulation.time_step when the step is beyond the stability limit,
// unless the scene says integrator.stability_limit = "warn": then it warns on stderr once.
StabilityReport check_time_step(const Scene& scene);

World make_world(const Scene& scene);

// Sets every wall's velocity for `stage`: the stage's value for the wall's body, else the wall's own.
void apply_stage(World& world, const Scene& scene, const Stage& stage);

std::uint64_t stage_steps(const Stage& stage, double dt);

// Uses `threads` OpenMP threads, and worlds made after it step on all of them; 0: all cores, and
// each world chooses one thread or two list by list, from how fast each runs here
// (WorldSettings::adapt_threads). Results do not depend on it.
void set_threads(int threads);

}  // namespace shearbox
