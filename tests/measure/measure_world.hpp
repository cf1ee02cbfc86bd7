#pragma once
// Small worlds with the paper's constants (Table 1) for the measurement tests.
#include <numbers>
#include <utility>

#include "engine/world.hpp"

namespace shearbox::measure_test {

inline constexpr double kRadius = 0.5e-3;   // m
inline constexpr double kDensity = 1607.0;  // kg/m^3, disks 1 m deep
inline constexpr double kGravity = 9.81;    // m/s^2
inline const double kMass = disk_mass(kDensity, kRadius);

inline constexpr ContactLaw kGrainGrain{2e4, 5e3, 7.10, 3.55, 1.0};
inline constexpr ContactLaw kGrainWall{3e4, 7.5e3, 8.70, 4.35, 0.5};

// Material 0: grains; material 1: walls.
inline ContactLawTable paper_laws() {
  ContactLawTable laws(2);
  laws.set(0, 0, kGrainGrain);
  laws.set(0, 1, kGrainWall);
  laws.set(1, 1, ContactLaw{});
  return laws;
}

inline World make_world(Grains grains, Walls walls, Vec2 gravity) {
  WorldSettings s;
  s.dt = 1e-4;
  s.gravity = gravity;
  return World(std::move(grains), std::move(walls), paper_laws(), s);
}

inline Wall wall(const char* name, Vec2 a, Vec2 b) {
  return Wall{.name = name, .a = a, .b = b, .material = 1};
}

}  // namespace shearbox::measure_test
