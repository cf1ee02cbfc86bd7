#pragma once
// Several realisations of one configuration (different seeds), run side by side on the cores,
// each into its own folder <out>/seed_<s>/, and their ensemble: the mean and spread of every
// time-series column against displacement (ensemble.csv) and of the critical failure
// (ensemble.json).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "scenarios/scene_run.hpp"

namespace shearbox {

// "4" -> seeds 1..4; "3,7,11" -> those.
std::vector<std::uint64_t> parse_seeds(const std::string& text);

struct EnsembleResult {
  std::filesystem::path out;
  std::vector<RunResult> runs;
  double wall_time_s = 0.0;
};

EnsembleResult run_ensemble(const std::filesystem::path& config, const std::vector<std::string>& overrides,
                            const std::vector<std::uint64_t>& seeds, const RunOptions& options);

// Writes ensemble.csv and ensemble.json from the seed folders' results.
void summarise_ensemble(const std::filesystem::path& out, const std::vector<std::uint64_t>& seeds);

}  // namespace shearbox
