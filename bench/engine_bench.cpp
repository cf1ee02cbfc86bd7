// Google Benchmark programs for the engine's three kernels, on a bed of N disks of the paper
// (Table 1, dt = 1e-4 s) pressed together under gravity from a hex lattice of touching disks, 60
// rows deep in a box as wide as N needs:
//   BM_ContactForces  one explicit step (contact geometry, springs and dashpots at v_n, drift)
//                     at half of Table 1's damping: the contact-force kernel without the solve;
//   BM_NeighborBuild  one rebuild of the Verlet list (cell grid, candidates, history, colouring);
//   BM_Integrator     one implicit step (geometry, springs, Gauss-Seidel sweeps to the default
//                     tolerance, finish, drift), the step every run takes.
// The step benchmarks run once for each kind of kernel the processor has (second argument, its
// name in the label: 0 scalar, 1 AVX2, 2 AVX-512), so that one run compares them on one machine.
// Items per second are particle-steps (or particle-rebuilds) per second.
//   build/bench/bench/engine_bench [--benchmark_filter=...] [--benchmark_min_time=0.5s]
// SHEARBOX_BENCH_GRAINS=300 limits the beds to that many grains (the ctest smoke test).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>

#include "engine/world.hpp"
#include "lattice_bed.hpp"

using namespace shearbox;

namespace {

World make_bed(std::size_t n, Scheme scheme) {
  World w = bench::pressed_bed(n);
  if (scheme == Scheme::explicit_euler) {
    // Same bed, explicit scheme with half of Table 1's damping (the LAMMPS peer's): the explicit
    // step is unstable at the full damping and this step.
    WorldSettings e = w.settings();
    e.integrator.scheme = Scheme::explicit_euler;
    World x(w.grains(), w.walls(), bench::table1_laws(0.5), e);
    x.run(2);
    return x;
  }
  return w;
}

// The kernels of the benchmark's second argument.
void use_kernels(World& w, benchmark::State& state) {
  const auto isa = VectorIsa(state.range(1));
  w.set_integrator(with_kernels(w.settings().integrator, isa));
  state.SetLabel(name_of(isa));
}

// Each bed size with each kind of kernel this processor runs.
void sizes_and_kernels(benchmark::internal::Benchmark* b) {
  for (std::int64_t n : {3000, 30000})
    for (VectorIsa isa : {VectorIsa::scalar, VectorIsa::avx2, VectorIsa::avx512})
      if (available(isa)) b->Args({n, std::int64_t(isa)});
}

std::size_t grains_arg(benchmark::State& state) { return bench::capped_grains(std::size_t(state.range(0))); }

void BM_ContactForces(benchmark::State& state) {
  World w = make_bed(grains_arg(state), Scheme::explicit_euler);
  use_kernels(w, state);
  for (auto _ : state) {
    w.step();
    benchmark::DoNotOptimize(std::as_const(w).grains().vel.data());
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(w.grains().size()));
  state.counters["candidates_per_grain"] = double(w.pairs().size()) / double(w.grains().size());
}

void BM_NeighborBuild(benchmark::State& state) {
  World w = make_bed(grains_arg(state), Scheme::implicit_dashpots);
  Grains g = w.grains();
  ContactSet pairs = w.pairs(), walls = w.wall_contacts();
  Colouring colouring;
  NeighborList list(w.settings().neighbor);
  for (auto _ : state) {
    list.rebuild(g, w.walls(), pairs, walls, colouring, 0, false, widest_vector_isa());
    benchmark::DoNotOptimize(pairs.first.data());
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(g.size()));
  state.counters["colours"] = double(colouring.colours());
}

void BM_Integrator(benchmark::State& state) {
  World w = make_bed(grains_arg(state), Scheme::implicit_dashpots);
  use_kernels(w, state);
  const std::uint64_t sweeps0 = w.solver_stats().sweeps, steps0 = w.solver_stats().steps;
  for (auto _ : state) {
    w.step();
    benchmark::DoNotOptimize(std::as_const(w).grains().vel.data());
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(w.grains().size()));
  state.counters["sweeps_per_step"] =
      double(w.solver_stats().sweeps - sweeps0) / double(std::max<std::uint64_t>(1, w.solver_stats().steps - steps0));
}

}  // namespace

BENCHMARK(BM_ContactForces)->Apply(sizes_and_kernels)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NeighborBuild)->Arg(3000)->Arg(30000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Integrator)->Apply(sizes_and_kernels)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
