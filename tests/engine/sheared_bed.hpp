#pragma once
// A small sheared bed at the paper's step and constants, and copies of its state with other
// integrator settings: for tests that solve one step two ways from the same state (two runs that
// differ in how a step is solved soon follow different paths through a granular bed).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/world_state.hpp"
#include "paper_constants.hpp"
#include "scene/generators.hpp"

namespace shearbox::test {

constexpr double kShearedWidth = 0.02, kShearedHeight = 0.04;  // m
constexpr double kShearedTolerance = 1e-6;                     // m/s, the paper run's

// 400 grains placed at random in a 20 mm box; the floor reaches past both side walls, so that it
// can move under them.
inline World sheared_bed_at_rest() {
  Walls walls{Wall{.name = "floor", .a = {-kShearedWidth, 0}, .b = {2 * kShearedWidth, 0}, .material = 1},
              Wall{.name = "left", .a = {0, 0}, .b = {0, kShearedHeight}, .material = 1},
              Wall{.name = "right", .a = {kShearedWidth, 0}, .b = {kShearedWidth, kShearedHeight}, .material = 1}};
  Grains g;
  Random rng(3);
  EXPECT_EQ(add_random_grains(g, walls, {0, 0, kShearedWidth, kShearedHeight}, 400, {kRadius, 0.0}, kDensity, 0, rng),
            400u);
  WorldSettings s = settings(1e-4, {0.0, -9.81});
  s.integrator.tolerance = kShearedTolerance;
  s.integrator.max_sweeps = 50;
  return World(std::move(g), std::move(walls), paper_laws(), s);
}

// The bed settled for 0.3 s, then sheared by the floor moving at 1 mm/s for 0.02 s.
inline World sheared_bed() {
  World w = sheared_bed_at_rest();
  w.run(3000);
  w.walls()[0].velocity = {1e-3, 0.0};
  w.run(200);
  EXPECT_EQ(w.solver_stats().unconverged_steps, 0u);
  return w;
}

// A copy of `w`'s state whose integrator settings `change` edits, in a World that `make` builds
// as w was built.
template <class Change, class Make = World (*)()>
World copy_with(const World& w, Change&& change, Make&& make = sheared_bed_at_rest) {
  ByteWriter state;
  save_world_state(state, w);
  World copy = make();
  ByteReader in(state.data());
  load_world_state(in, copy);
  IntegratorSettings s = copy.settings().integrator;
  change(s);
  copy.set_integrator(s);
  return copy;
}

// The largest difference of two beds' velocities, |dvx|, |dvy| or r |dw|, m/s.
inline double largest_velocity_difference(const World& a, const World& b) {
  double largest = 0.0;
  for (std::size_t i = 0; i < a.grains().size(); ++i) {
    const Velocity& u = a.grains().vel[i];
    const Velocity& v = b.grains().vel[i];
    largest = std::max({largest, std::abs(u.vx - v.vx), std::abs(u.vy - v.vy), kRadius * std::abs(u.w - v.w)});
  }
  return largest;
}

}  // namespace shearbox::test
