#include "engine/guards.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace shearbox {
namespace {

// x - x is 0 for a finite x and NaN otherwise; OR-ing the comparisons vectorises.
inline bool bad(double x) { return (x - x) != 0.0; }

// A grain's state is usable while its position is finite and its velocity and spin can be
// squared: past 1e154 m/s a finite speed has an infinite kinetic energy, and the recorded energies
// would be the first to say so, as an error of a CSV writer.
inline bool bad_grain(const Position& p, const Velocity& v) {
  return bad(p.x) | bad(p.y) | bad(v.vx * v.vx + v.vy * v.vy) | bad(v.w * v.w);
}

std::string id_list(const std::vector<std::uint32_t>& ids) {
  std::string s;
  const std::size_t shown = std::min<std::size_t>(ids.size(), 10);
  for (std::size_t k = 0; k < shown; ++k) s += (k ? ", " : "") + std::to_string(ids[k]);
  if (ids.size() > shown) s += fmt::format(" and {} more", ids.size() - shown);
  return s;
}

}  // namespace

bool state_is_finite(const World& world) {
  const Grains& g = world.grains();
  bool any = false;
  for (std::size_t i = 0; i < g.size(); ++i) any |= bad_grain(g.pos[i], g.vel[i]);
  for (const Wall& w : world.walls()) any |= bad(w.force.x) | bad(w.force.y) | bad(w.displacement.x) | bad(w.displacement.y);
  return !any;
}

std::optional<GuardViolation> check_guards(const World& world, const GuardSettings& s) {
  const Grains& g = world.grains();
  GuardViolation v;
  v.step = world.step_count();
  auto found = [&](std::string what) -> std::optional<GuardViolation> {
    std::sort(v.grain_ids.begin(), v.grain_ids.end());
    v.grain_ids.erase(std::unique(v.grain_ids.begin(), v.grain_ids.end()), v.grain_ids.end());
    v.what = fmt::format("{} (grains {})", what, id_list(v.grain_ids));
    return v;
  };

  // 1. Non-finite state.
  for (std::size_t i = 0; i < g.size(); ++i)
    if (bad_grain(g.pos[i], g.vel[i])) v.grain_ids.push_back(g.id[i]);
  if (!v.grain_ids.empty())
    return found(fmt::format("{} grains have a non-finite position, velocity or spin (or one too large to square: "
                             "its kinetic energy is not finite)",
                             v.grain_ids.size()));
  for (std::size_t w = 0; w < world.walls().size(); ++w) {
    const Wall& wall = world.walls()[w];
    if (bad(wall.force.x) || bad(wall.force.y) || bad(wall.displacement.x) || bad(wall.displacement.y)) {
      v.what = fmt::format("wall {} (\"{}\") has a non-finite force or displacement", w, wall.name);
      return v;
    }
  }

  // 2. Overlaps beyond the fraction of the smaller radius.
  double worst = 0.0;
  const ContactSet& pairs = world.pairs();
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (!pairs.active[k]) continue;
    const std::uint32_t i = pairs.first[k], j = pairs.second[k];
    const double fraction = pairs.overlap(k, g.radius[i]) / std::min(g.radius[i], g.radius[j]);
    if (fraction > s.max_overlap_fraction) {
      v.grain_ids.push_back(g.id[i]);
      v.grain_ids.push_back(g.id[j]);
      worst = std::max(worst, fraction);
    }
  }
  const ContactSet& walls = world.wall_contacts();
  for (std::size_t k = 0; k < walls.size(); ++k) {
    if (!walls.active[k]) continue;
    const std::uint32_t i = walls.first[k];
    const double fraction = walls.overlap(k, g.radius[i]) / g.radius[i];
    if (fraction > s.max_overlap_fraction) {
      v.grain_ids.push_back(g.id[i]);
      worst = std::max(worst, fraction);
    }
  }
  if (!v.grain_ids.empty())
    return found(fmt::format("overlap beyond the limit: {:.3g} of the smaller radius at worst, limit {:g} "
                             "(guards.max_overlap_fraction)",
                             worst, s.max_overlap_fraction));

  // 3. Grains outside the domain.
  for (std::size_t i = 0; i < g.size(); ++i)
    if (!(g.pos[i].x >= s.xmin && g.pos[i].x <= s.xmax && g.pos[i].y >= s.ymin && g.pos[i].y <= s.ymax))
      v.grain_ids.push_back(g.id[i]);
  if (!v.grain_ids.empty())
    return found(fmt::format("{} grains left the domain [{:g}, {:g}, {:g}, {:g}] m (guards.domain)", v.grain_ids.size(),
                             s.xmin, s.ymin, s.xmax, s.ymax));
  return std::nullopt;
}

}  // namespace shearbox
