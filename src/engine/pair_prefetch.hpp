#pragma once
// Which arrays each pass of the vector kernels streams, asked for every eight candidates from k
// on a long list (PairView::prefetch): one list a pass, shared by the AVX2 and AVX-512 kernels so
// that the two cannot drift apart. Forced inline for the reason prefetch.hpp gives.
#include <cstddef>

#include "engine/pair_kernels.hpp"
#include "engine/prefetch.hpp"

namespace shearbox {

// A pass that finds the geometry: the spring pass (own_n, own_t: the gains) and the explicit
// passes (the starting relative velocities).
__attribute__((always_inline)) inline void prefetch_geometry_pass(const PairView& p, std::size_t k, const double* own_n,
                                                                  const double* own_t) {
  prefetch_lines(k, p.i, p.j, p.law, p.xi, p.active, p.sliding, p.nx, p.ny, p.arm_i, p.arm_j, p.spring_n, p.spring_t,
                 own_n, own_t, p.dash_n, p.dash_t);
}

// A Gauss-Seidel sweep, which reads no stretch.
__attribute__((always_inline)) inline void prefetch_sweep(const PairView& p, std::size_t k) {
  prefetch_lines(k, p.i, p.j, p.law, p.active, p.sliding, p.nx, p.ny, p.arm_i, p.arm_j, p.spring_n, p.spring_t,
                 p.gain_n, p.gain_t, p.dash_n, p.dash_t);
}

// What a sweep reads of the pairs [begin, end), all at once.
__attribute__((always_inline)) inline void prefetch_sweep_run(const PairView& p, std::size_t begin, std::size_t end) {
  prefetch_runs(begin, end, p.i, p.j, p.law, p.active, p.sliding, p.nx, p.ny, p.arm_i, p.arm_j, p.spring_n, p.spring_t,
                p.gain_n, p.gain_t, p.dash_n, p.dash_t);
}

// The finishing pass.
__attribute__((always_inline)) inline void prefetch_finish(const PairView& p, std::size_t k) {
  prefetch_lines(k, p.i, p.j, p.law, p.xi, p.active, p.sliding, p.nx, p.ny, p.arm_i, p.arm_j, p.spring_t, p.dash_n,
                 p.dash_t);
}

}  // namespace shearbox
