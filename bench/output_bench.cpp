// Google Benchmark program for the recording's largest cost in the paper run: its snapshots (five
// files of text each, written on one thread while the other waits; docs/performance.md). The bed
// is the engine benchmarks' (bench/lattice_bed.hpp) pressed together, so that every grain has its
// contacts, as in the paper's box.
//   BM_WriteSnapshot  the five files of one snapshot (grains, contacts, surface), into a folder
//                     under the system's temporary directory; bytes per second are the files'.
//   build/bench/bench/output_bench [--benchmark_min_time=0.5s]
// SHEARBOX_BENCH_GRAINS=300 limits the bed to that many grains (the ctest smoke test).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <unistd.h>

#include "lattice_bed.hpp"
#include "output/snapshot_writer.hpp"

using namespace shearbox;

namespace {

void BM_WriteSnapshot(benchmark::State& state) {
  std::size_t n = std::size_t(state.range(0));
  if (const char* cap = std::getenv("SHEARBOX_BENCH_GRAINS")) n = std::min<std::size_t>(n, std::strtoull(cap, nullptr, 10));
  WorldSettings s;
  s.adapt_threads = false;
  s.dt = 1e-4;
  World w = bench::lattice_bed(n, s);
  w.run(100);  // pressed together: every grain in contact
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("shearbox_output_bench_" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  const SurfaceProfile surface{{0.0, 0.03}, {0.001, 0.031}};
  const SnapshotPaths paths{folder, 0};
  std::uintmax_t bytes = 0;
  for (auto _ : state) {
    write_snapshot(w, surface, paths);
    state.PauseTiming();
    bytes = 0;
    for (const auto& f : std::filesystem::directory_iterator(folder)) bytes += f.file_size();
    state.ResumeTiming();
  }
  std::filesystem::remove_all(folder);
  state.SetBytesProcessed(std::int64_t(bytes) * std::int64_t(state.iterations()));
}

}  // namespace

BENCHMARK(BM_WriteSnapshot)->Arg(3000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
