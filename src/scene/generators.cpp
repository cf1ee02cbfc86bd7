#include "scene/generators.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "engine/geometry.hpp"

namespace shearbox {

std::size_t add_random_grains(Grains& grains, const Walls& walls, Region region, std::size_t count, RadiusSpec radius,
                              double density, std::uint32_t material, Random& rng, std::size_t max_attempts) {
  // A hash grid of cells one largest diameter wide finds the possible overlaps of a new grain.
  const double r_big = radius.radius * (1.0 + radius.spread);
  double cell = 2.0 * r_big;
  for (double r : grains.radius) cell = std::max(cell, 2.0 * r);
  // A scene the reader has already refused may still get here with a radius of zero or below;
  // nothing can be placed then, and the grid below needs a cell above zero.
  if (!(cell > 0.0) || !std::isfinite(cell)) return 0;
  // Cell index of a coordinate, clamped so that any finite or infinite value converts safely.
  auto cell_of = [&](double v) { return std::int64_t(std::clamp(std::floor(v / cell), -1e9, 1e9)); };
  auto key = [&](double x, double y) { return (cell_of(x) << 32) ^ (cell_of(y) & 0xffffffff); };
  std::unordered_multimap<std::int64_t, std::uint32_t> grid;
  for (std::size_t i = 0; i < grains.size(); ++i) grid.emplace(key(grains.pos[i].x, grains.pos[i].y), std::uint32_t(i));

  auto fits = [&](double x, double y, double r) {
    for (const Wall& w : walls)
      if (closest_on_segment({x, y}, w.a, w.b).distance2 < r * r) return false;
    const std::int64_t cx = cell_of(x), cy = cell_of(y);
    for (std::int64_t dy = -1; dy <= 1; ++dy)
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
        const auto range = grid.equal_range(((cx + dx) << 32) ^ ((cy + dy) & 0xffffffff));
        for (auto it = range.first; it != range.second; ++it) {
          const std::uint32_t j = it->second;
          const double ex = grains.pos[j].x - x, ey = grains.pos[j].y - y, reach = grains.radius[j] + r;
          if (ex * ex + ey * ey < reach * reach) return false;
        }
      }
    return true;
  };

  std::size_t placed = 0;
  for (; placed < count; ++placed) {
    const double r = radius.draw(rng);
    bool ok = false;
    for (std::size_t attempt = 0; attempt < max_attempts && !ok; ++attempt) {
      const double x = rng.uniform(region.x0 + r, region.x1 - r), y = rng.uniform(region.y0 + r, region.y1 - r);
      if (fits(x, y, r)) {
        grid.emplace(key(x, y), std::uint32_t(grains.size()));
        grains.add({x, y}, {}, r, density, material);
        ok = true;
      }
    }
    if (!ok) break;
  }
  return placed;
}

void add_lattice_grains(Grains& grains, LatticeKind kind, Vec2 origin, double spacing, std::size_t nx, std::size_t ny,
                        RadiusSpec radius, double density, std::uint32_t material, Random& rng) {
  const double row_height = kind == LatticeKind::hex ? spacing * std::sqrt(3.0) / 2.0 : spacing;
  for (std::size_t row = 0; row < ny; ++row)
    for (std::size_t col = 0; col < nx; ++col) {
      const double shift = kind == LatticeKind::hex && row % 2 == 1 ? 0.5 * spacing : 0.0;
      grains.add({origin.x + double(col) * spacing + shift, origin.y + double(row) * row_height}, {}, radius.draw(rng),
                 density, material);
    }
}

}  // namespace shearbox
