#include "engine/grain_kernels.hpp"

#include <algorithm>

namespace shearbox {

void start_grains_scalar(Velocity* vel, Velocity* vel_old, std::size_t begin, std::size_t end, double dt, Vec2 g) {
  for (std::size_t i = begin; i < end; ++i) {
    vel_old[i] = vel[i];
    vel[i].vx += dt * g.x;
    vel[i].vy += dt * g.y;
    vel[i].moved = 0.0;
  }
}

// Finite: x - x is 0 for a finite x, NaN otherwise (a NaN velocity makes a NaN position, so the
// positions and angles tell it all). The new values are tested as computed: reading them back
// from memory would wait on the stores.
DriftResult drift_grains_scalar(Position* pos, double* angle, const Velocity* vel, const Position* ref,
                                std::size_t begin, std::size_t end, double dt) {
  double any[4] = {};  // four sums, so that the additions do not wait on each other
  double move2 = 0.0;
  for (std::size_t i = begin; i < end; ++i) {
    const Velocity v = vel[i];
    const double x = pos[i].x + dt * v.vx, y = pos[i].y + dt * v.vy;
    const double a = angle[i] + dt * v.w;
    pos[i] = {x, y};
    angle[i] = a;
    any[i & 3] += (x - x) + (y - y) + (a - a);
    const double dx = x - ref[i].x, dy = y - ref[i].y;
    move2 = std::max(move2, dx * dx + dy * dy);
  }
  return {any[0] + any[1] + any[2] + any[3] == 0.0, move2};
}

}  // namespace shearbox
