#pragma once
// A series of shear tests under normal load: every normal stress of a list, each with several
// seeds, run side by side on the cores (or spread over MPI ranks by the caller), into
// <out>/sigma_<s>kPa/seed_<n>/, listed in <out>/sweep.json (docs/outputs.md).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "scenarios/scene_run.hpp"

namespace shearbox {

struct SweepPlan {
  std::filesystem::path config;
  std::vector<std::string> overrides;
  std::vector<double> normal_stress_kpa;
  std::vector<std::uint64_t> seeds;
  std::filesystem::path self_weight;  // optional: a run without lid shown beside the series
};

struct SweepItem {
  double normal_stress_kpa;
  std::uint64_t seed;
  std::filesystem::path dir;  // relative to the sweep folder
};

std::vector<SweepItem> sweep_items(const SweepPlan& plan);
std::vector<double> parse_stresses(const std::string& text);

// Part `rank` of `ranks` runs items rank, rank + ranks, ...; `barrier` waits for every part
// (a no-op without MPI). Rank 0 prepares the folder and writes sweep.json.
void run_sweep(const SweepPlan& plan, const RunOptions& options, int rank = 0, int ranks = 1,
               const std::function<void()>& barrier = [] {});

}  // namespace shearbox
