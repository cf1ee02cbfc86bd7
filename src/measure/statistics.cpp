#include "measure/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace shearbox {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double mean(std::span<const double> v) {
  double s = 0.0;
  for (double a : v) s += a;
  return s / static_cast<double>(v.size());
}

void require_pairs(std::span<const double> x, std::span<const double> y, std::size_t at_least) {
  if (x.size() != y.size()) throw std::invalid_argument("x and y differ in length");
  if (x.size() < at_least) throw std::invalid_argument("too few points");
}

}  // namespace

LineFit fit_line(std::span<const double> x, std::span<const double> y) {
  require_pairs(x, y, 2);
  const std::size_t n = x.size();
  // Centred sums: the raw-moment formulas lose every digit when x is large against its spread.
  const double mx = mean(x), my = mean(y);
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  if (!(sxx > 0.0)) throw std::invalid_argument("x has no spread");
  LineFit fit;
  fit.n = n;
  fit.slope = sxy / sxx;
  fit.intercept = my - fit.slope * mx;

  double sse = 0.0, lag = 0.0, previous = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double e = y[i] - (fit.intercept + fit.slope * x[i]);
    sse += e * e;
    if (i > 0) lag += e * previous;
    previous = e;
  }
  fit.lag1_autocorrelation = sse > 0.0 ? lag / sse : 0.0;
  if (n < 3) {
    fit.slope_se = fit.slope_se_ar1 = kNaN;
    return fit;
  }
  fit.slope_se = std::sqrt(sse / static_cast<double>(n - 2) / sxx);
  const double rho = fit.lag1_autocorrelation;
  if (rho <= 0.0)
    fit.slope_se_ar1 = fit.slope_se;
  else if (rho >= 1.0)
    fit.slope_se_ar1 = std::numeric_limits<double>::infinity();
  else
    fit.slope_se_ar1 = fit.slope_se * std::sqrt((1.0 + rho) / (1.0 - rho));
  return fit;
}

double pearson(std::span<const double> x, std::span<const double> y) {
  require_pairs(x, y, 2);
  const double mx = mean(x), my = mean(y);
  double sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  if (!(sxx > 0.0) || !(syy > 0.0)) return kNaN;
  return sxy / std::sqrt(sxx * syy);
}

std::vector<double> detrended(std::span<const double> x, std::span<const double> y) {
  const LineFit fit = fit_line(x, y);
  std::vector<double> residuals(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) residuals[i] = y[i] - (fit.intercept + fit.slope * x[i]);
  return residuals;
}

double percentile(std::vector<double> values, double p) {
  if (!(p >= 0.0 && p <= 100.0)) throw std::invalid_argument("percentile outside [0, 100]");
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  const double rank = p / 100.0 * static_cast<double>(values.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(rank));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  const double w = rank - static_cast<double>(below);
  return values[below] + w * (values[above] - values[below]);
}

double median(std::vector<double> values) { return percentile(std::move(values), 50.0); }

}  // namespace shearbox
