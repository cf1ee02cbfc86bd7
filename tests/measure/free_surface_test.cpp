// The free surface of a hand-built bed: stacked grains make it, grains in flight do not, and an
// empty column reads NaN.
#include "measure/free_surface.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "measure_world.hpp"

namespace shearbox {
namespace {

using namespace measure_test;

TEST(FreeSurface, HandBuiltBed) {
  const double r = kRadius, d = 2 * r, squeeze = 1e-7;  // overlaps small enough not to move anyone
  Grains g;
  // Columns one diameter wide from x = 0: a floor row in columns 0, 1, 2, 3 and 5 (4 is empty),
  // a grain stacked on column 2 and two more on column 3 (the top one leaning into the middle one).
  for (int c : {0, 1, 2, 3, 5}) g.add({(c + 0.5) * d, r - squeeze}, {}, r, kDensity, 0);
  g.add({2.5 * d, 3 * r - 2 * squeeze}, {}, r, kDensity, 0);
  g.add({3.5 * d, 3 * r - 2 * squeeze}, {}, r, kDensity, 0);
  const double lean_x = 3.5 * d + 0.3 * r;  // still in column 3
  const double top_y = 3 * r - 2 * squeeze + std::sqrt(d * d - 0.09 * r * r) - squeeze;
  g.add({lean_x, top_y}, {}, r, kDensity, 0);
  // In flight: above column 1, and over the empty column 4, touching nothing.
  g.add({1.5 * d, 10 * r}, {}, r, kDensity, 0);
  g.add({4.5 * d, 16 * r}, {}, r, kDensity, 0);
  Walls walls{wall("floor", {-d, 0.0}, {10 * d, 0.0})};
  World world = make_world(std::move(g), std::move(walls), {0.0, 0.0});
  world.run(1);  // contacts are found in a step

  const std::vector<SurfacePoint> s = free_surface(world, 0.0, 6 * d, d);
  ASSERT_EQ(s.size(), 6u);
  // One step of a 1e-7 m overlap moves a grain by about kn delta dt^2 / m = 2e-8 m.
  const double tol = 5e-8;
  const double floor_row = 2 * r - squeeze, stacked = 4 * r - 2 * squeeze;
  const double expected[] = {floor_row, floor_row, stacked, top_y + r, NAN, floor_row};
  for (std::size_t c = 0; c < 6; ++c) {
    EXPECT_NEAR(s[c].x, (static_cast<double>(c) + 0.5) * d, 1e-15) << c;
    if (std::isnan(expected[c]))
      EXPECT_TRUE(std::isnan(s[c].y)) << c;
    else
      EXPECT_NEAR(s[c].y, expected[c], tol) << c;
  }

  // A span of 2.7 columns: the last column is narrower and centred on its part.
  const std::vector<SurfacePoint> partial = free_surface(world, 0.0, 2.7 * d, d);
  ASSERT_EQ(partial.size(), 3u);
  EXPECT_NEAR(partial[2].x, 2.35 * d, 1e-15);
  EXPECT_NEAR(partial[2].y, stacked, tol);
}

}  // namespace
}  // namespace shearbox
