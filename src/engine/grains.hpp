#pragma once
// Grains as structure-of-arrays. Hot solver state (velocity) is packed per grain because every
// contact update reads and writes the components of both of its grains together.
#include <cstdint>
#include <numbers>
#include <vector>

#include "engine/cache_line.hpp"

namespace shearbox {

struct Velocity {
  double vx = 0.0;  // m/s
  double vy = 0.0;  // m/s
  double w = 0.0;   // spin, rad/s, counter-clockwise positive
  // Within the implicit scheme's sweeps, the sum of this grain's velocity changes, |dvx| + |dvy|
  // + r |dw| (m/s), which tells a sweep which contacts it can leave out (World::solve_dashpots_
  // implicit). It rides in the velocity's own line, where the sweep reads and writes it with the
  // spin at no extra access; nothing else reads it.
  double moved = 0.0;
};
// 32 bytes in arrays that start on a cache line (Velocities), so that no record straddles two
// lines: from malloc's 16-byte alignment every other one would.
static_assert(sizeof(Velocity) == 32);
using Velocities = LineAlignedVector<Velocity>;

struct InverseMass {
  double mass = 0.0;     // 1/kg
  double inertia = 0.0;  // 1/(kg m^2)
};

struct Position {
  double x = 0.0;  // m
  double y = 0.0;  // m
};

// 2-D convention of DESIGN.md section 1: a disk is a cylinder 1 m deep.
inline double disk_mass(double density, double radius) {
  return density * std::numbers::pi * radius * radius;  // kg (per metre of depth)
}
inline double disk_inertia(double mass, double radius) { return 0.5 * mass * radius * radius; }

struct Grains {
  LineAlignedVector<Position> pos;  // centre
  Velocities vel;                  // translation and spin
  LineAlignedVector<double> angle;  // rad, integrated spin (for output only)
  LineAlignedVector<double> radius; // m
  LineAlignedVector<InverseMass> inverse;  // 1/m and 1/I, side by side: every contact visit reads both
  LineAlignedVector<std::uint32_t> material;
  LineAlignedVector<std::uint32_t> id;    // stable identity: index in the scene as given
  std::vector<std::int32_t> tag;    // free label kept with the grain (e.g. initial layer)

  std::size_t size() const { return pos.size(); }
  double mass(std::size_t i) const { return 1.0 / inverse[i].mass; }
  double inertia(std::size_t i) const { return 1.0 / inverse[i].inertia; }
  // Translation and spin, J/m.
  double kinetic_energy(std::size_t i) const {
    const Velocity& v = vel[i];
    return 0.5 * (v.vx * v.vx + v.vy * v.vy) / inverse[i].mass + 0.5 * v.w * v.w / inverse[i].inertia;
  }

  void add(Position p, Velocity v, double r, double density, std::uint32_t mat, std::int32_t label = 0) {
    const double m = disk_mass(density, r);
    pos.push_back(p);
    vel.push_back(v);
    angle.push_back(0.0);
    radius.push_back(r);
    inverse.push_back({1.0 / m, 1.0 / disk_inertia(m, r)});
    material.push_back(mat);
    id.push_back(static_cast<std::uint32_t>(id.size()));
    tag.push_back(label);
  }

  // Reorders every array by `order` (new index k takes old index order[k]).
  void permute(const LineAlignedVector<std::uint32_t>& order);
};

}  // namespace shearbox
