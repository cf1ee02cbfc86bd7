#include "measure/free_surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "measure/window.hpp"

namespace shearbox {

std::vector<unsigned char> touching_grains(const World& world) {
  std::vector<unsigned char> touching(world.grains().size(), 0);
  const ContactSet& pairs = world.pairs();
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (!pairs.active[k]) continue;
    touching[pairs.first[k]] = 1;
    touching[pairs.second[k]] = 1;
  }
  const ContactSet& walls = world.wall_contacts();
  for (std::size_t k = 0; k < walls.size(); ++k)
    if (walls.active[k]) touching[walls.first[k]] = 1;
  return touching;
}

std::vector<SurfacePoint> free_surface(const World& world, double x0, double x1, double column_width) {
  const std::size_t columns = band_count(x1 - x0, column_width);
  if (columns == 0) return {};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<SurfacePoint> surface(columns);
  for (std::size_t c = 0; c < columns; ++c) {
    const double left = x0 + static_cast<double>(c) * column_width;
    surface[c] = {0.5 * (left + std::min(left + column_width, x1)), nan};
  }
  const Grains& grains = world.grains();
  const std::vector<unsigned char> touching = touching_grains(world);
  for (std::size_t i = 0; i < grains.size(); ++i) {
    const double x = grains.pos[i].x;
    if (!touching[i] || !(x >= x0 && x < x1)) continue;
    const std::size_t c = std::min(columns - 1, static_cast<std::size_t>((x - x0) / column_width));
    const double top = grains.pos[i].y + grains.radius[i];
    if (std::isnan(surface[c].y) || top > surface[c].y) surface[c].y = top;
  }
  return surface;
}

}  // namespace shearbox
