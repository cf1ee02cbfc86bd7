// The largest drop within a window of x, on synthetic series with a known answer and against a
// brute-force scan of random ones.
#include "measure/critical_failure.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace shearbox {
namespace {

// A slow rise with two failures of known size: a short one of 0.5 at x = 1.0 (over 0.02) and a
// large one of 1.0 at x = 2.37 (over 0.15, within the 0.2 window), sampled every 0.01.
TEST(LargestDrop, FindsThePeakBeforeTheLargestDrop) {
  std::vector<double> x, y;
  for (int i = 0; i <= 400; ++i) {
    const double s = 0.01 * i;
    double v = 10.0 + s;                       // rising trend, 1 per unit x
    if (s > 1.0) v -= std::min(0.5, 25.0 * (s - 1.0));   // -0.5 over (1.0, 1.02]
    if (s > 2.37) v -= std::min(1.0, (s - 2.37) / 0.15);  // -1.0 over (2.37, 2.52]
    x.push_back(s);
    y.push_back(v);
  }
  const Drop d = largest_drop(x, y, 0.2);
  EXPECT_EQ(d.peak_index, 237u);
  EXPECT_NEAR(d.peak_x, 2.37, 1e-12);
  // Trough at 2.52, where the trend has come back by 0.15: drop 1.0 - 0.15.
  EXPECT_EQ(d.trough_index, 252u);
  EXPECT_NEAR(d.drop, 0.85, 1e-12);
  EXPECT_NEAR(d.drop_fraction, 0.85 / y[237], 1e-12);

  // A window of 0.05 sees all of the short fall (0.5 - 0.02 of trend) but only a third of the
  // large one (1/3 - 0.05): the short one wins.
  const Drop narrow = largest_drop(x, y, 0.05);
  EXPECT_EQ(narrow.peak_index, 100u);
  EXPECT_EQ(narrow.trough_index, 102u);
  EXPECT_NEAR(narrow.drop, 0.48, 1e-12);
}

TEST(LargestDrop, WindowIsOpenBelowAndClosedAbove) {
  // Closed above: from x = 0 the window (0, 2] reaches y = 1 at x = 2 (drop 4); from x = 1,
  // (1, 3] reaches 0 (drop 4 too: the first wins the tie).
  const std::vector<double> x{0, 1, 2, 3}, y{5, 4, 1, 0};
  const Drop d = largest_drop(x, y, 2.0);
  EXPECT_EQ(d.peak_index, 0u);
  EXPECT_EQ(d.trough_index, 2u);
  EXPECT_DOUBLE_EQ(d.drop, 4.0);
  // Open below: a sample at the same x as the peak is not after it.
  const std::vector<double> xs{0, 0, 1}, ys{5, 0, 4};
  const Drop same = largest_drop(xs, ys, 1.0);
  EXPECT_DOUBLE_EQ(same.drop, 1.0);
  EXPECT_EQ(same.trough_index, 2u);
  EXPECT_TRUE(std::isnan(largest_drop(xs, ys, 0.5).drop));  // no window holds a later sample
  // A flat trough: the earliest of its points.
  const Drop flat = largest_drop(x, std::vector<double>{5, 1, 1, 3}, 2.0);
  EXPECT_EQ(flat.trough_index, 1u);
}

TEST(LargestDrop, RisingSeriesHasNoPositiveDrop) {
  const std::vector<double> x{0, 1, 2, 3}, y{1, 2, 4, 8};
  const Drop d = largest_drop(x, y, 1.5);
  EXPECT_DOUBLE_EQ(d.drop, -1.0);  // the smallest rise, from 1 to 2
  EXPECT_EQ(d.peak_index, 0u);
  EXPECT_TRUE(std::isnan(largest_drop(std::vector<double>{0.0}, std::vector<double>{1.0}, 1.0).drop));
  EXPECT_THROW(largest_drop(std::vector<double>{0, 2, 1}, std::vector<double>{1, 1, 1}, 1.0),
               std::invalid_argument);
}

TEST(LargestDrop, MatchesBruteForceOnRandomWalks) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> step(0.0, 1.0);
  std::uniform_real_distribution<double> dx(0.0, 0.02);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> x{0.0}, y{0.0};
    for (int i = 1; i < 500; ++i) {
      x.push_back(x.back() + (i % 7 == 0 ? 0.0 : dx(rng)));  // with repeated x now and then
      y.push_back(y.back() + step(rng));
    }
    const double window = 0.2;
    double best = -INFINITY;
    std::size_t best_i = 0, best_k = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
      for (std::size_t k = i + 1; k < x.size() && x[k] <= x[i] + window; ++k)
        if (x[k] > x[i] && y[i] - y[k] > best) {
          best = y[i] - y[k];
          best_i = i;
          best_k = k;
        }
    const Drop d = largest_drop(x, y, window);
    EXPECT_EQ(d.drop, best) << trial;
    EXPECT_EQ(d.peak_index, best_i) << trial;
    EXPECT_EQ(d.trough_index, best_k) << trial;
  }
}

}  // namespace
}  // namespace shearbox
