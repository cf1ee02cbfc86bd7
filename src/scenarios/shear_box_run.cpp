#include "scenarios/shear_box_run.hpp"

#include <cmath>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "output/checkpoint_file.hpp"
#include "output/csv_writer.hpp"
#include "output/json_file.hpp"
#include "output/pvd_collection.hpp"
#include "output/snapshot_writer.hpp"
#include "scenarios/failure_tracker.hpp"
#include "scenarios/lid_servo.hpp"
#include "scenarios/shear_results.hpp"
#include "scenarios/output_dir.hpp"
#include "scenarios/progress.hpp"
#include "scenarios/run_guard.hpp"
#include "scenarios/shear_box_probes.hpp"
#include "scenarios/world_setup.hpp"

namespace shearbox {
namespace {

// Snapshot files, their index and the two ParaView collections, kept in step.
class SnapshotLog {
 public:
  explicit SnapshotLog(const std::filesystem::path& out)
      : folder_(out / "snapshots"),
        index_((std::filesystem::create_directories(folder_), folder_ / "index.csv"),
               {"index", "time_s", "shear_displacement_mm", "label"}),
        grains_(out / "grains.pvd"),
        contacts_(out / "contacts.pvd") {}

  void write(const World& world, const ShearBoxSpec& spec, double displacement, const std::string& label) {
    const SnapshotPaths paths{folder_, next_};
    write_snapshot(world, surface_profile(world, spec), paths);
    index_.row({std::int64_t(next_), world.time(), displacement * 1e3, label});
    grains_.add(world.time(), paths.grains_vtp());
    contacts_.add(world.time(), paths.contacts_vtp());
    ++next_;
  }

