#include "measure/critical_failure.hpp"

#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>

namespace shearbox {

Drop largest_drop(std::span<const double> x, std::span<const double> y, double window) {
  if (x.size() != y.size()) throw std::invalid_argument("x and y differ in length");
  for (std::size_t i = 1; i < x.size(); ++i)
    if (x[i] < x[i - 1]) throw std::invalid_argument("x decreases");

  const double nan = std::numeric_limits<double>::quiet_NaN();
  Drop best;
  best.drop = nan;
  // Indices of the window (x[i], x[i] + window], ascending, their y non-decreasing from
  // the front: the front is the window's (earliest) minimum. Both ends only move forward.
  std::deque<std::size_t> candidates;
  std::size_t next = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (; next < x.size() && x[next] <= x[i] + window; ++next) {
      while (!candidates.empty() && y[candidates.back()] > y[next]) candidates.pop_back();
      candidates.push_back(next);
    }
    // x is sorted, so the points at or before x[i] are at the front.
    while (!candidates.empty() && x[candidates.front()] <= x[i]) candidates.pop_front();
    if (candidates.empty()) continue;
    const std::size_t k = candidates.front();
    const double drop = y[i] - y[k];
    if (std::isnan(best.drop) || drop > best.drop) {
      best.peak_index = i;
      best.peak_x = x[i];
      best.drop = drop;
      best.drop_fraction = y[i] != 0.0 ? drop / y[i] : nan;
      best.trough_index = k;
    }
  }
  return best;
}

}  // namespace shearbox
