// The grain generators: random placement leaves no overlap, with other grains or walls, and no
// disk outside its region; a seed gives the same grains every time; radii spread uniformly over
// [R(1-s), R(1+s)]; a lattice has the spacing it is given.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

#include "engine/geometry.hpp"
#include "scene/generators.hpp"

namespace shearbox {
namespace {

constexpr double kDensity = 1607.0;
const Region kRegion{0.0, 0.0, 0.02, 0.03};

Walls crossing_walls() {
  // A floor along the region's bottom edge and a wall across its middle at a slant.
  return {Wall{.name = "floor", .a = {-0.01, 0.0}, .b = {0.03, 0.0}, .material = 1},
          Wall{.name = "slant", .a = {0.0, 0.01}, .b = {0.02, 0.02}, .material = 1}};
}

Grains placed(std::uint64_t seed, std::size_t count, RadiusSpec radius, std::size_t* how_many = nullptr) {
  Grains g;
  Random rng(seed);
  const std::size_t n = add_random_grains(g, crossing_walls(), kRegion, count, radius, kDensity, 0, rng);
  if (how_many) *how_many = n;
  return g;
}

TEST(RandomGrains, OverlapNeitherEachOtherNorAWallAndStayInTheirRegion) {
  const RadiusSpec radius{0.5e-3, 0.2};
  std::size_t n = 0;
  const Grains g = placed(7, 250, radius, &n);  // an area fraction of 0.33
  ASSERT_EQ(n, 250u);
  ASSERT_EQ(g.size(), 250u);
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double x = g.pos[i].x, y = g.pos[i].y, r = g.radius[i];
    EXPECT_GE(x - r, kRegion.x0);
    EXPECT_LE(x + r, kRegion.x1);
    EXPECT_GE(y - r, kRegion.y0);
    EXPECT_LE(y + r, kRegion.y1);
    for (const Wall& w : crossing_walls())
      EXPECT_GE(std::sqrt(closest_on_segment({x, y}, w.a, w.b).distance2), r) << "grain " << i << ", wall " << w.name;
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_GE(std::hypot(g.pos[j].x - x, g.pos[j].y - y), g.radius[j] + r) << "grains " << j << " and " << i;
  }
}

TEST(RandomGrains, ASeedGivesTheSameGrainsAndAnotherSeedOthers) {
  const RadiusSpec radius{0.5e-3, 0.2};
  const Grains a = placed(11, 200, radius), b = placed(11, 200, radius), c = placed(12, 200, radius);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.pos.data(), b.pos.data(), a.size() * sizeof(a.pos[0])), 0);
  EXPECT_EQ(std::memcmp(a.radius.data(), b.radius.data(), a.size() * sizeof(double)), 0);
  EXPECT_NE(std::memcmp(a.pos.data(), c.pos.data(), a.size() * sizeof(a.pos[0])), 0);
}

TEST(RandomGrains, AFullRegionSaysHowManyFit) {
  std::size_t n = 0;
  placed(3, 2000, RadiusSpec{0.5e-3, 0.0}, &n);  // 2000 disks would cover 2.6 times the region
  EXPECT_GT(n, 0u);
  EXPECT_LT(n, 2000u);
}

TEST(RadiusSpec, DrawsUniformlyBetweenItsBounds) {
  const RadiusSpec radius{0.5e-3, 0.2};
  Random rng(5);
  const std::size_t n = 100000;
  std::vector<double> r(n);
  for (double& v : r) v = radius.draw(rng);
  const auto [lo, hi] = std::minmax_element(r.begin(), r.end());
  // The bounds, and near them: the chance that no draw of 1e5 falls within 1e-3 of the width of an
  // end is (1 - 1e-3)^1e5, about 4e-44.
  EXPECT_GE(*lo, 0.4e-3);
  EXPECT_LE(*hi, 0.6e-3);
  EXPECT_LT(*lo, 0.4e-3 + 1e-3 * 0.2e-3);
  EXPECT_GT(*hi, 0.6e-3 - 1e-3 * 0.2e-3);
  // The mean within 4 standard errors: sigma = s R / sqrt(3) for the uniform distribution.
  const double mean = std::accumulate(r.begin(), r.end(), 0.0) / double(n);
  EXPECT_NEAR(mean, 0.5e-3, 4.0 * 0.2 * 0.5e-3 / std::sqrt(3.0 * double(n)));
  EXPECT_EQ(RadiusSpec{}.draw(rng), 0.5e-3);  // no spread: the radius itself
}

TEST(LatticeGrains, HexRowsAreSpacedBySqrt3OverTwoAndShiftedByHalf) {
  Grains g;
  Random rng(1);
  const double spacing = 1.2e-3;
  add_lattice_grains(g, LatticeKind::hex, {0.001, 0.002}, spacing, 5, 4, RadiusSpec{}, kDensity, 0, rng);
  ASSERT_EQ(g.size(), 20u);
  for (std::size_t row = 0; row < 4; ++row)
    for (std::size_t col = 0; col < 5; ++col) {
      const Position& p = g.pos[row * 5 + col];
      EXPECT_DOUBLE_EQ(p.x, 0.001 + double(col) * spacing + (row % 2 ? 0.5 * spacing : 0.0));
      EXPECT_DOUBLE_EQ(p.y, 0.002 + double(row) * spacing * std::sqrt(3.0) / 2.0);
    }
  // Nearest neighbours of a hex lattice are one spacing apart, all six of an inner grain.
  const Position& inner = g.pos[1 * 5 + 2];
  int six = 0;
  for (std::size_t k = 0; k < g.size(); ++k)
    six += std::abs(std::hypot(g.pos[k].x - inner.x, g.pos[k].y - inner.y) - spacing) < 1e-12;
  EXPECT_EQ(six, 6);
}

}  // namespace
}  // namespace shearbox
