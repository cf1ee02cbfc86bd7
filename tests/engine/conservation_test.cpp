// Conservation laws: energy of an undamped frictionless gas, momentum of a colliding cluster,
// and the centre of mass of a touching cluster in free fall.
#include <gtest/gtest.h>

#include <cmath>

#include "paper_constants.hpp"
#include "scene/generators.hpp"

namespace shearbox::test {
namespace {

TEST(Energy, UndampedFrictionlessGasInAClosedBoxKeepsItsEnergy) {
  const ContactLaw elastic{20000.0, 0.0, 0.0, 0.0, 0.0};
  const double side = 0.02;
  Walls walls{Wall{.name = "floor", .a = {0, 0}, .b = {side, 0}, .material = 1},
              Wall{.name = "roof", .a = {0, side}, .b = {side, side}, .material = 1},
              Wall{.name = "left", .a = {0, 0}, .b = {0, side}, .material = 1},
              Wall{.name = "right", .a = {side, 0}, .b = {side, side}, .material = 1}};
  Grains g;
  Random rng(5);
  add_random_grains(g, walls, {0, 0, side, side}, 100, {kRadius, 0.0}, kDensity, 0, rng);
  for (Velocity& v : g.vel) v = {rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), 0.0};
  // dt = 1/200 of the grain-grain contact duration (energy errors are per collision, O(dt)).
  const double dt = no_tension_impact(elastic.kn, 0.0, kMass / 2.0).duration / 200.0;
  World world(std::move(g), std::move(walls), paper_laws(elastic, {30000.0, 0.0, 0.0, 0.0, 0.0}), settings(dt));
  const double e0 = world.kinetic_energy() + world.elastic_energy();
  double worst = 0.0;
  for (int block = 0; block < 100; ++block) {
    world.run(1000);
    worst = std::max(worst, std::abs(world.kinetic_energy() + world.elastic_energy() - e0) / e0);
  }
  EXPECT_EQ(world.step_count(), 100000u);
  EXPECT_LT(worst, 1e-3);
}

struct Momentum {
  double px = 0, py = 0, l = 0;  // l: angular momentum about the origin, spins included
};
Momentum momentum(const Grains& g) {
  Momentum m;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double mass = g.mass(i);
    m.px += mass * g.vel[i].vx;
    m.py += mass * g.vel[i].vy;
    m.l += mass * (g.pos[i].x * g.vel[i].vy - g.pos[i].y * g.vel[i].vx) + g.inertia(i) * g.vel[i].w;
  }
  return m;
}

TEST(Momentum, CollidingClusterKeepsLinearAndAngularMomentumToRoundOff) {
  // Two clusters with spin collide with Table 1's damping and friction at the paper's step.
  Grains g;
  Random rng(11);
  add_random_grains(g, {}, {0, 0, 0.01, 0.01}, 60, {kRadius, 0.2}, kDensity, 0, rng);
  for (std::size_t i = 0; i < g.size(); ++i)
    g.vel[i] = {g.pos[i].x < 0.005 ? 0.3 : -0.3, rng.uniform(-0.1, 0.1), rng.uniform(-200.0, 200.0)};
  World world(std::move(g), {}, paper_laws(), settings(1e-4));
  const Momentum before = momentum(world.grains());
  double scale_p = 0.0;
  for (std::size_t i = 0; i < world.grains().size(); ++i) scale_p += world.grains().mass(i) * 0.3;
  std::size_t contacts = 0;  // the most contacts at once: they did collide
  for (int s = 0; s < 2000; ++s) {
    world.step();
    std::size_t now = 0;
    for (std::size_t k = 0; k < world.pairs().size(); ++k) now += world.pairs().active[k];
    contacts = std::max(contacts, now);
  }
  const Momentum after = momentum(world.grains());
  EXPECT_GT(contacts, 20u);
  EXPECT_NEAR(after.px, before.px, 1e-13 * scale_p);
  EXPECT_NEAR(after.py, before.py, 1e-13 * scale_p);
  EXPECT_NEAR(after.l, before.l, 1e-13 * scale_p * 0.01);
}

TEST(FreeFall, TouchingClusterFallsAtG) {
  // A cluster of slightly overlapping grains, some sliding on each other, falls freely: its
  // centre of mass accelerates at g, also at the paper's step with Table 1's damping.
  for (double dt : {1e-5, 1e-4}) {
    Grains g;
    Random rng(3);
    for (int row = 0; row < 4; ++row)
      for (int col = 0; col < 5; ++col)
        g.add({col * 0.99e-3 + (row % 2) * 0.5e-3, row * 0.86e-3}, {rng.uniform(-0.05, 0.05), 0.0, rng.uniform(-50.0, 50.0)},
              kRadius, kDensity, 0);
    World world(std::move(g), {}, paper_laws(), settings(dt, {0.0, -9.81}));
    auto vcm = [&] {
      double p = 0, m = 0;
      for (std::size_t i = 0; i < world.grains().size(); ++i) {
        p += world.grains().mass(i) * world.grains().vel[i].vy;
        m += world.grains().mass(i);
      }
      return p / m;
    };
    const double v0 = vcm();
    const auto steps = std::uint64_t(std::llround(0.05 / dt));
    world.run(steps);
    const double a = (vcm() - v0) / (double(steps) * dt);
    // The contact forces cancel pair by pair (to round-off, as the momentum test above finds):
    // only gravity moves the centre of mass. 1e-9 of g leaves room for the round-off of 500 to 5000
    // steps' sums and none for a leak or a mis-scaled gravity.
    EXPECT_NEAR(a, -9.81, 9.81e-9) << "dt " << dt;
  }
}

}  // namespace
}  // namespace shearbox::test
