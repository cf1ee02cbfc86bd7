#pragma once
// What every run's summary.json holds, whatever the scenario: the scene's name and source, its
// grains and walls, the step, the stability check, the solver's work and the timings. A scenario
// adds its own keys to it (docs/outputs.md lists them all).
#include <cstdint>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "engine/stability.hpp"
#include "engine/world.hpp"
#include "scenarios/scene_run.hpp"
#include "scene/scene.hpp"

namespace shearbox {

// A run's result once its `steps` have taken `wall_time_s`: the timings and the rate.
RunResult finished_run(const World& world, const std::filesystem::path& out, std::uint64_t steps, double wall_time_s);

nlohmann::json run_summary(const Scene& scene, const World& world, const StabilityReport& stability,
                           const RunResult& result);

}  // namespace shearbox
