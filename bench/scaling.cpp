// Cost per grain-step and memory per grain against the number of grains: the bed of
// lattice_bed.hpp (N disks of the paper, Table 1, 60 rows deep in a box as wide as N needs).
// The bed first presses together under gravity for `warmup` steps; the next `steps` are timed.
// The scheme is the default implicit one at the paper's step (dt = 1e-4 s), or the explicit one at
// the converged step of the LAMMPS peer (dt = 2.5e-5 s, where it is stable with Table 1's damping).
// Run one N per process, so that the peak resident memory is that of that bed alone:
//   build/release/bench/scaling N [steps=200] [warmup=100] [implicit|explicit]
// prints one line: grains, steps, seconds, particle-steps/s, ns per grain-step, peak bytes per
// grain, sweeps per step, candidates per grain, rebuilds and their seconds, threads. bench/scaling.sh runs the table.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <omp.h>

#include "engine/memory_reuse.hpp"
#include "engine/world.hpp"
#include "lattice_bed.hpp"

using namespace shearbox;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: scaling N [steps=200] [warmup=100] [implicit|explicit]\n");
    return 2;
  }
  const auto n = std::size_t(std::strtoull(argv[1], nullptr, 10));
  const auto steps = std::uint64_t(argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 200);
  const auto warmup = std::uint64_t(argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 100);
  const std::string scheme = argc > 4 ? argv[4] : "implicit";
  if (scheme != "implicit" && scheme != "explicit") {
    std::fprintf(stderr, "scaling: scheme '%s' is neither implicit nor explicit\n", scheme.c_str());
    return 2;
  }
  keep_freed_memory_for_reuse(n);  // as the command line does (scenarios/world_setup.cpp)
  WorldSettings s;
  s.adapt_threads = false;  // the threads asked for, throughout
  s.dt = scheme == "explicit" ? 2.5e-5 : 1e-4;
  if (scheme == "explicit") s.integrator.scheme = Scheme::explicit_euler;
  World w = bench::lattice_bed(n, s);
  w.run(warmup);
  const std::uint64_t sweeps0 = w.solver_stats().sweeps, rebuilds0 = w.neighbor_list().rebuilds();
  const double rebuild_seconds0 = w.rebuild_seconds();
  const auto start = std::chrono::steady_clock::now();
  w.run(steps);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double peak_bytes = double(usage.ru_maxrss) * 1024.0;
  const double grain_steps = double(n) * double(steps);
  std::printf("grains=%zu steps=%llu seconds=%.3f particle_steps_per_s=%.4g ns_per_grain_step=%.1f "
              "peak_bytes_per_grain=%.0f sweeps_per_step=%.2f candidates_per_grain=%.2f rebuilds=%llu rebuild_seconds=%.3f threads=%d scheme=%s "
              "dt=%g\n",
              n, static_cast<unsigned long long>(steps), seconds, grain_steps / seconds, 1e9 * seconds / grain_steps,
              peak_bytes / double(n), double(w.solver_stats().sweeps - sweeps0) / double(steps),
              double(w.pairs().size() + w.wall_contacts().size()) / double(n),
              static_cast<unsigned long long>(w.neighbor_list().rebuilds() - rebuilds0), w.rebuild_seconds() - rebuild_seconds0,
              omp_get_max_threads(), scheme.c_str(),
              w.dt());
  return 0;
}