 private:
  std::filesystem::path folder_;
  CsvWriter index_;
  PvdCollection grains_, contacts_;
  int next_ = 0;
};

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

}  // namespace

RunResult run_shear_box(const ShearBoxScene& box, const RunOptions& options, ByteReader* resume) {
  if (resume) throw CheckpointError("resuming a shear-box run is not implemented yet");
  const Scene& scene = box.scene;
  const ShearBoxSpec& spec = box.spec;
  const StabilityReport stability = check_time_step(scene);
  prepare_output_dir(options.out, options.force);
  write_resolved_config(scene, options.out);
  World world = make_world(scene);
  RunGuard guard(scene, options.out);  // stops the run with exit code 3: run_guard.hpp
  World initial = world;

  ShearBoxProbes probes(spec, box.walls, world);
  CsvWriter series(options.out / "timeseries.csv", probes.columns());
  SnapshotLog snapshots(options.out);
  FailureTracker failure(spec.failure_window, spec.failure_halfwidth, spec.failure_every);
  std::vector<std::pair<double, Vec2>> fast_centroids;

  const double dt = scene.settings.dt;
  const Stage* shear_stage = nullptr;
  std::uint64_t total_steps = 0;
  double total_time = 0.0;
  for (const Stage& st : scene.stages) {
    total_steps += stage_steps(st, dt);
    total_time += st.duration;
    if (st.name == "shear") shear_stage = &st;
  }
  Progress progress(total_time, total_steps, options.quiet);
  std::uint64_t step = 0;
  LidServo lid(spec, box.walls, scene);

  // Consolidation, and loading under the lid if there is one, recorded by time.
  const auto every_time = std::max<std::uint64_t>(1, std::uint64_t(std::llround(spec.record_time / dt)));
  for (const Stage& stage : scene.stages) {
    if (&stage == shear_stage) break;
    apply_stage(world, scene, stage);
    if (stage.name == "loading") lid.lower_onto_bed(world);
    const std::uint64_t n = stage_steps(stage, dt);
    for (std::uint64_t k = 1; k <= n; ++k) {
      if (stage.name == "loading") lid.drive(world, true);
      world.step();
      guard.after_step(world);
      probes.after_step(world);
      if (k % every_time == 0 || k == n) series.row(probes.row(world, stage.name, 0.0));
      progress.update(stage.name, world.time(), ++step);
    }
  }

  // The layers are counted at the start of shear and painted on the initial state too.
  std::vector<std::int32_t> layer;
  assign_layers(world, spec.layer_thickness, layer);
  for (std::size_t i = 0; i < initial.grains().size(); ++i) initial.grains().tag[i] = layer[initial.grains().id[i]];
  snapshots.write(initial, spec, 0.0, "initial");
  probes.begin_shear(world);

  // Shear, recorded by displacement; snapshots at the listed displacements and every so often.
  const std::uint64_t shear_steps = shear_stage ? stage_steps(*shear_stage, dt) : 0;
  std::map<std::uint64_t, std::string> snapshot_steps;
  const double step_shift = spec.shear_speed * dt;
  for (double d = 0.0; d <= spec.shear_distance * (1.0 + 1e-9); d += spec.snapshot_every)
    snapshot_steps[std::uint64_t(std::llround(d / step_shift))] = "every";
  for (double d : spec.snapshot_at)
    if (d <= spec.shear_distance * (1.0 + 1e-9)) snapshot_steps[std::uint64_t(std::llround(d / step_shift))] = displacement_label(d);
  auto shear_displacement = [&] { return std::abs(world.walls()[box.walls.floor].displacement.x); };
  if (snapshot_steps.count(0)) snapshots.write(world, spec, 0.0, snapshot_steps[0]);

  if (shear_stage) apply_stage(world, scene, *shear_stage);
  const auto every_shift = std::max<std::uint64_t>(1, std::uint64_t(std::llround(spec.record_displacement / step_shift)));
  std::uint32_t grain_material = 0;
  for (std::size_t m = 0; m < scene.materials.size(); ++m)
    if (scene.materials[m].name == spec.grain_material) grain_material = std::uint32_t(m);
  ShearResults results(scene.laws.has(grain_material, grain_material) ? scene.laws.get(grain_material, grain_material).kn : 0.0);
  for (std::uint64_t k = 1; k <= shear_steps; ++k) {
    lid.drive(world, spec.lid.mode == LidSpec::Mode::stress);
    world.step();
    guard.after_step(world);
    probes.after_step(world);
    if (k % every_shift == 0 || k == shear_steps) {
      const double d = shear_displacement();
      series.row(probes.row(world, "shear", d));
      failure.add(d, probes.last_upper_sum(), world);
      fast_centroids.emplace_back(d, probes.last_fast_centroid());
      results.add(d, probes.last_stresses());
    }
    if (const auto it = snapshot_steps.find(k); it != snapshot_steps.end())
      snapshots.write(world, spec, shear_displacement(), it->second);
    progress.update("shear", world.time(), ++step, fmt::format("{:.3f} mm", shear_displacement() * 1e3));
  }
  progress.finish();
  probes.budget().end_stage(world);

  // The critical failure and the dense snapshots around it.
  nlohmann::json critical = nullptr;
  if (failure.found()) {
    for (const auto& [d, state] : failure.dense_states()) snapshots.write(state, spec, d, "failure");
    const double f = failure.displacement();
    // Where: the fast grains' centroid in the rows just after the peak, while the sum drops.
    Vec2 where{};
    double best_gap = INFINITY;
    for (const auto& [d, c] : fast_centroids)
      if (d > f && d - f < best_gap) {
        best_gap = d - f;
        where = c;
      }
    const double near = 10.0 * spec.diameter();
    const std::string wall = where.x < near ? "left" : where.x > spec.width - near ? "right" : "neither";
    critical = {{"shear_displacement_mm", f * 1e3},
                {"drop_N_per_m", failure.best().drop},
                {"drop_fraction", failure.best().drop_fraction},
                {"x_m", where.x},
                {"y_m", where.y},
                {"near_wall", wall}};
  }

  RunResult result;
  result.out = options.out;
  result.steps = world.step_count();
  result.wall_time_s = progress.elapsed_s();
  result.particle_steps_per_second =
      result.wall_time_s > 0 ? double(result.steps) * double(world.grains().size()) / result.wall_time_s : 0.0;
  nlohmann::json walls = nlohmann::json::array();
  for (std::size_t w = 0; w < scene.walls.size(); ++w)
    walls.push_back({{"name", scene.walls[w].name}, {"index", w}, {"body", scene.wall_body[w]}});
  const Rect& window = probes.upper_window();
  nlohmann::json summary{
      {"config", scene.name},
      {"source", scene.source.string()},
      {"seed", scene.seed},
      {"grains", world.grains().size()},
      {"diameter_m", spec.diameter()},
      {"radius_spread", spec.radius_spread},
      {"dt_s", dt},
      {"steps", result.steps},
      {"simulated_time_s", world.time()},
      {"shear_speed_m_per_s", spec.shear_speed},
      {"shear_plane_y_m", spec.shear_plane},
      {"box", {{"width_m", spec.width}, {"height_m", spec.height}, {"shear_plane_y_m", spec.shear_plane},
               {"left_x_m", 0.0}, {"lip_length_m", spec.lip_length}, {"direction", spec.direction > 0 ? "+x" : "-x"}}},
      {"upper_window_m", {{"x0", window.x0}, {"y0", window.y0}, {"x1", window.x1}, {"y1", window.y1}}},
      {"walls", walls},
      {"critical_failure", critical},
      {"lid", lid.summary(scene)},
      {"shear_results", results.summary()},
      {"momentum_balance",
       {{"relative_error", probes.balance_term_sum() > 0 ? probes.balance_residual_sum() / probes.balance_term_sum() : 0.0}}},
      {"energy_budget", probes.budget().summary(world)},
      {"stability", {{"omega_max_rad_per_s", stability.omega_max}, {"damping_rate_max_per_s", stability.damping_rate_max},
                     {"dt_limit_s", stability.dt_limit}, {"max_contacts", stability.max_contacts}}},
      {"solver", solver_summary(world)},
      {"wall_time_s", result.wall_time_s},
      {"particle_steps_per_second", result.particle_steps_per_second},
  };
  write_json_atomically(options.out / "summary.json", summary);
  return result;
}

}  // namespace shearbox
