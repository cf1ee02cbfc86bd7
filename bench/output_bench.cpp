// Google Benchmark program for the recording's largest cost in the paper run: its snapshots (five
// files of text each, written on one thread while the other waits; docs/performance.md). The bed
// is the engine benchmarks' (bench/lattice_bed.hpp) pressed together, so that every grain has its
// contacts, as in the paper's box.
//   BM_FormatSnapshot the text of a snapshot's five files (grains, contacts, surface), all of it
//                     or one of the two shares that a run's two threads format at once;
//   BM_WriteSnapshot  the five files captured from the world, formatted and written, into a
//                     folder under the system's temporary directory.
// Bytes per second are the files'. The text's memory is kept from one snapshot to the next, as
// the run keeps it.
//   build/bench/bench/output_bench [--benchmark_min_time=0.5s]
// SHEARBOX_BENCH_GRAINS=300 limits the bed to that many grains (the ctest smoke test).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <unistd.h>

#include "lattice_bed.hpp"
#include "output/snapshot_writer.hpp"

using namespace shearbox;

namespace {

World bed(benchmark::State& state) { return bench::pressed_bed(bench::capped_grains(std::size_t(state.range(0)))); }

const SurfaceProfile kSurface{{0.0, 0.03}, {0.001, 0.031}};  // made up: the bed has no box

void BM_FormatSnapshot(benchmark::State& state) {
  SnapshotState snapshot;
  capture_snapshot(bed(state), snapshot);
  snapshot.surface = kSurface;
  const auto share = SnapshotShare(state.range(1));
  state.SetLabel(share == SnapshotShare::all ? "all" : share == SnapshotShare::first ? "first (CSV)" : "second (VTP)");
  SnapshotText text;
  std::size_t bytes = 0;
  for (auto _ : state) {
    format_snapshot(snapshot, SnapshotPaths{"snapshots", 0}, share, text);
    bytes = text.grains_csv.size() + text.contacts_csv.size() + text.surface_csv.size() + text.grains_vtp.size() +
            text.contacts_vtp.size();
  }
  state.SetBytesProcessed(std::int64_t(bytes) * std::int64_t(state.iterations()));
}

void BM_WriteSnapshot(benchmark::State& state) {
  const World w = bed(state);
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("shearbox_output_bench_" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  const SnapshotPaths paths{folder, 0};
  std::uintmax_t bytes = 0;
  SnapshotState snapshot;  // both kept from one snapshot to the next, as a run keeps them
  SnapshotText text;
  for (auto _ : state) {
    capture_snapshot(w, snapshot);
    snapshot.surface = kSurface;
    format_snapshot(snapshot, paths, SnapshotShare::all, text);
    write_snapshot_text(text, paths);
    state.PauseTiming();
    bytes = 0;
    for (const auto& f : std::filesystem::directory_iterator(folder)) bytes += f.file_size();
    state.ResumeTiming();
  }
  std::filesystem::remove_all(folder);
  state.SetBytesProcessed(std::int64_t(bytes) * std::int64_t(state.iterations()));
}

}  // namespace

BENCHMARK(BM_FormatSnapshot)
    ->Args({3000, int(SnapshotShare::all)})
    ->Args({3000, int(SnapshotShare::first)})
    ->Args({3000, int(SnapshotShare::second)})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteSnapshot)->Arg(3000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
