#pragma once
// The few statistics the paper's claims are tested with (DESIGN.md section 4).
#include <cstddef>
#include <span>
#include <vector>

namespace shearbox {

struct LineFit {
  double slope = 0.0;
  double intercept = 0.0;
  double slope_se = 0.0;              // ordinary least-squares standard error of the slope
  double lag1_autocorrelation = 0.0;  // rho of the residuals, sum e_t e_{t-1} / sum e_t^2
  double slope_se_ar1 = 0.0;          // slope_se * sqrt((1 + rho) / (1 - rho)) for rho > 0
  std::size_t n = 0;
};

// Least-squares line y = intercept + slope * x. Successive residuals of a time series are
// correlated, which makes the ordinary standard error too small: an AR(1) series of n samples
// carries as much information as n (1 - rho) / (1 + rho) independent ones, hence slope_se_ar1
// (left equal to slope_se when rho <= 0, which would otherwise shrink it; infinite at rho = 1).
// The standard errors are NaN for n < 3, rho is 0 for an exact fit. Throws
// std::invalid_argument for spans of different sizes, n < 2 or x without spread.
LineFit fit_line(std::span<const double> x, std::span<const double> y);

// Pearson correlation coefficient; NaN if either series has no spread.
double pearson(std::span<const double> x, std::span<const double> y);

// y minus its least-squares line in x.
std::vector<double> detrended(std::span<const double> x, std::span<const double> y);

// p-th percentile, p in [0, 100], linear between order statistics (rank p/100 * (n - 1), the
// default of NumPy). NaN for no values; throws std::invalid_argument for p outside [0, 100].
double percentile(std::vector<double> values, double p);
double median(std::vector<double> values);

}  // namespace shearbox
