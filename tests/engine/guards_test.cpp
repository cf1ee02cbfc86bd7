// Guards of a run: each kind of violation is found, named with the step and the grain ids, and a
// healthy state passes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "engine/guards.hpp"
#include "paper_constants.hpp"

namespace shearbox::test {
namespace {

World two_grains(double gap, Vec2 v0 = {}, Vec2 v1 = {}) {
  Grains g;
  g.add({0.0, 0.0}, {v0.x, v0.y, 0.0}, kRadius, kDensity, 0);
  g.add({2.0 * kRadius + gap, 0.0}, {v1.x, v1.y, 0.0}, kRadius, kDensity, 0);
  Walls walls{Wall{.name = "floor", .a = {-0.01, -kRadius}, .b = {0.01, -kRadius}, .material = 1}};
  return World(std::move(g), std::move(walls), paper_laws(), settings(1e-5));
}

GuardSettings box(double half = 0.01) {
  GuardSettings s;
  s.xmin = -half, s.ymin = -half, s.xmax = half, s.ymax = half;
  return s;
}

TEST(Guards, HealthyStatePasses) {
  World world = two_grains(1e-4);
  world.run(10);
  EXPECT_TRUE(state_is_finite(world));
  EXPECT_FALSE(check_guards(world, box()).has_value());
}

TEST(Guards, NonFiniteVelocityNamesTheGrain) {
  World world = two_grains(1e-4);
  world.run(3);
  world.grains().vel[1].vy = std::numeric_limits<double>::quiet_NaN();
  const std::uint32_t id = world.grains().id[1];
  EXPECT_FALSE(state_is_finite(world));
  const auto v = check_guards(world, box());
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->step, 3u);
  EXPECT_EQ(v->grain_ids, std::vector<std::uint32_t>{id});
  EXPECT_NE(v->what.find("non-finite"), std::string::npos) << v->what;
}

// The run loops rely on the step's own verdict rather than a pass over the grains.
TEST(Guards, StepReportsTheNonFiniteStateItWrote) {
  World world = two_grains(1e-4);
  world.run(3);
  EXPECT_TRUE(world.last_step_finite());
  world.grains().vel[0].w = std::numeric_limits<double>::infinity();
  world.step();
  EXPECT_FALSE(world.last_step_finite());
  EXPECT_FALSE(state_is_finite(world));
}

TEST(Guards, InfinitePositionIsNonFinite) {
  World world = two_grains(1e-4);
  world.grains().pos[0].x = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(state_is_finite(world));
  ASSERT_TRUE(check_guards(world, box()).has_value());
}

TEST(Guards, DeepOverlapNamesBothGrains) {
  // Head-on at 5 m/s with the paper's stiffness: the pair sinks deeper than half a radius.
  World world = two_grains(0.0, {5.0, 0.0}, {-5.0, 0.0});
  double deepest = 0.0;
  std::optional<GuardViolation> v;
  for (int k = 0; k < 200 && !v; ++k) {
    world.step();
    for (std::size_t c = 0; c < world.pairs().size(); ++c)
      if (world.pairs().active[c]) deepest = std::max(deepest, world.pairs().overlap(c, world.grains().radius[world.pairs().first[c]]) / kRadius);
    v = check_guards(world, box());
  }
  ASSERT_TRUE(v.has_value()) << "deepest overlap " << deepest;
  EXPECT_EQ(v->grain_ids, (std::vector<std::uint32_t>{0, 1}));
  EXPECT_NE(v->what.find("overlap"), std::string::npos) << v->what;
  EXPECT_NE(v->what.find("limit 0.5"), std::string::npos) << v->what;
}

TEST(Guards, GrainOutsideTheDomain) {
  World world = two_grains(1e-3);
  world.grains().pos[1].y = 0.02;
  const auto v = check_guards(world, box());
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->grain_ids, std::vector<std::uint32_t>{world.grains().id[1]});
  EXPECT_NE(v->what.find("left the domain"), std::string::npos) << v->what;
}

TEST(Guards, SameStateSameViolation) {
  World a = two_grains(1e-3), b = two_grains(1e-3);
  a.grains().pos[0].y = b.grains().pos[0].y = -0.5;
  a.grains().pos[1].y = b.grains().pos[1].y = 0.5;
  const auto va = check_guards(a, box()), vb = check_guards(b, box());
  ASSERT_TRUE(va && vb);
  EXPECT_EQ(va->what, vb->what);
  EXPECT_EQ(va->grain_ids, (std::vector<std::uint32_t>{0, 1}));
}

}  // namespace
}  // namespace shearbox::test
