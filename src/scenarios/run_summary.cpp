#include "scenarios/run_summary.hpp"

namespace shearbox {
namespace {

// Sweeps per step and convergence of the Gauss-Seidel solve, and the neighbour list's rebuilds.
nlohmann::json solver_summary(const World& world) {
  const SolverStats& s = world.solver_stats();
  return {{"sweeps_per_step", s.steps ? double(s.sweeps) / double(s.steps) : 0.0},
          {"max_sweeps_used", s.max_sweeps_used},
          {"unconverged_steps", s.unconverged_steps},
          {"neighbor_rebuilds", world.neighbor_list().rebuilds()},
          {"neighbor_skin_widest_m", world.neighbor_list().widest_skin()}};
}

}  // namespace

RunResult finished_run(const World& world, const std::filesystem::path& out, std::uint64_t steps, double wall_time_s) {
  RunResult r;
  r.out = out;
  r.steps = steps;
  r.wall_time_s = wall_time_s;
  r.particle_steps_per_second = wall_time_s > 0 ? double(steps) * double(world.grains().size()) / wall_time_s : 0.0;
  r.rebuild_wall_time_s = world.rebuild_seconds();
  r.recording_wall_time_s = world.callback_seconds();
  return r;
}

nlohmann::json run_summary(const Scene& scene, const World& world, const StabilityReport& stability,
                           const RunResult& result) {
  nlohmann::json walls = nlohmann::json::array();
  for (std::size_t w = 0; w < scene.walls.size(); ++w)
    walls.push_back({{"name", scene.walls[w].name}, {"index", w}, {"body", scene.wall_body[w]}});
  return {
      {"config", scene.name},
      {"source", scene.source.string()},
      {"grains", world.grains().size()},
      {"walls", walls},
      {"dt_s", scene.settings.dt},
      {"steps", result.steps},
      {"simulated_time_s", world.time()},
      {"stability", {{"omega_max_rad_per_s", stability.omega_max}, {"damping_rate_max_per_s", stability.damping_rate_max},
                     {"dt_limit_s", stability.dt_limit}, {"max_contacts", stability.max_contacts},
                     {"within_limit", stability.stable}}},
      {"solver", solver_summary(world)},
      {"wall_time_s", result.wall_time_s},
      {"neighbor_rebuild_wall_time_s", result.rebuild_wall_time_s},
      {"recording_wall_time_s", result.recording_wall_time_s},
      {"particle_steps_per_second", result.particle_steps_per_second},
  };
}

}  // namespace shearbox
