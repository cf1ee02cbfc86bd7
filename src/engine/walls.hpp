#pragma once
// Walls are two-sided line segments with rounded ends. Each moves rigidly with a velocity that
// the driver may change between steps (prescribed motion); the engine integrates its position
// and reports the force and torque the grains put on it.
#include <cstdint>
#include <string>
#include <vector>

#include "engine/vec2.hpp"

namespace shearbox {

struct Wall {
  std::string name;
  Vec2 a, b;              // end points, m
  Vec2 velocity;          // m/s, prescribed
  std::uint32_t material = 0;
  // Output of the last step: force and torque (about end point a) exerted BY the grains ON the
  // wall, N/m and N m/m.
  Vec2 force;
  double torque = 0.0;
  Vec2 displacement;      // total displacement since the start, m
};

using Walls = std::vector<Wall>;

}  // namespace shearbox
