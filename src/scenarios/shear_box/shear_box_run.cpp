#include "scenarios/shear_box/shear_box_run.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "engine/world_state.hpp"
#include "output/checkpoint_file.hpp"
#include "output/csv_writer.hpp"
#include "output/json_file.hpp"
#include "scenarios/checkpoint.hpp"
#include "scenarios/output_dir.hpp"
#include "scenarios/progress.hpp"
#include "scenarios/run_guard.hpp"
#include "scenarios/run_summary.hpp"
#include "scenarios/shear_box/failure_tracker.hpp"
#include "scenarios/shear_box/lid_servo.hpp"
#include "scenarios/shear_box/shear_box_probes.hpp"
#include "scenarios/shear_box/shear_results.hpp"
#include "scenarios/shear_box/snapshot_log.hpp"
#include "scenarios/stop_signals.hpp"
#include "scenarios/world_setup.hpp"

namespace shearbox {
namespace {

std::string displacement_label(double d) {
  std::string s = fmt::format("{:.3f}", d * 1e3);
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return "shear_" + s + "mm";
}

void assign_layers(World& world, double thickness, std::vector<std::int32_t>& by_id) {
  Grains& g = world.grains();
  by_id.assign(g.size(), 0);
  for (std::size_t i = 0; i < g.size(); ++i) {
    g.tag[i] = std::int32_t(std::floor(std::max(0.0, g.pos[i].y) / thickness));
    by_id[g.id[i]] = g.tag[i];
  }
}

// summary.json's critical_failure (docs/outputs.md): null when the shear found none.
nlohmann::json critical_failure_summary(const FailureTracker& failure,
                                        const std::vector<std::pair<double, ShearBoxProbes::FastGrains>>& fast_rows,
                                        const ShearBoxSpec& spec) {
  if (!failure.found()) return nullptr;
  const double f = failure.displacement(), trough = failure.trough_displacement();
  // Where it starts: the fast grains' centroid in the first row after the peak. Where it is
  // fastest: the row of the drop, (f, trough], whose fast grains went fastest (the burst; the
  // grains run inwards from where it started, and the peak row itself is still quiet).
  const auto start = std::find_if(fast_rows.begin(), fast_rows.end(), [&](const auto& row) { return row.first > f; });
  auto burst = start;
  for (auto it = start; it != fast_rows.end() && it->first <= trough; ++it)
    if (it->second.p95 > burst->second.p95) burst = it;
  const double near = 10.0 * spec.diameter();
  auto wall_near = [&](Vec2 p) { return p.x < near ? "left" : p.x > spec.width - near ? "right" : "neither"; };
  const Vec2 where = start != fast_rows.end() ? start->second.centroid : Vec2{};
  nlohmann::json critical = {{"shear_displacement_mm", f * 1e3},
                             {"drop_N_per_m", failure.best().drop},
                             {"drop_fraction", failure.best().drop_fraction},
                             {"trough_shear_displacement_mm", trough * 1e3},
                             {"x_m", where.x},
                             {"y_m", where.y},
                             {"near_wall", wall_near(where)}};
  if (burst != fast_rows.end())
    critical["burst"] = {{"shear_displacement_mm", burst->first * 1e3},
                         {"speed_p95_m_per_s", burst->second.p95},
                         {"x_m", burst->second.centroid.x},
                         {"y_m", burst->second.centroid.y},
                         {"near_wall", wall_near(burst->second.centroid)}};
  return critical;
}

}  // namespace

RunResult run_shear_box(const ShearBoxScene& box, const RunOptions& options, ByteReader* resume) {
  const Scene& scene = box.scene;
  const ShearBoxSpec& spec = box.spec;
  const StabilityReport stability = begin_run(scene, options, resume != nullptr);
  World world = make_world(scene);
  RunGuard guard(scene, options.out);  // stops the run with exit code 3: run_guard.hpp
  World initial = world;

  ShearBoxProbes probes(spec, box.walls, world);
  FailureTracker failure(spec.failure_window, spec.failure_halfwidth, spec.failure_every);
  std::vector<std::pair<double, ShearBoxProbes::FastGrains>> fast_rows;  // by row: displacement (m), fast grains

  const double dt = scene.settings.dt;
  const Stage* shear_stage = nullptr;
  std::uint64_t total_steps = 0;
  double total_time = 0.0;
  for (const Stage& st : scene.stages) {
    total_steps += stage_steps(st, dt);
    total_time += st.duration;
    if (st.name == kShearStage) shear_stage = &st;
  }
  // The stages before shear run first; shear is stage `shear_index` (stages.size(): none).
  const std::size_t shear_index = shear_stage ? std::size_t(shear_stage - scene.stages.data()) : scene.stages.size();
  std::uint64_t step = 0;
  LidServo lid(spec, box.walls, scene);
  const std::uint32_t grain_material = find_material(scene, spec.grain_material).value_or(0);
  ShearResults results(scene.laws.has(grain_material, grain_material) ? scene.laws.get(grain_material, grain_material).kn : 0.0);

  // Where the run stands (docs/checkpoints.md): stage index and steps done in it, whether the
  // shear has begun (the initial snapshot written), the next checkpoint's step.
  std::uint64_t first_stage = 0, first_k = 0, next_checkpoint = spec.checkpoint_every;
  bool shear_started = false;
  const std::vector<std::string> outputs{"timeseries.csv", "snapshots/index.csv"};
  SnapshotLog::Saved saved_snapshots;
  if (resume) {
    read_checkpoint_state(options.out, *resume, [&] {
      load_world_state(*resume, world);
      first_stage = resume->get<std::uint64_t>();
      first_k = resume->get<std::uint64_t>();
      step = resume->get<std::uint64_t>();
      next_checkpoint = resume->get<std::uint64_t>();
      shear_started = resume->get_bool();
      if (shear_started ? first_stage != shear_index : first_stage >= shear_index)
        throw std::runtime_error("its stage does not fit the configuration's stages");
      if (!shear_started) load_world_state(*resume, initial);
      probes.load(*resume);
      lid.load(*resume);
      results.load(*resume);
      failure.load(*resume);
      fast_rows.resize(std::size_t(resume->get<std::uint64_t>()));
      for (auto& [d, fast] : fast_rows)
        for (double* v : {&d, &fast.p95, &fast.centroid.x, &fast.centroid.y}) *v = resume->get<double>();
      saved_snapshots = SnapshotLog::read(*resume);
      restore_file_lengths(*resume, options.out);
    });
  }
  const CsvMode mode = resume ? CsvMode::append : CsvMode::create;
  CsvWriter series(options.out / "timeseries.csv", probes.columns(), mode);
  SnapshotLog snapshots(options.out, mode);
  if (resume) snapshots.restore(std::move(saved_snapshots));
  Progress progress(total_time, total_steps, options.quiet, step);

  // A checkpoint at a record boundary (the probes' interval just ended); k: the stage's steps done.
  auto checkpoint = [&](std::uint64_t stage_index, std::uint64_t k, bool in_shear) {
    ByteWriter out;
    put_header(out, {"shear_box", config_hash(options.out), scene.name, scene.source.string()});
    save_world_state(out, world);
    for (std::uint64_t v : {stage_index, k, step, next_checkpoint}) out.put(v);
    out.put(in_shear);
    if (!in_shear) save_world_state(out, initial);  // its snapshot is written at the start of shear
    probes.save(out);
    lid.save(out);
    results.save(out);
    failure.save(out);
    out.put(std::uint64_t(fast_rows.size()));
    for (const auto& [d, fast] : fast_rows)
      for (double v : {d, fast.p95, fast.centroid.x, fast.centroid.y}) out.put(v);
    snapshots.save(out);
    put_file_lengths(out, options.out, outputs);
    write_checkpoint(options.out, out.data());
  };
  auto at_record = [&](std::uint64_t stage_index, std::uint64_t k, bool in_shear) {
    const bool stop = stop_requested(world.step_count());
    const std::uint64_t every = spec.checkpoint_every;
    if ((every > 0 && step >= next_checkpoint) || stop) {
      if (every > 0) next_checkpoint = (step / every + 1) * every;
      checkpoint(stage_index, k, in_shear);
      if (stop) throw_interrupted(options.out, step);
    }
  };

  // The probes' sums over the pairs, wall contacts and grains, on both threads of the world's team.
  auto sum_part = [&](int thread, bool team) { probes.sum_part(world, thread, team); };

  // Consolidation, and loading under the lid if there is one, recorded by time.
  const auto every_time = std::max<std::uint64_t>(1, std::uint64_t(std::llround(spec.record_time / dt)));
  for (std::size_t s = resume ? std::size_t(first_stage) : 0; !shear_started && s < shear_index; ++s) {
    const Stage& stage = scene.stages[s];
    const bool resumed_here = resume && s == first_stage;
    if (!resumed_here) {
      apply_stage(world, scene, stage);
      if (stage.name == kLoadingStage) lid.lower_onto_bed(world);
    }
    const std::uint64_t n = stage_steps(stage, dt);
    const std::uint64_t k0 = std::min(resumed_here ? first_k : 0, n);  // the stage's steps done before
    const bool loading = stage.name == kLoadingStage;
    // Step r of the run is the stage's step k = k0 + r + 1. Between records nothing reads the
    // ledger or the stretches (World::step).
    auto boundary = [&](std::uint64_t k) { return k % every_time == 0 || k == n; };
    auto after = [&](std::uint64_t r) {
      const std::uint64_t k = k0 + r + 1;
      guard.after_step(world);
      probes.after_step(world);
      ++step;
      if (boundary(k)) {
        guard.before_record(world);
        series.row(probes.row(world, stage.name, 0.0));
      }
      progress.update(stage.name, world.time(), step);
      if (boundary(k)) at_record(s, k, false);
      if (loading && k < n) lid.drive(world, true);  // for the next step
    };
    if (loading && k0 < n) lid.drive(world, true);
    world.run(n - k0, [&](std::uint64_t r) { return boundary(k0 + r + 1); }, after, sum_part);
  }

  // Snapshots at the listed displacements and every so often.
  std::map<std::uint64_t, std::string> snapshot_steps;
  const double step_shift = spec.shear_speed * dt;
  for (double d = 0.0; spec.shear_reaches(d); d += spec.snapshot_every)
    snapshot_steps[std::uint64_t(std::llround(d / step_shift))] = "every";
  for (double d : spec.snapshot_at)
    if (spec.shear_reaches(d)) snapshot_steps[std::uint64_t(std::llround(d / step_shift))] = displacement_label(d);
  auto shear_displacement = [&] { return std::abs(world.walls()[box.walls.floor].displacement.x); };

  if (!shear_started) {
    // The layers are counted at the start of shear and painted on the initial state too.
    std::vector<std::int32_t> layer;
    assign_layers(world, spec.layer_thickness, layer);
    for (std::size_t i = 0; i < initial.grains().size(); ++i) initial.grains().tag[i] = layer[initial.grains().id[i]];
    snapshots.write(initial, spec, 0.0, "initial");
    probes.begin_shear(world);
    if (snapshot_steps.count(0)) snapshots.write(world, spec, 0.0, snapshot_steps[0]);
    if (shear_stage) apply_stage(world, scene, *shear_stage);
  }

  // Shear, recorded by displacement.
  const std::uint64_t shear_steps = shear_stage ? stage_steps(*shear_stage, dt) : 0;
  const auto every_shift = std::max<std::uint64_t>(1, std::uint64_t(std::llround(spec.record_displacement / step_shift)));
  const std::uint64_t k0 = std::min(shear_started ? first_k : 0, shear_steps);  // the shear's steps done before
  const bool hold_stress = spec.lid.mode == LidSpec::Mode::stress;
  auto boundary = [&](std::uint64_t k) { return k % every_shift == 0 || k == shear_steps; };
  auto after = [&](std::uint64_t r) {
    const std::uint64_t k = k0 + r + 1;
    guard.after_step(world);
    probes.after_step(world);
    ++step;
    if (boundary(k)) {
      const double d = shear_displacement();
      guard.before_record(world);
      series.row(probes.row(world, kShearStage, d));
      failure.add(d, probes.last_upper_sum(), [&](SnapshotState& kept) { capture_box(world, spec, kept); });
      fast_rows.emplace_back(d, probes.last_fast_grains());
      results.add(d, probes.last_stresses());
    }
    if (const auto it = snapshot_steps.find(k); it != snapshot_steps.end())
      snapshots.list(shear_displacement(), it->second);
    progress.update(kShearStage, world.time(), step, fmt::format("{:.3f} mm", shear_displacement() * 1e3));
    if (boundary(k)) at_record(shear_index, k, true);
    if (k < shear_steps) lid.drive(world, hold_stress);  // for the next step
  };
  // Called on thread 0 before each step; it also tells the team whether to format a snapshot of
  // the step's end (the team barrier that begins the step orders this write before their reads).
  bool snapshot_now = false;
  auto complete = [&](std::uint64_t r) {
    const std::uint64_t k = k0 + r + 1;
    snapshot_now = snapshot_steps.count(k) > 0;
    return boundary(k) || snapshot_now;
  };
  auto shear_part = [&](int thread, bool team) {
    probes.sum_part(world, thread, team);
    if (snapshot_now) snapshots.write_share(world, spec, thread, team);
  };
  if (k0 < shear_steps) lid.drive(world, hold_stress);
  world.run(shear_steps - k0, complete, after, shear_part);
  progress.finish();
  probes.budget().end_stage(world);

  // The dense snapshots around the critical failure.
  if (failure.found())
    for (const auto& [d, state] : failure.dense_states()) snapshots.write(state, d, "failure");
  const nlohmann::json critical = critical_failure_summary(failure, fast_rows, spec);

  const RunResult result = finished_run(world, options.out, world.step_count(), progress.elapsed_s());
  const Rect& window = probes.upper_window();
  nlohmann::json summary = run_summary(scene, world, stability, result);
  summary.update({
      {"seed", scene.seed},
      {"diameter_m", spec.diameter()},
      {"radius_spread", spec.radius_spread},
      {"shear_speed_m_per_s", spec.shear_speed},
      {"shear_plane_y_m", spec.shear_plane},
      {"box", {{"width_m", spec.width}, {"height_m", spec.height}, {"shear_plane_y_m", spec.shear_plane},
               {"left_x_m", 0.0}, {"lip_length_m", spec.lip_length}, {"direction", spec.direction > 0 ? "+x" : "-x"}}},
      {"upper_window_m", {{"x0", window.x0}, {"y0", window.y0}, {"x1", window.x1}, {"y1", window.y1}}},
      {"critical_failure", critical},
      {"failure_window_mm", spec.failure_window * 1e3},  // the drop's search window, for the report's check of it
      {"lid", lid.summary(scene)},
      {"shear_results", results.summary()},
      {"momentum_balance",
       {{"relative_error", probes.balance_term_sum() > 0 ? probes.balance_residual_sum() / probes.balance_term_sum() : 0.0}}},
      {"energy_budget", probes.budget().summary(world)},
  });
  write_json_atomically(options.out / "summary.json", summary);
  return result;
}

}  // namespace shearbox
