#pragma once
// The critical failure of DESIGN.md section 3: the largest drop of a series (the upper-box
// contact-force sum) within a given span of shear (0.2 mm there), taken at the peak before it.
#include <cstddef>
#include <span>

namespace shearbox {

struct Drop {
  std::size_t peak_index = 0;    // i: where the drop starts
  double peak_x = 0.0;           // x[i]
  double drop = 0.0;             // y[i] - y[trough_index], in y's unit
  double drop_fraction = 0.0;    // drop / y[i] (NaN if y[i] = 0)
  std::size_t trough_index = 0;  // the lowest point within the window after i
};

// Over every i, the drop y[i] - min y[k] over the k with x[i] < x[k] <= x[i] + window; returns
// the largest (the first on a tie, the earliest trough for a given peak). Linear in the series
// length: a sliding-window minimum. x must be non-decreasing (std::invalid_argument otherwise, or
// if the sizes differ). A series that never falls within a window gives a drop <= 0 (the
// smallest rise); one with no pair of points within a window gives a Drop with drop = NaN.
Drop largest_drop(std::span<const double> x, std::span<const double> y, double window);

}  // namespace shearbox
