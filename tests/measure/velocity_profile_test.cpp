// The velocity profile of synthetic beds and the shear-zone width it gives, for a linear and a
// tanh profile.
#include "measure/velocity_profile.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace shearbox {
namespace {

constexpr double r = 0.5e-3;

// A grain every `dy` in height (and two across, one outside [x0, x1] = [0, 1]) moving at v(y).
template <class Profile>
Grains bed(double height, double dy, Profile v) {
  Grains g;
  for (double y = 0.5 * dy; y < height; y += dy) {
    g.add({0.5, y}, {v(y), 0.0, 0.0}, r, 1607.0, 0);
    g.add({0.25, y}, {v(y), 0.0, 0.0}, r, 1607.0, 0);
    g.add({1.5, y}, {100.0, 0.0, 0.0}, r, 1607.0, 0);  // outside the columns: ignored
  }
  return g;
}

TEST(VelocityProfile, BinsMeanTheirGrains) {
  Grains g;
  g.add({0.0, 0.1}, {1.0, 0.0, 0.0}, r, 1607.0, 0);
  g.add({0.5, 0.2}, {3.0, 5.0, 0.0}, r, 1607.0, 0);
  g.add({0.5, 1.2}, {-2.0, 0.0, 0.0}, r, 1607.0, 0);
  g.add({2.0, 0.2}, {50.0, 0.0, 0.0}, r, 1607.0, 0);  // x outside
  const std::vector<ProfileBin> p = velocity_profile(g, 0.0, 1.0, 0.0, 1.5, 0.5);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].count, 2u);
  EXPECT_DOUBLE_EQ(p[0].mean_vx, 2.0);
  EXPECT_DOUBLE_EQ(p[0].y_mid, 0.25);
  EXPECT_EQ(p[1].count, 0u);
  EXPECT_TRUE(std::isnan(p[1].mean_vx));
  EXPECT_DOUBLE_EQ(p[2].mean_vx, -2.0);
  EXPECT_DOUBLE_EQ(p[2].y_high, 1.5);
}

// v falls linearly from v0 at y = 0 to 0 at y = H: it is between 10 % and 90 % over 0.8 H,
// whichever level is called low. Bin means of a linear profile are its value at the bin's middle,
// and linear interpolation of a linear profile is exact: only round-off remains.
TEST(ShearZoneWidth, LinearProfile) {
  const double H = 0.04, v0 = 1e-3;
  const Grains g = bed(H, 1e-4, [&](double y) { return v0 * (1.0 - y / H); });
  const std::vector<ProfileBin> p = velocity_profile(g, 0.0, 1.0, 0.0, H, 2e-3);
  EXPECT_NEAR(shear_zone_width(p, 0.0, v0), 0.8 * H, 1e-9 * H);
  EXPECT_NEAR(shear_zone_width(p, v0, 0.0), 0.8 * H, 1e-9 * H);
  // Empty bins are bridged by the interpolation: still exact for a linear profile.
  std::vector<ProfileBin> gappy = p;
  for (std::size_t b : {5u, 6u, 12u}) gappy[b] = {gappy[b].y_low, gappy[b].y_high, gappy[b].y_mid, NAN, 0};
  EXPECT_NEAR(shear_zone_width(gappy, 0.0, v0), 0.8 * H, 1e-9 * H);
}

// v = v0 (1 - tanh((y - yc) / w)) / 2: the fraction is 0.9 at tanh = -0.8 and 0.1 at tanh = 0.8,
// so the width is 2 w atanh(0.8) = 2.197 w. Bins of w / 4 make the bin-mean and interpolation
// errors, both of order (h / w)^2 / 12 relative, well under 1 %.
TEST(ShearZoneWidth, TanhProfile) {
  const double H = 0.04, yc = 0.021, w = 2e-3, v0 = 1e-3;
  const Grains g = bed(H, 2e-5, [&](double y) { return 0.5 * v0 * (1.0 - std::tanh((y - yc) / w)); });
  const std::vector<ProfileBin> p = velocity_profile(g, 0.0, 1.0, 0.0, H, w / 4);
  const double expected = 2.0 * w * std::atanh(0.8);
  EXPECT_NEAR(shear_zone_width(p, 0.0, v0), expected, 0.01 * expected);
  // Coarse bins (2 w) can no longer resolve it: the check above is not vacuous.
  const std::vector<ProfileBin> coarse = velocity_profile(g, 0.0, 1.0, 0.0, H, 2 * w);
  EXPECT_GT(std::abs(shear_zone_width(coarse, 0.0, v0) - expected), 0.05 * expected);
}

// A profile that wobbles across a level counts only the heights actually inside the zone.
TEST(ShearZoneWidth, NoisyCrossingCountsHeightInside) {
  std::vector<ProfileBin> p;
  const double u[] = {1.0, 0.5, 0.95, 0.5, 0.0};  // by bin middles 0, 1, 2, 3, 4
  for (int b = 0; b < 5; ++b) p.push_back({b - 0.5, b + 0.5, double(b), u[b], 1});
  // Inside (0.1, 0.9): from 0.2 (u = 0.9) to 1, 1 to 1.8889 (rising to 0.9), 2.1111 to 3, 3 to 3.8.
  const double expected = 0.8 + 0.4 / 0.45 + 0.4 / 0.45 + 0.8;
  EXPECT_NEAR(shear_zone_width(p, 0.0, 1.0), expected, 1e-12);
}

}  // namespace
}  // namespace shearbox
