#pragma once
// Ways to make grains: a lattice, or random placement without overlap (random sequential
// addition, seeded), inside a rectangle and clear of the walls.
#include <cstdint>
#include <string>

#include "engine/grains.hpp"
#include "engine/walls.hpp"
#include "scene/random.hpp"

namespace shearbox {

struct RadiusSpec {
  double radius = 0.5e-3;  // m, the mean
  double spread = 0.0;     // relative half-width of a uniform distribution: r in [R(1-s), R(1+s)]
  double draw(Random& rng) const { return spread > 0.0 ? radius * (1.0 + spread * (2.0 * rng.uniform() - 1.0)) : radius; }
};

struct Region {
  double x0, y0, x1, y1;  // m
};

// Places `count` disks at random in the region, none overlapping another or a wall. Returns how
// many it placed (fewer when the region is too full after max_attempts tries a grain).
std::size_t add_random_grains(Grains& grains, const Walls& walls, Region region, std::size_t count,
                              RadiusSpec radius, double density, std::uint32_t material, Random& rng,
                              std::size_t max_attempts = 10000);

enum class LatticeKind { square, hex };

void add_lattice_grains(Grains& grains, LatticeKind kind, Vec2 origin, double spacing, std::size_t nx,
                        std::size_t ny, RadiusSpec radius, double density, std::uint32_t material, Random& rng);

}  // namespace shearbox
