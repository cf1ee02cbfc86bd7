// Line fits, correlation and percentiles against exact values; the AR(1) correction of the
// slope's standard error against the spread of slopes over many seeded realisations.
#include "measure/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace shearbox {
namespace {

TEST(FitLine, ExactLine) {
  std::vector<double> x, y;
  for (int i = 0; i < 20; ++i) {
    x.push_back(1000.0 + 0.1 * i);  // far from 0: the fit must centre its sums
    y.push_back(-3.0 + 2.5 * x.back());
  }
  const LineFit f = fit_line(x, y);
  EXPECT_EQ(f.n, 20u);
  EXPECT_NEAR(f.slope, 2.5, 1e-9);
  EXPECT_NEAR(f.intercept, -3.0, 1e-6);
  EXPECT_NEAR(f.slope_se, 0.0, 1e-9);
  EXPECT_NEAR(f.slope_se_ar1, 0.0, 1e-9);
}

// Four points worked by hand: the line, its residuals, standard error and their rho.
TEST(FitLine, SmallCaseByHand) {
  const std::vector<double> x{0, 1, 2, 3}, y{1, 0, 3, 2};
  // mean x 1.5, mean y 1.5; Sxx = 5; Sxy = (-1.5)(-0.5) + (-0.5)(-1.5) + (0.5)(1.5) + (1.5)(0.5) = 3.
  const LineFit f = fit_line(x, y);
  EXPECT_NEAR(f.slope, 0.6, 1e-14);
  EXPECT_NEAR(f.intercept, 0.6, 1e-14);
  // Residuals 0.4, -1.2, 1.2, -0.4: SSE = 3.2, se = sqrt(3.2 / 2 / 5) = sqrt(0.32).
  EXPECT_NEAR(f.slope_se, std::sqrt(0.32), 1e-14);
  // rho = (0.4 (-1.2) + (-1.2)(1.2) + 1.2 (-0.4)) / 3.2 = -2.4 / 3.2 = -0.75: no correction.
  EXPECT_NEAR(f.lag1_autocorrelation, -0.75, 1e-14);
  EXPECT_EQ(f.slope_se_ar1, f.slope_se);
  const std::vector<double> e = detrended(x, y);
  const double expected[] = {0.4, -1.2, 1.2, -0.4};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(e[i], expected[i], 1e-14);
}

TEST(FitLine, RejectsBadInput) {
  const std::vector<double> a{1, 2, 3}, b{1, 2}, flat{2, 2, 2};
  EXPECT_THROW(fit_line(a, b), std::invalid_argument);
  EXPECT_THROW(fit_line(flat, a), std::invalid_argument);
  EXPECT_TRUE(std::isnan(fit_line(b, b).slope_se));  // two points: no residual freedom
}

TEST(Pearson, KnownValues) {
  const std::vector<double> x{1, 2, 3, 4, 5};
  EXPECT_NEAR(pearson(x, std::vector<double>{2, 4, 6, 8, 10}), 1.0, 1e-14);
  EXPECT_NEAR(pearson(x, std::vector<double>{5, 4, 3, 2, 1}), -1.0, 1e-14);
  // y = x^2 on 1..5: Sxy = 60, Sxx = 10, Syy = 374 -> r = 60 / sqrt(3740).
  EXPECT_NEAR(pearson(x, std::vector<double>{1, 4, 9, 16, 25}), 60.0 / std::sqrt(3740.0), 1e-14);
  // Symmetric about the middle: uncorrelated.
  EXPECT_NEAR(pearson(x, std::vector<double>{1, 0, -1, 0, 1}), 0.0, 1e-14);
  EXPECT_TRUE(std::isnan(pearson(x, std::vector<double>{3, 3, 3, 3, 3})));
}

TEST(Percentile, LinearBetweenOrderStatistics) {
  const std::vector<double> v{7, 1, 3, 5};  // sorted 1 3 5 7
  EXPECT_DOUBLE_EQ(percentile(v, 0), 1.0);
  EXPECT_DOUBLE_EQ(percentile(v, 100), 7.0);
  EXPECT_DOUBLE_EQ(percentile(v, 50), 4.0);
  EXPECT_DOUBLE_EQ(percentile(v, 25), 2.5);  // rank 0.75
  EXPECT_DOUBLE_EQ(percentile(v, 95), 6.7);  // rank 2.85
  EXPECT_DOUBLE_EQ(median(v), 4.0);
  EXPECT_DOUBLE_EQ(median({4, 1, 9}), 4.0);
  EXPECT_TRUE(std::isnan(median({})));
  EXPECT_THROW(percentile(v, 101), std::invalid_argument);
  EXPECT_THROW(percentile(v, -1), std::invalid_argument);
}

// y = 1 + 0.01 t + e_t with AR(1) noise e_t = phi e_{t-1} + s z_t. For large n the slope's true
// spread is the ordinary formula times sqrt((1 + phi) / (1 - phi)) (2 at phi = 0.6). Over 400
// realisations the sample spread of the fitted slopes is known to about 1/sqrt(2 * 400) = 3.5 %,
// so the corrected standard error must match it within 15 % and the plain one must not.
TEST(FitLine, Ar1CorrectionMatchesTheSpreadOfSlopes) {
  const double phi = 0.6;
  const int n = 500, realisations = 400;
  std::mt19937_64 rng(42);
  std::normal_distribution<double> z(0.0, 1.0);
  double sum = 0.0, sum2 = 0.0, se = 0.0, se_ar1 = 0.0, rho = 0.0;
  std::vector<double> t(n), y(n);
  for (int i = 0; i < n; ++i) t[i] = i;
  for (int k = 0; k < realisations; ++k) {
    double e = z(rng) / std::sqrt(1.0 - phi * phi);  // start in the stationary state
    for (int i = 0; i < n; ++i) {
      y[i] = 1.0 + 0.01 * t[i] + e;
      e = phi * e + z(rng);
    }
    const LineFit f = fit_line(t, y);
    sum += f.slope;
    sum2 += f.slope * f.slope;
    se += f.slope_se / realisations;
    se_ar1 += f.slope_se_ar1 / realisations;
    rho += f.lag1_autocorrelation / realisations;
  }
  const double mean = sum / realisations;
  const double spread = std::sqrt((sum2 - realisations * mean * mean) / (realisations - 1));
  EXPECT_NEAR(mean, 0.01, 4 * spread / std::sqrt(realisations));
  // The residuals' rho is biased low by about (1 + 4 phi) / n; its spread is sqrt((1 - phi^2)/n).
  EXPECT_NEAR(rho, phi, 0.02);
  EXPECT_NEAR(se_ar1 / se, std::sqrt((1 + phi) / (1 - phi)), 0.05);
  EXPECT_NEAR(se_ar1, spread, 0.15 * spread);
  EXPECT_LT(se, 0.7 * spread);
}

}  // namespace
}  // namespace shearbox
