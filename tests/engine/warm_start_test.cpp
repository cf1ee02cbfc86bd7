// The implicit scheme's extrapolated warm start (IntegratorSettings::extrapolate_warm_start): from
// the same state, a sheared bed's step needs fewer sweeps when they start from the extrapolated
// dashpot forces, and the step they solve is the one the plain warm start solves, to within the
// solver's tolerance. (Two runs that differ only in their warm start soon follow different paths
// through a granular bed, and the sweeps a path needs vary more from path to path than with the
// guess; so each step is solved both ways from the one state.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "engine/world_state.hpp"
#include "paper_constants.hpp"
#include "scene/generators.hpp"

namespace shearbox::test {
namespace {

constexpr double kWidth = 0.02, kHeight = 0.04;  // m
constexpr double kTolerance = 1e-6;              // m/s, the paper run's

// 400 grains placed at random in a 20 mm box at the paper's step and constants; the floor reaches
// past both side walls, so that it can move under them.
World bed() {
  Walls walls{Wall{.name = "floor", .a = {-kWidth, 0}, .b = {2 * kWidth, 0}, .material = 1},
              Wall{.name = "left", .a = {0, 0}, .b = {0, kHeight}, .material = 1},
              Wall{.name = "right", .a = {kWidth, 0}, .b = {kWidth, kHeight}, .material = 1}};
  Grains g;
  Random rng(3);
  EXPECT_EQ(add_random_grains(g, walls, {0, 0, kWidth, kHeight}, 400, {kRadius, 0.0}, kDensity, 0, rng), 400u);
  WorldSettings s = settings(1e-4, {0.0, -9.81});
  s.integrator.tolerance = kTolerance;
  s.integrator.max_sweeps = 50;
  return World(std::move(g), std::move(walls), paper_laws(), s);
}

// The bed settled for 0.3 s, then sheared by the floor moving at 1 mm/s for 0.02 s.
World sheared_bed() {
  World w = bed();
  w.run(3000);
  w.walls()[0].velocity = {1e-3, 0.0};
  w.run(200);
  EXPECT_EQ(w.solver_stats().unconverged_steps, 0u);
  return w;
}

// A copy of `w` whose next step starts from the last step's dashpot forces, not extrapolated.
World plain_copy(const World& w) {
  ByteWriter state;
  save_world_state(state, w);
  World copy = bed();
  ByteReader in(state.data());
  load_world_state(in, copy);
  IntegratorSettings plain = copy.settings().integrator;
  plain.extrapolate_warm_start = false;
  copy.set_integrator(plain);
  return copy;
}

TEST(ExtrapolatedWarmStart, FewerSweepsFromTheSameStates) {
  World w = sheared_bed();
  ASSERT_TRUE(w.settings().integrator.extrapolate_warm_start);  // the default
  std::uint64_t extrapolated = 0, plain = 0;
  const int steps = 500;
  for (int k = 0; k < steps; ++k) {
    World p = plain_copy(w);
    const std::uint64_t w0 = w.solver_stats().sweeps, p0 = p.solver_stats().sweeps;
    w.step();
    p.step();
    extrapolated += w.solver_stats().sweeps - w0;
    plain += p.solver_stats().sweeps - p0;
  }
  RecordProperty("sweeps_a_step_extrapolated", std::to_string(double(extrapolated) / steps));
  RecordProperty("sweeps_a_step_plain", std::to_string(double(plain) / steps));
  // Measured: 0.77 of the plain start's sweeps on this bed (2.57 against 3.35 a step).
  EXPECT_LT(double(extrapolated), 0.95 * double(plain)) << extrapolated << " sweeps against " << plain;
}

// Both ways stop when a sweep changes no velocity by more than the tolerance, and the sweeps
// converge geometrically: their velocities may differ by a few times the tolerance, not more
// (measured: 7.0e-8 m/s, 0.07 of it).
TEST(ExtrapolatedWarmStart, SolvesTheStepThePlainWarmStartSolves) {
  World w = sheared_bed();
  World p = plain_copy(w);
  w.step();
  p.step();
  double largest = 0.0;
  for (std::size_t i = 0; i < p.grains().size(); ++i) {
    const Velocity& a = w.grains().vel[i];
    const Velocity& b = p.grains().vel[i];
    largest = std::max({largest, std::abs(a.vx - b.vx), std::abs(a.vy - b.vy), kRadius * std::abs(a.w - b.w)});
  }
  EXPECT_GT(largest, 0.0) << "the extrapolated guess changed nothing";
  EXPECT_LT(largest, 10.0 * kTolerance);
}

}  // namespace
}  // namespace shearbox::test
