#include "measure/porosity.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace shearbox {
namespace {

// Primitive of sqrt(r^2 - t^2) on [-r, r].
double half_chord_primitive(double t, double r) {
  const double s = std::clamp(t / r, -1.0, 1.0);
  return 0.5 * (t * std::sqrt(std::max(0.0, r * r - t * t)) + r * r * std::asin(s));
}

// Area of the disk of radius r centred at the origin inside the quadrant {x <= X, y <= Y}.
// Integrates, over the columns x in [-r, min(X, r)], the length of the chord [-h, h] below Y
// (h = sqrt(r^2 - x^2)). Where |x| < w = sqrt(r^2 - Y^2) the chord reaches above Y and its part
// below Y is Y + h; elsewhere the chord lies wholly below Y (Y > 0, length 2h) or above it (0).
double quadrant_area(double X, double Y, double r) {
  if (X <= -r || Y <= -r) return 0.0;
  const double xe = std::min(X, r);
  auto G = [r](double t) { return half_chord_primitive(t, r); };
  auto full = [&](double a, double b) { return a < b ? 2.0 * (G(b) - G(a)) : 0.0; };
  if (Y >= r) return full(-r, xe);
  const double w = std::sqrt(std::max(0.0, r * r - Y * Y));
  auto cut = [&](double a, double b) { return a < b ? Y * (b - a) + G(b) - G(a) : 0.0; };
  double area = cut(-w, std::min(xe, w));
  if (Y > 0.0) area += full(-r, std::min(xe, -w)) + full(w, xe);
  return area;
}

}  // namespace

double disk_rect_overlap_area(double cx, double cy, double r, const Rect& rect) {
  if (!(r > 0.0) || rect.x1 <= rect.x0 || rect.y1 <= rect.y0) return 0.0;
  if (cx + r <= rect.x0 || cx - r >= rect.x1 || cy + r <= rect.y0 || cy - r >= rect.y1) return 0.0;
  if (cx - r >= rect.x0 && cx + r <= rect.x1 && cy - r >= rect.y0 && cy + r <= rect.y1)
    return std::numbers::pi * r * r;
  const double x0 = rect.x0 - cx, x1 = rect.x1 - cx, y0 = rect.y0 - cy, y1 = rect.y1 - cy;
  const double area = quadrant_area(x1, y1, r) - quadrant_area(x0, y1, r) - quadrant_area(x1, y0, r) +
                      quadrant_area(x0, y0, r);
  return std::max(0.0, area);  // the inclusion-exclusion may round a sliver below zero
}

double porosity(const Grains& grains, const Rect& window) {
  double solid = 0.0;
  for (std::size_t i = 0; i < grains.size(); ++i)
    solid += disk_rect_overlap_area(grains.pos[i].x, grains.pos[i].y, grains.radius[i], window);
  return 1.0 - solid / window.area();
}

}  // namespace shearbox
