#include "scenarios/shear_box/sweep.hpp"

#include <cstdio>
#include <mutex>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "output/json_file.hpp"
#include "scenarios/load.hpp"
#include "scenarios/output_dir.hpp"
#include "scenarios/run_pool.hpp"
#include "scenarios/shear_box/shear_box_run.hpp"

namespace shearbox {

namespace {
std::string stress_folder(double kpa) { return fmt::format("sigma_{:g}kPa", kpa); }
}  // namespace

std::vector<double> parse_stresses(const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !(v > 0.0))
      throw UsageError(fmt::format("--normal-stress '{}': '{}' is not a stress in kPa greater than 0 (e.g. 0.5,1,2,4)", text, item));
    out.push_back(v);
  }
  if (out.empty()) throw UsageError("--normal-stress: give at least one stress in kPa");
  // Each stress has its folder, sigma_<stress>kPa: two stresses of one folder would be two runs
  // writing it.
  for (std::size_t a = 0; a < out.size(); ++a)
    for (std::size_t b = 0; b < a; ++b)
      if (stress_folder(out[a]) == stress_folder(out[b]))
        throw UsageError(fmt::format("--normal-stress '{}': {} and {} kPa would both run into {}/ (give each stress "
                                     "once, and stresses that differ in their first 6 digits)",
                                     text, out[b], out[a], stress_folder(out[a])));
  return out;
}

std::vector<SweepItem> sweep_items(const SweepPlan& plan) {
  std::vector<SweepItem> items;
  for (double s : plan.normal_stress_kpa)
    for (std::uint64_t seed : plan.seeds)
      items.push_back({s, seed, std::filesystem::path(stress_folder(s)) / fmt::format("seed_{}", seed)});
  return items;
}

void run_sweep(const SweepPlan& plan, const RunOptions& options, int rank, int ranks,
               const std::function<void()>& barrier) {
  const std::vector<SweepItem> items = sweep_items(plan);
  // Every rank reads every configuration first: a bad value stops all before any run.
  std::vector<ShearBoxScene> boxes;
  for (const SweepItem& item : items) {
    std::vector<std::string> o = plan.overrides;
    o.push_back("shear_box.lid.mode=\"stress\"");
    o.push_back(fmt::format("shear_box.lid.normal_stress={}", item.normal_stress_kpa * 1e3));
    o.push_back(fmt::format("simulation.seed={}", item.seed));
    boxes.push_back(load_shear_box(plan.config, o));
  }
  if (rank == 0) print_warnings(boxes.front());  // the same for every run of the series
  if (rank == 0) prepare_output_dir(options.out, options.force);
  barrier();

  std::vector<std::size_t> mine;
  for (std::size_t k = std::size_t(rank); k < items.size(); k += std::size_t(ranks)) mine.push_back(k);
  std::mutex print;
  const unsigned cores = ranks > 1 ? 1u
                         : std::max(1u, options.parallel_runs > 0 ? unsigned(options.parallel_runs)
                                                                  : std::thread::hardware_concurrency());
  run_pool(
      mine.size(), cores,
      [&](std::size_t m) {
        const std::size_t k = mine[m];
        RunOptions o = options;
        o.out = options.out / items[k].dir;
        o.quiet = true;
        o.force = true;
        const RunResult r = run_shear_box(boxes[k], o);
        std::lock_guard<std::mutex> lock(print);
        if (!options.quiet)
          std::fprintf(stderr, "sigma %g kPa, seed %llu: done in %.1f s\n", items[k].normal_stress_kpa,
                       static_cast<unsigned long long>(items[k].seed), r.wall_time_s);
      },
      [&](std::size_t m) { return items[mine[m]].dir.string(); });
  barrier();
  if (rank != 0) return;
  nlohmann::json runs = nlohmann::json::array();
  for (const SweepItem& item : items)
    runs.push_back({{"normal_stress_kPa", item.normal_stress_kpa}, {"seed", item.seed}, {"dir", item.dir.string()}});
  nlohmann::json sweep{{"config", boxes.front().scene.name},
                       {"normal_stress_kPa", plan.normal_stress_kpa},
                       {"seeds", plan.seeds},
                       {"runs", runs}};
  if (!plan.self_weight.empty()) sweep["self_weight"] = std::filesystem::absolute(plan.self_weight).string();
  write_json_atomically(options.out / "sweep.json", sweep);
}

}  // namespace shearbox
