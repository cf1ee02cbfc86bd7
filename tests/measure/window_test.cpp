// The window's half-open membership, and band counts that survive division round-off.
#include "measure/window.hpp"

#include <gtest/gtest.h>

namespace shearbox {
namespace {

TEST(Rect, HalfOpenSoThatTilesShareNoPoint) {
  const Rect left{0.0, 0.0, 1.0, 2.0}, right{1.0, 0.0, 2.0, 2.0};
  EXPECT_DOUBLE_EQ(left.area(), 2.0);
  EXPECT_TRUE(left.contains(0.0, 0.0));
  EXPECT_FALSE(left.contains(1.0, 0.5));
  EXPECT_TRUE(right.contains(1.0, 0.5));
  EXPECT_FALSE(left.contains(0.5, 2.0));
}

TEST(BandCount, WholeBandsAndARemainder) {
  EXPECT_EQ(band_count(0.06, 0.001), 60u);    // 60 mm in 1 mm columns
  EXPECT_EQ(band_count(0.024, 0.0012), 20u);  // 0.024 / 0.0012 rounds to 20.000000000000004
  EXPECT_EQ(band_count(2.5, 1.0), 3u);
  EXPECT_EQ(band_count(0.0, 1.0), 0u);
  EXPECT_EQ(band_count(1.0, 0.0), 0u);
}

}  // namespace
}  // namespace shearbox
