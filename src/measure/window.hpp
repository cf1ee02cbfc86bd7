#pragma once
// An axis-aligned measurement window, m.
#include <cmath>
#include <cstddef>

namespace shearbox {

struct Rect {
  double x0 = 0.0, y0 = 0.0;  // lower-left corner, m
  double x1 = 0.0, y1 = 0.0;  // upper-right corner, m

  double area() const { return (x1 - x0) * (y1 - y0); }
  // Half-open, so that windows tiling the plane count every grain centre exactly once.
  bool contains(double x, double y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

// Number of bands of `width` that cover `length`; the last one may be narrower. The relative
// slack keeps 24 mm / 1.2 mm at 20 bands although the division gives 20.000000000000004.
inline std::size_t band_count(double length, double width) {
  if (!(length > 0.0) || !(width > 0.0)) return 0;
  return static_cast<std::size_t>(std::ceil(length / width * (1.0 - 1e-12)));
}

}  // namespace shearbox
