#pragma once
// N disks of the paper in a hex lattice of touching disks, 60 rows deep, on the floor between two
// walls, under gravity: about three candidates a grain, and a bed that presses together in its
// first steps. 30 000 grains make a bed 0.5 m wide, two tiles a region (NeighborList); 90 000 or
// more hold lists beyond the caches (kPrefetchPairs).
#include <cmath>
#include <cstddef>
#include <utility>

#include "paper_constants.hpp"

namespace shearbox::test {

inline World touching_lattice(std::size_t n, Scheme scheme, double dt) {
  const std::size_t rows = 60, cols = (n + rows - 1) / rows;
  const double width = 2.0 * kRadius * double(cols) + kRadius;
  Grains g;
  for (std::size_t j = 0; j < rows; ++j)
    for (std::size_t i = 0; i < cols && g.size() < n; ++i)
      g.add({kRadius * (1.0 + 2.0 * double(i) + double(j % 2)), kRadius * (1.0 + std::sqrt(3.0) * double(j))}, {},
            kRadius, kDensity, 0);
  Walls walls{Wall{.name = "left", .a = {0, 0}, .b = {0, 0.12}, .material = 1},
              Wall{.name = "right", .a = {width, 0}, .b = {width, 0.12}, .material = 1},
              Wall{.name = "floor", .a = {-0.01, 0}, .b = {width + 0.01, 0}, .material = 1}};
  WorldSettings s = settings(dt, {0.0, -9.81});
  s.integrator.scheme = scheme;
  s.integrator.tolerance = 1e-6;  // the paper run's
  s.integrator.max_sweeps = 50;
  return World(std::move(g), std::move(walls), paper_laws(), s);
}

}  // namespace shearbox::test
