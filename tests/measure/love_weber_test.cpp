// Love-Weber stress and fabric against closed forms: a column at rest under its weight, a grain
// squeezed by four walls, a grain dragged by a sliding floor, a diagonal contact.
#include "measure/love_weber.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "measure_world.hpp"

namespace shearbox {
namespace {

using namespace measure_test;

constexpr double r = kRadius, d = 2 * kRadius;

// A column of n grains on a floor at y = 0, run to rest (the slowest mode, the column on its
// springs, is critically damped or close to it and rings down in milliseconds; 0.5 s is ample).
World resting_column(int n) {
  Grains g;
  for (int i = 0; i < n; ++i) g.add({0.0, r + d * i}, {}, r, kDensity, 0);
  Walls walls{wall("floor", {-5 * d, 0.0}, {5 * d, 0.0})};
  World world = make_world(std::move(g), std::move(walls), {0.0, -kGravity});
  world.run(5000);
  return world;
}

// At rest the contact forces on a set S of grains balance their weight, and the contacts among
// them cancel in the sum (equal and opposite at one point); what is left is
//   sum_S sum_c f (x) (x_c - x_i) = sum_(c to outside S) f (x) x_c - sum_S (sum_c f) (x) x_i,
// so sigma_yy = (m g / A) sum_S (y_i - y_b), y_b the point of the one contact S has with what is
// below it (the column is vertical: every force is along y, so the other components are zero).
// The heights follow from the linear springs: the floor's overlap is n m g / kn_wall, the one
// under grain k (k >= 1) is (n - k) m g / kn; each contact point sits mid-overlap.
struct ColumnGeometry {
  std::vector<double> y;      // centres
  std::vector<double> y_low;  // contact point under each grain
};
ColumnGeometry column_geometry(int n) {
  const double w = kMass * kGravity;
  ColumnGeometry c;
  const double floor_overlap = n * w / kGrainWall.kn;
  double y = r - floor_overlap;
  c.y.push_back(y);
  c.y_low.push_back(-0.5 * floor_overlap);
  for (int k = 1; k < n; ++k) {
    const double overlap = (n - k) * w / kGrainGrain.kn;
    c.y_low.push_back(y + r - 0.5 * overlap);
    y += d - overlap;
    c.y.push_back(y);
  }
  return c;
}

TEST(LoveWeber, ColumnAtRestCarriesItsWeight) {
  const int n = 5;
  const World world = resting_column(n);
  const ColumnGeometry c = column_geometry(n);
  // The engine may reorder its grains: compare heights in order.
  std::vector<double> heights;
  for (const Position& p : world.grains().pos) heights.push_back(p.y);
  std::sort(heights.begin(), heights.end());
  for (int i = 0; i < n; ++i) ASSERT_NEAR(heights[i], c.y[i], 1e-10) << "not at rest";

  // The whole column: y_b is the floor contact.
  const Rect all{-d, -d, d, (n + 1) * d};
  double lever = 0.0;
  for (int i = 0; i < n; ++i) lever += c.y[i] - c.y_low[0];
  const double expected = kMass * kGravity * lever / all.area();
  // Without the overlaps, lever = r sum (2i + 1) = n^2 r: the same within 1 %.
  EXPECT_NEAR(expected, kMass * kGravity * n * n * r / all.area(), 0.01 * expected);
  const Tensor2 s = love_weber_stress(world, all);
  // At rest the sum closes to round-off (1e-12 measured); 1e-9 leaves room for the solver.
  EXPECT_NEAR(s.yy, expected, 1e-9 * expected);
  EXPECT_NEAR(s.xx, 0.0, 1e-9 * expected);
  EXPECT_NEAR(s.xy, 0.0, 1e-9 * expected);
  EXPECT_NEAR(s.yx, 0.0, 1e-9 * expected);

  // The top three grains alone: their contact with grain 1 is cut, and counts for grain 2 only.
  const Rect top{-d, c.y[2] - r, d, (n + 1) * d};
  double top_lever = 0.0;
  for (int i = 2; i < n; ++i) top_lever += c.y[i] - c.y_low[2];
  const double top_expected = kMass * kGravity * top_lever / top.area();
  EXPECT_NEAR(love_weber_stress(world, top).yy, top_expected, 1e-6 * top_expected);

  // Fabric: every contact is vertical.
  const Tensor2 f = fabric(world, all);
  EXPECT_NEAR(f.yy, 1.0, 1e-12);
  EXPECT_NEAR(f.xx, 0.0, 1e-12);
  EXPECT_NEAR(f.xy, 0.0, 1e-12);
}

// A grain at the origin pressed by four walls, overlap ox by the side walls and oy by the floor
// and roof: each pair of walls gives sigma = 2 kn o (r - o/2) / A (force kn o at branch length
// r - o/2, the middle of the overlap). No gravity; by symmetry nothing moves and no dashpot acts.
World squeezed_grain(double ox, double oy) {
  Grains g;
  g.add({0.0, 0.0}, {}, r, kDensity, 0);
  const double sx = r - ox, sy = r - oy, far = 2 * r;
  Walls walls{wall("left", {-sx, -far}, {-sx, far}), wall("right", {sx, -far}, {sx, far}),
              wall("floor", {-far, -sy}, {far, -sy}), wall("roof", {-far, sy}, {far, sy})};
  World world = make_world(std::move(g), std::move(walls), {0.0, 0.0});
  world.run(10);
  return world;
}

TEST(LoveWeber, GrainSqueezedEquallyByFourWallsIsIsotropic) {
  const double o = 1e-5;
  const World world = squeezed_grain(o, o);
  const Rect window{-r, -r, r, r};
  const double expected = 2 * kGrainWall.kn * o * (r - 0.5 * o) / window.area();
  const Tensor2 s = love_weber_stress(world, window);
  EXPECT_NEAR(s.xx, expected, 1e-12 * expected);
  EXPECT_NEAR(s.yy, expected, 1e-9 * expected);
  EXPECT_NEAR(s.xy, 0.0, 1e-12 * expected);
  EXPECT_NEAR(s.yx, 0.0, 1e-12 * expected);
  const Tensor2 f = fabric(world, window);
  EXPECT_NEAR(f.xx, 0.5, 1e-12);
  EXPECT_NEAR(f.yy, 0.5, 1e-12);
  EXPECT_NEAR(f.xy, 0.0, 1e-12);
  // A window that misses the centre sees nothing.
  const Tensor2 none = love_weber_stress(world, {r, r, 3 * r, 3 * r});
  EXPECT_EQ(none.xx, 0.0);
  EXPECT_EQ(fabric(world, {r, r, 3 * r, 3 * r}).yy, 0.0);
}

TEST(LoveWeber, UnequalSqueezeGoesToTheRightComponents) {
  const double ox = 2e-5, oy = 0.5e-5;
  const World world = squeezed_grain(ox, oy);
  const Rect window{-r, -r, r, r};
  const double sxx = 2 * kGrainWall.kn * ox * (r - 0.5 * ox) / window.area();
  const double syy = 2 * kGrainWall.kn * oy * (r - 0.5 * oy) / window.area();
  const Tensor2 s = love_weber_stress(world, window);
  EXPECT_NEAR(s.xx, sxx, 1e-12 * sxx);
  EXPECT_NEAR(s.yy, syy, 1e-12 * sxx);
}

// A grain on a floor sliding under it at 1 m/s: the slider holds Ft = mu Fn on the grain, in +x,
// at the contact point below the centre. With f = (Ft, Fn) and l = (0, -a):
//   sigma_yy = Fn a / A, sigma_xy = -f_x l_y / A = Ft a / A, sigma_yx = -f_y l_x / A = 0,
// so sigma_xy / sigma_yy = mu (0.5) whatever Fn and a are.
TEST(LoveWeber, FrictionGoesToXyNotYx) {
  Grains g;
  g.add({0.0, r - kMass * kGravity / kGrainWall.kn}, {}, r, kDensity, 0);
  Walls walls{wall("floor", {-10 * d, 0.0}, {10 * d, 0.0})};
  walls[0].velocity = {1.0, 0.0};
  World world = make_world(std::move(g), std::move(walls), {0.0, -kGravity});
  world.run(1);
  ASSERT_TRUE(world.wall_contacts().sliding[0]);
  const Tensor2 s = love_weber_stress(world, {-d, -d, d, d});
  ASSERT_GT(s.yy, 0.0);
  EXPECT_NEAR(s.xy / s.yy, kGrainWall.mu, 1e-9);
  EXPECT_NEAR(s.yx, 0.0, 1e-12 * s.yy);
  EXPECT_NEAR(s.xx, 0.0, 1e-12 * s.yy);
}

// Two grains touching along the diagonal: n (x) n has every component 1/2, whether one grain or
// both are in the window.
TEST(Fabric, DiagonalContact) {
  Grains g;
  const double c = (d - 1e-6) / std::sqrt(2.0);
  g.add({0.0, 0.0}, {}, r, kDensity, 0);
  g.add({c, c}, {}, r, kDensity, 0);
  World world = make_world(std::move(g), {}, {0.0, 0.0});
  world.run(1);
  for (const Rect& w : {Rect{-d, -d, 2 * d, 2 * d}, Rect{-d, -d, 0.5 * r, 0.5 * r}}) {
    const Tensor2 f = fabric(world, w);
    EXPECT_NEAR(f.xx, 0.5, 1e-6);  // the grains move apart by ~1e-8 m in the step
    EXPECT_NEAR(f.xy, 0.5, 1e-6);
    EXPECT_NEAR(f.yx, 0.5, 1e-6);
    EXPECT_NEAR(f.yy, 0.5, 1e-6);
  }
}

}  // namespace
}  // namespace shearbox
