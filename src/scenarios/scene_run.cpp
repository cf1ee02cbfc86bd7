#include "scenarios/scene_run.hpp"

#include <algorithm>
#include <sstream>

#include <nlohmann/json.hpp>

#include "engine/world_state.hpp"
#include "output/atomic_file.hpp"
#include "output/csv_writer.hpp"
#include "output/json_file.hpp"
#include "scenarios/checkpoint.hpp"
#include "scenarios/energy_budget.hpp"
#include "scenarios/output_dir.hpp"
#include "scenarios/progress.hpp"
#include "scenarios/run_guard.hpp"
#include "scenarios/run_summary.hpp"
#include "scenarios/stop_signals.hpp"
#include "scenarios/world_setup.hpp"
#include "scene/config_text.hpp"

namespace shearbox {

StabilityReport begin_run(const Scene& scene, const RunOptions& options, bool resuming) {
  const StabilityReport stability = check_time_step(scene);
  if (!resuming) {
    prepare_output_dir(options.out, options.force);
    std::ostringstream text;
    text << "# The configuration as run (" << scene.source.string() << "), every default filled in.\n"
         << config_text(scene.resolved);
    write_file_atomically(options.out / "config.toml", text.str());
  }
  return stability;
}

RunResult run_scene(const Scene& scene, const RunOptions& options, ByteReader* resume) {
  const StabilityReport stability = begin_run(scene, options, resume != nullptr);
  World world = make_world(scene);
  RunGuard guard(scene, options.out);  // stops the run with exit code 3: run_guard.hpp
  EnergyBudget budget(world);
  std::vector<Vec2> force_sum(scene.walls.size());
  std::uint64_t in_interval = 0;
  // Where the run stands: stage index, steps done in it, steps done in all, next checkpoint.
  std::uint64_t first_stage = 0, first_k = 0, step = 0, next_checkpoint = scene.record.checkpoint_every;
  const std::vector<std::string> outputs{"walls.csv", "energy.csv", "trajectories.csv"};
  if (resume) {
    read_checkpoint_state(options.out, *resume, [&] {
      load_world_state(*resume, world);
      first_stage = resume->get<std::uint64_t>();
      first_k = resume->get<std::uint64_t>();
      step = resume->get<std::uint64_t>();
      next_checkpoint = resume->get<std::uint64_t>();
      in_interval = resume->get<std::uint64_t>();
      for (Vec2& f : force_sum) f.x = resume->get<double>(), f.y = resume->get<double>();
      budget.load(*resume);
      restore_file_lengths(*resume, options.out);
    });
  }
  const CsvMode mode = resume ? CsvMode::append : CsvMode::create;

  std::vector<std::string> wall_columns{"time_s", "stage"};
  for (const Wall& w : scene.walls)
    for (const char* c : {"fx_N_per_m", "fy_N_per_m", "dx_m", "dy_m"}) wall_columns.push_back(w.name + "_" + c);
  CsvWriter walls_csv(options.out / "walls.csv", wall_columns, mode);
  CsvWriter energy_csv(options.out / "energy.csv", energy_budget_columns(), mode);
  std::optional<CsvWriter> tracks;
  if (!scene.record.track.empty())
    tracks.emplace(options.out / "trajectories.csv",
                   std::vector<std::string>{"time_s", "id", "x_m", "y_m", "vx_m_per_s", "vy_m_per_s", "spin_rad_per_s", "angle_rad"},
                   mode);

  const double dt = scene.settings.dt;
  const auto record_every = std::max<std::uint64_t>(1, std::uint64_t(std::llround(scene.record.interval / dt)));
  std::uint64_t total_steps = 0;
  double total_time = 0.0;
  for (const Stage& s : scene.stages) {
    total_steps += stage_steps(s, dt);
    total_time += s.duration;
  }
  Progress progress(total_time, total_steps, options.quiet, step);

  auto record = [&](const std::string& stage) {
    std::vector<CsvValue> row{world.time(), stage};
    for (std::size_t w = 0; w < scene.walls.size(); ++w) {
      const double n = in_interval ? double(in_interval) : 1.0;
      const Wall& wall = world.walls()[w];
      row.insert(row.end(), {force_sum[w].x / n, force_sum[w].y / n, wall.displacement.x, wall.displacement.y});
      force_sum[w] = {};
    }
    guard.before_record(world);
    walls_csv.row(row);
    energy_csv.row(budget.row(world));
    if (tracks) {
      const Grains& g = world.grains();
      for (std::size_t i = 0; i < g.size(); ++i)
        if (std::find(scene.record.track.begin(), scene.record.track.end(), g.id[i]) != scene.record.track.end())
          tracks->row({world.time(), std::int64_t(g.id[i]), g.pos[i].x, g.pos[i].y, g.vel[i].vx, g.vel[i].vy, g.vel[i].w,
                       g.angle[i]});
    }
    in_interval = 0;
  };

  // A checkpoint at a record boundary (docs/checkpoints.md); k is the stage's steps done.
  auto checkpoint = [&](std::uint64_t stage_index, std::uint64_t k) {
    ByteWriter out;
    put_header(out, {"scene", config_hash(options.out), scene.name, scene.source.string()});
    save_world_state(out, world);
    for (std::uint64_t v : {stage_index, k, step, next_checkpoint, in_interval}) out.put(v);
    for (const Vec2& f : force_sum) out.put(f.x), out.put(f.y);
    budget.save(out);
    put_file_lengths(out, options.out, outputs);
    write_checkpoint(options.out, out.data());
  };

  if (!resume) record(scene.stages.empty() ? "start" : scene.stages.front().name);
  for (std::size_t s = first_stage; s < scene.stages.size(); ++s) {
    const Stage& stage = scene.stages[s];
    const bool resumed_here = resume && s == first_stage;
    if (!resumed_here) {
      apply_stage(world, scene, stage);
      budget.begin_stage(world, stage.name);
    }
    const std::uint64_t n = stage_steps(stage, dt);
    const std::uint64_t k0 = std::min(resumed_here ? first_k : 0, n);  // the stage's steps done before
    // The energy ledger and the stretches are read only at a record and at the stage's end: other
    // steps may leave their finish to the next one (World::step).
    auto complete = [&](std::uint64_t r) { return (step + 1) % record_every == 0 || k0 + r + 1 == n; };
    auto after = [&](std::uint64_t r) {
      guard.after_step(world);
      ++step;
      ++in_interval;
      for (std::size_t w = 0; w < scene.walls.size(); ++w) force_sum[w] = force_sum[w] + world.walls()[w].force;
      if (step % record_every == 0) {
        record(stage.name);
        const bool stop = stop_requested(world.step_count());
        if ((scene.record.checkpoint_every > 0 && step >= next_checkpoint) || stop) {
          if (scene.record.checkpoint_every > 0) next_checkpoint = (step / scene.record.checkpoint_every + 1) * scene.record.checkpoint_every;
          checkpoint(s, k0 + r + 1);
          if (stop) throw_interrupted(options.out, step);
        }
      }
      progress.update(stage.name, world.time(), step);
    };
    world.run(n - k0, complete, after);
    budget.end_stage(world);
  }
  if (in_interval > 0) record(scene.stages.empty() ? "end" : scene.stages.back().name);
  progress.finish();

  const RunResult result = finished_run(world, options.out, step, progress.elapsed_s());
  nlohmann::json summary = run_summary(scene, world, stability, result);
  summary["energy_budget"] = budget.summary(world);
  write_json_atomically(options.out / "summary.json", summary);
  return result;
}

}  // namespace shearbox
