#include "measure/love_weber.hpp"

namespace shearbox {
namespace {

void add_outer(Tensor2& t, Vec2 a, Vec2 b) {
  t.xx += a.x * b.x;
  t.xy += a.x * b.y;
  t.yx += a.y * b.x;
  t.yy += a.y * b.y;
}

Tensor2 scaled(Tensor2 t, double s) { return {s * t.xx, s * t.xy, s * t.yx, s * t.yy}; }

bool centre_inside(const Grains& grains, std::size_t i, const Rect& window) {
  return window.contains(grains.pos[i].x, grains.pos[i].y);
}

Vec2 centre(const Grains& grains, std::size_t i) { return {grains.pos[i].x, grains.pos[i].y}; }

// Visits every (grain in the window, active contact of it) once, with the force on that grain,
// the contact point and the contact normal.
template <class Visit>
void for_each_contact_of_window(const World& world, const Rect& window, Visit&& visit) {
  const Grains& grains = world.grains();
  const ContactSet& pairs = world.pairs();
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (!pairs.active[k]) continue;
    const std::size_t i = pairs.first[k], j = pairs.second[k];
    const bool in_i = centre_inside(grains, i, window), in_j = centre_inside(grains, j, window);
    if (!in_i && !in_j) continue;
    const Vec2 f = world.pair_force(k), p = world.pair_point(k), n{pairs.nx[k], pairs.ny[k]};
    if (in_i) visit(centre(grains, i), f, p, n);
    if (in_j) visit(centre(grains, j), Vec2{-f.x, -f.y}, p, n);
  }
  const ContactSet& walls = world.wall_contacts();
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const std::size_t i = walls.first[k];
    if (!walls.active[k] || !centre_inside(grains, i, window)) continue;
    visit(centre(grains, i), world.wall_contact_force(k), world.wall_contact_point(k), Vec2{walls.nx[k], walls.ny[k]});
  }
}

}  // namespace

Tensor2 love_weber_stress(const World& world, const Rect& window) {
  Tensor2 sum;
  for_each_contact_of_window(world, window,
                             [&](Vec2 c, Vec2 f, Vec2 p, Vec2) { add_outer(sum, f, p - c); });
  return scaled(sum, -1.0 / window.area());
}

Tensor2 fabric(const World& world, const Rect& window) {
  Tensor2 sum;
  std::size_t count = 0;
  for_each_contact_of_window(world, window, [&](Vec2, Vec2, Vec2, Vec2 n) {
    add_outer(sum, n, n);
    ++count;
  });
  return count == 0 ? Tensor2{} : scaled(sum, 1.0 / static_cast<double>(count));
}

}  // namespace shearbox
