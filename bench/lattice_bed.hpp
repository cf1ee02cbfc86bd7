#pragma once
// The benchmarks' bed: N disks of the paper (1 mm, 1607 kg/m^3, 1 m deep) 60 rows deep, from a hex lattice
// of touching disks, in a box as wide as N needs (a 1 000 000-grain bed is 16.7 m wide), with the
// paper's Table 1 between grains and against the walls. One definition, so that engine_bench and
// scaling time the same bed.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <utility>

#include "engine/world.hpp"

namespace shearbox::bench {

// Table 1, with its dashpots scaled by `damping` (0.5: the LAMMPS peer's half damping).
inline ContactLawTable table1_laws(double damping = 1.0) {
  ContactLawTable laws(2);  // material 0 the grains, 1 the walls
  laws.set(0, 0, {20000, 5000, damping * 7.10, damping * 3.55, 1.0});
  laws.set(0, 1, {30000, 7500, damping * 8.70, damping * 4.35, 0.5});
  laws.set(1, 1, {});
  return laws;
}

// The bed as placed (not yet pressed together), on the given settings, with Table 1.
inline World lattice_bed(std::size_t n, const WorldSettings& settings) {
  constexpr double kR = 0.5e-3, kRho = 1607.0;
  const std::size_t rows = std::min<std::size_t>(60, n), cols = (n + rows - 1) / rows;
  const double width = 2.0 * kR * double(cols) + kR;
  Grains g;
  for (std::size_t j = 0; j < rows; ++j)
    for (std::size_t i = 0; i < cols && g.size() < n; ++i)
      g.add({kR + 2.0 * kR * double(i) + (j % 2 ? kR : 0.0), kR + std::sqrt(3.0) * kR * double(j)}, {}, kR, kRho, 0);
  Walls walls{Wall{.name = "left", .a = {0, 0}, .b = {0, 0.12}, .material = 1},
              Wall{.name = "right", .a = {width, 0}, .b = {width, 0.12}, .material = 1},
              Wall{.name = "floor", .a = {-0.01, 0}, .b = {width + 0.01, 0}, .material = 1}};
  return World(std::move(g), std::move(walls), table1_laws(), settings);
}

// The bed pressed together under gravity on Table 1 at the paper's step (100 steps: every grain
// in contact), on the threads asked for throughout.
inline World pressed_bed(std::size_t n) {
  WorldSettings s;
  s.adapt_threads = false;
  s.dt = 1e-4;
  World w = lattice_bed(n, s);
  w.run(100);
  return w;
}

// A benchmark's bed size, capped by SHEARBOX_BENCH_GRAINS (the ctest smoke tests' 300 grains).
inline std::size_t capped_grains(std::size_t n) {
  if (const char* cap = std::getenv("SHEARBOX_BENCH_GRAINS")) n = std::min<std::size_t>(n, std::strtoull(cap, nullptr, 10));
  return n;
}

}  // namespace shearbox::bench
