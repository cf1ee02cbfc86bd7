// `shearbox sweep`: the only command that speaks MPI. Without MPI (or outside mpirun) the
// series runs on the cores of one machine; under `mpirun -np K` each rank takes every K-th run.
// Each run is deterministic whatever runs it, so the results are the same either way.
#include <cstdio>
#include <filesystem>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "scenarios/load.hpp"
#include "scenarios/shear_box/ensemble.hpp"
#include "scenarios/shear_box/sweep.hpp"
#include "scenarios/usage_error.hpp"

#ifdef SHEARBOX_HAVE_MPI
#include <mpi.h>
#endif

namespace shearbox {

int command_sweep(const CommandOptions& o, int argc, char** argv) {
  if (std::filesystem::exists(o.config) && !std::filesystem::is_directory(o.config) && !is_shear_box_config(o.config))
    throw UsageError(fmt::format("sweep runs shear tests under a lid: {} is not a shear-box configuration (it has no "
                                 "[shear_box] table)", o.config.string()));
  SweepPlan plan;
  plan.config = o.config;
  plan.overrides = o.overrides;
  plan.normal_stress_kpa = parse_stresses(o.normal_stress);
  plan.seeds = o.seeds.empty() ? std::vector<std::uint64_t>{1} : parse_seeds(o.seeds);
  // Checked now: sweep.json records it and the report draws it, but a folder that holds no run
  // would only be left out of the figures without a word, after the whole series.
  if (!o.self_weight.empty() && !std::filesystem::exists(o.self_weight / "summary.json") &&
      !std::filesystem::exists(o.self_weight / "ensemble.json"))
    throw UsageError(fmt::format("--self-weight '{}': no finished run there (no summary.json, nor a --seeds "
                                 "run's ensemble.json); give the results folder of a run without lid, e.g. "
                                 "results/paper",
                                 o.self_weight.string()));
  plan.self_weight = o.self_weight;
  RunOptions run;
  run.out = o.out.empty() ? std::filesystem::path("results") / (configuration_name(o.config, o.overrides) + "-sweep") : o.out;
  run.force = o.force;
  run.quiet = o.quiet;
  run.parallel_runs = o.threads;
  int rank = 0, ranks = 1;
#ifdef SHEARBOX_HAVE_MPI
  // Only under a launcher: a plain run stays free of MPI start-up.
  const bool launched = std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE");
  if (launched) {
    MPI_Init(&argc, &argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  }
  auto barrier = [&] {
    if (launched) MPI_Barrier(MPI_COMM_WORLD);
  };
  try {
    run_sweep(plan, run, rank, ranks, barrier);
  } catch (...) {
    if (launched) MPI_Abort(MPI_COMM_WORLD, 1);
    throw;
  }
  if (launched) MPI_Finalize();
#else
  (void)argc;
  (void)argv;
  run_sweep(plan, run);
#endif
  if (rank == 0)
    std::printf("sweep: %zu runs over %d rank(s)\nresults: %s (sweep.json; `shearbox report %s` for the Coulomb fit)\n",
                sweep_items(plan).size(), ranks, run.out.string().c_str(), run.out.string().c_str());
  return 0;
}

}  // namespace shearbox
