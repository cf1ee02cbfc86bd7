#include "cli/commands.hpp"

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include <fmt/format.h>

#include "engine/stability.hpp"
#include "scenarios/checkpoint.hpp"
#include "scenarios/load.hpp"
#include "scenarios/scene_run.hpp"
#include "scenarios/shear_box/ensemble.hpp"
#include "scenarios/shear_box/shear_box_run.hpp"
#include "scenarios/stop_signals.hpp"
#include "scenarios/usage_error.hpp"
#include "scenarios/world_setup.hpp"

#ifndef SHEARBOX_SOURCE_DIR
#define SHEARBOX_SOURCE_DIR "."
#endif

namespace shearbox {

std::filesystem::path default_config() {
  const std::filesystem::path local = "configs/paper.toml";
  if (std::filesystem::exists(local)) return local;
  return std::filesystem::path(SHEARBOX_SOURCE_DIR) / "configs" / "paper.toml";
}

int command_check(const CommandOptions& o) {
  const bool shear_box = is_shear_box_config(o.config);
  const ShearBoxScene box = shear_box ? load_shear_box(o.config, o.overrides) : ShearBoxScene{};
  const Scene scene = shear_box ? box.scene : load_scene(o.config, o.overrides);
  print_warnings(box);
  const StabilityReport rep = check_time_step(scene);
  std::printf("%s: valid: %zu grains, %zu walls, %zu stages, dt = %g s\n  %s\n", o.config.string().c_str(),
              scene.grains.size(), scene.walls.size(), scene.stages.size(), scene.settings.dt, rep.explanation.c_str());
  return 0;
}

int command_run(const CommandOptions& o) {
  const std::filesystem::path config = o.config.empty() ? default_config() : o.config;
  set_threads(o.threads);
  const bool shear_box = is_shear_box_config(config);
  if (!o.seeds.empty()) {
    if (!shear_box) throw UsageError("--seeds runs realisations of a shear-box configuration ([shear_box] table)");
    const ShearBoxScene box = load_shear_box(config, o.overrides);
    print_warnings(box);
    RunOptions run;
    run.out = o.out.empty() ? std::filesystem::path("results") / box.scene.name : o.out;
    run.force = o.force;
    run.quiet = o.quiet;
    run.parallel_runs = o.threads;
    const EnsembleResult e = run_ensemble(config, o.overrides, parse_seeds(o.seeds), run);
    std::printf("%s: %zu realisations in %.1f s\nresults: %s (seed_*/, ensemble.csv, ensemble.json)\n", box.scene.name.c_str(),
                e.runs.size(), e.wall_time_s, e.out.string().c_str());
    return 0;
  }
  // SIGINT/SIGTERM: checkpoint at the next record, then stop (docs/checkpoints.md); general
  // scenes and shear-box runs alike (not --seeds, above).
  install_stop_signals();
  request_stop_at_step(o.stop_after_steps);
  const ShearBoxScene box = shear_box ? load_shear_box(config, o.overrides) : ShearBoxScene{};
  const Scene scene = shear_box ? box.scene : load_scene(config, o.overrides);
  print_warnings(box);
  set_threads(o.threads > 0 ? o.threads : scene.threads);  // the command line wins over [simulation] threads
  RunOptions run;
  run.out = o.out.empty() ? std::filesystem::path("results") / scene.name : o.out;
  run.force = o.force;
  run.quiet = o.quiet;
  const RunResult r = shear_box ? run_shear_box(box, run) : run_scene(scene, run);
  std::printf("%s: %llu steps of %zu grains in %.2f s (%.3g particle-steps/s; neighbour rebuilds %.2f s, "
              "recording %.2f s)\nresults: %s\n",
              scene.name.c_str(), static_cast<unsigned long long>(r.steps), scene.grains.size(), r.wall_time_s,
              r.particle_steps_per_second, r.rebuild_wall_time_s, r.recording_wall_time_s, r.out.string().c_str());
  return 0;
}

int command_resume(const CommandOptions& o) {
  set_threads(o.threads);
  install_stop_signals();
  request_stop_at_step(o.stop_after_steps);
  const RunResult r = resume_run(o.out, o.previous, o.quiet);
  std::printf("resumed: %llu steps in all (%.2f s for this part)\nresults: %s\n", static_cast<unsigned long long>(r.steps),
              r.wall_time_s, r.out.string().c_str());
  return 0;
}

namespace {
// A word for the shell, whatever it holds (a folder may be named "it's").
std::string shell_word(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
}  // namespace

int command_report(const CommandOptions& o) {
  std::string cmd = fmt::format("PYTHONPATH={} MPLBACKEND=Agg /usr/bin/python3 -m shearbox_report {}",
                                shell_word(std::string(SHEARBOX_SOURCE_DIR) + "/report"), shell_word(o.out.string()));
  for (const auto& c : o.compare) cmd += " --compare " + shell_word(c.string());
  const int status = std::system(cmd.c_str());
  // The report says what is wrong with a folder in one line and exits 2 (bad input), as run does.
  if (status == 0) return 0;
  return WIFEXITED(status) && WEXITSTATUS(status) == 2 ? 2 : 1;
}

}  // namespace shearbox
