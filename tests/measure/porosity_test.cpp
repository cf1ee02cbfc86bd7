// The exact disk-rectangle intersection against closed forms, an independent quadrature and a
// Monte-Carlo estimate; the porosity of a hex lattice against its packing fraction.
#include "measure/porosity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace shearbox {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double r = 0.5e-3;
// Round-off of a handful of asin/sqrt terms of size r^2.
const double kExact = 1e-12 * pi * r * r;

// Area of the circular segment beyond a chord at distance h from the centre (h in [-r, r]).
double segment_area(double h) { return r * r * std::acos(h / r) - h * std::sqrt(r * r - h * h); }

// Midpoint-rule integral of the chord lengths inside the rectangle: independent of the primitive
// used by the code. Its error comes from the sqrt at the disk's sides, O(step^1.5).
double quadrature_area(double cx, double cy, const Rect& rect) {
  const int n = 400000;
  const double a = std::max(cx - r, rect.x0), b = std::min(cx + r, rect.x1);
  if (b <= a) return 0.0;
  const double step = (b - a) / n;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double x = a + (k + 0.5) * step;
    const double h = std::sqrt(std::max(0.0, r * r - (x - cx) * (x - cx)));
    sum += std::max(0.0, std::min(cy + h, rect.y1) - std::max(cy - h, rect.y0));
  }
  return sum * step;
}

TEST(DiskRectOverlap, DisjointAndInside) {
  EXPECT_EQ(disk_rect_overlap_area(0.0, 0.0, r, {r, -r, 3 * r, r}), 0.0);  // touching a side
  EXPECT_EQ(disk_rect_overlap_area(0.0, 0.0, r, {0.8 * r, 0.8 * r, 2 * r, 2 * r}), 0.0);  // near a corner, outside
  EXPECT_NEAR(disk_rect_overlap_area(0.0, 0.0, r, {-r, -r, r, r}), pi * r * r, kExact);
  EXPECT_EQ(disk_rect_overlap_area(0.0, 0.0, r, {1.0, 1.0, 0.0, 2.0}), 0.0);  // empty rectangle
}

TEST(DiskRectOverlap, OneSideCutsACircleSegment) {
  for (double h : {-0.9, -0.5, -0.1, 0.0, 0.3, 0.7, 0.99}) {
    const double y = h * r;
    // The part above the chord y, then below it, then the same with the chord vertical.
    EXPECT_NEAR(disk_rect_overlap_area(0.0, 0.0, r, {-2 * r, y, 2 * r, 2 * r}), segment_area(y), kExact) << h;
    EXPECT_NEAR(disk_rect_overlap_area(0.0, 0.0, r, {-2 * r, -2 * r, 2 * r, y}), segment_area(-y), kExact) << h;
    EXPECT_NEAR(disk_rect_overlap_area(1.0, 2.0, r, {1.0 + y, 2.0 - 2 * r, 1.0 + 2 * r, 2.0 + 2 * r}),
                segment_area(y), 1e-9 * pi * r * r)  // centred far from the origin: round-off of 1 m
        << h;
  }
}

TEST(DiskRectOverlap, CentreOnACornerGivesAQuarterDisk) {
  const double q = 0.25 * pi * r * r;
  EXPECT_NEAR(disk_rect_overlap_area(0.0, 0.0, r, {0.0, 0.0, 3 * r, 3 * r}), q, kExact);
  EXPECT_NEAR(disk_rect_overlap_area(0.0, 0.0, r, {-3 * r, 0.0, 0.0, 3 * r}), q, kExact);
  EXPECT_NEAR(disk_rect_overlap_area(0.0, 0.0, r, {-3 * r, -3 * r, 0.0, 0.0}), q, kExact);
  EXPECT_NEAR(disk_rect_overlap_area(0.0, 0.0, r, {0.0, -3 * r, 3 * r, 0.0}), q, kExact);
}

TEST(DiskRectOverlap, QuadrantsAroundAnyPointAddUpToTheDisk) {
  for (auto [px, py] : {std::pair{0.3, -0.2}, {-0.6, 0.7}, {0.95, 0.0}, {0.5, 0.5}, {1.5, 0.2}}) {
    const double x = px * r, y = py * r, far = 3 * r;
    const double sum = disk_rect_overlap_area(0.0, 0.0, r, {-far, -far, x, y}) +
                       disk_rect_overlap_area(0.0, 0.0, r, {x, -far, far, y}) +
                       disk_rect_overlap_area(0.0, 0.0, r, {-far, y, x, far}) +
                       disk_rect_overlap_area(0.0, 0.0, r, {x, y, far, far});
    EXPECT_NEAR(sum, pi * r * r, kExact) << px << " " << py;
  }
}

TEST(DiskRectOverlap, TwoSidesThroughTheDiskMatchQuadrature) {
  // Corners inside the disk, a strip through it, and a rectangle crossing it on three sides.
  const Rect cases[] = {{0.2 * r, 0.3 * r, 2 * r, 2 * r}, {-2 * r, -2 * r, -0.4 * r, 0.1 * r},
                        {-0.5 * r, -2 * r, 0.5 * r, 2 * r}, {-0.3 * r, -0.8 * r, 0.6 * r, 2 * r},
                        {-0.9 * r, -0.9 * r, 0.9 * r, 0.9 * r}};
  for (const Rect& rect : cases)
    EXPECT_NEAR(disk_rect_overlap_area(0.0, 0.0, r, rect), quadrature_area(0.0, 0.0, rect), 1e-7 * pi * r * r)
        << rect.x0 / r << " " << rect.y0 / r << " " << rect.x1 / r << " " << rect.y1 / r;
  // A strip |x| < a has the closed form 2 (a sqrt(r^2 - a^2) + r^2 asin(a / r)).
  const double a = 0.5 * r;
  EXPECT_NEAR(disk_rect_overlap_area(0.0, 0.0, r, {-a, -2 * r, a, 2 * r}),
              2 * (a * std::sqrt(r * r - a * a) + r * r * std::asin(a / r)), kExact);
}

TEST(DiskRectOverlap, RectangleInsideTheDiskGivesItsOwnArea) {
  const Rect inside{-0.6 * r, -0.5 * r, 0.4 * r, 0.7 * r};  // corners within the disk
  EXPECT_NEAR(disk_rect_overlap_area(0.0, 0.0, r, inside), inside.area(), kExact);
  const Rect tiny{0.1 * r, 0.1 * r, 0.1001 * r, 0.1002 * r};
  EXPECT_NEAR(disk_rect_overlap_area(0.0, 0.0, r, tiny), tiny.area(), kExact);
}

// Random disks and rectangles against hit-or-miss sampling of the disk's bounding square:
// the estimate's standard deviation is 4 r^2 sqrt(p (1 - p) / N); allow 5 of them.
TEST(DiskRectOverlap, MatchesMonteCarloOnRandomConfigurations) {
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> coord(-2.0 * r, 2.0 * r), unit(-1.0, 1.0);
  const int samples = 200000;
  for (int c = 0; c < 25; ++c) {
    const double cx = 0.75 * coord(rng), cy = 0.75 * coord(rng);
    double xa = coord(rng), xb = coord(rng), ya = coord(rng), yb = coord(rng);
    const Rect rect{std::min(xa, xb), std::min(ya, yb), std::max(xa, xb), std::max(ya, yb)};
    int hits = 0;
    for (int s = 0; s < samples; ++s) {
      const double dx = r * unit(rng), dy = r * unit(rng);
      if (dx * dx + dy * dy <= r * r && rect.contains(cx + dx, cy + dy)) ++hits;
    }
    const double p = double(hits) / samples, box = 4 * r * r;
    const double sigma = box * std::sqrt(std::max(p * (1 - p), 1.0 / samples) / samples);
    EXPECT_NEAR(disk_rect_overlap_area(cx, cy, r, rect), p * box, 5 * sigma) << "configuration " << c;
  }
}

// Touching disks on a hex lattice fill pi / (2 sqrt 3) of the plane. A window spanning whole
// periods of the lattice (2r by 2 sqrt(3) r) holds exactly that fraction wherever it sits, when
// the cut disks count by their exact area: only round-off remains.
TEST(Porosity, HexLatticeOfTouchingDisks) {
  const double row = std::sqrt(3.0) * r;
  Grains grains;
  for (int j = -3; j < 50; ++j)
    for (int i = -3; i < 50; ++i)
      grains.add({2 * r * i + (j % 2 != 0 ? r : 0.0), row * j}, {}, r, 1607.0, 0);
  const double x0 = 0.37 * r, y0 = 0.61 * r;
  const Rect window{x0, y0, x0 + 40 * r, y0 + 20 * row};  // 20 by 10 periods
  EXPECT_NEAR(porosity(grains, window), 1.0 - pi / (2.0 * std::sqrt(3.0)), 1e-12);

  // A window of non-whole periods is off by at most the boundary's share of one period cell.
  const Rect odd{x0, y0, x0 + 41.3 * r, y0 + 19.4 * row};
  EXPECT_NEAR(porosity(grains, odd), 1.0 - pi / (2.0 * std::sqrt(3.0)),
              2.0 * (odd.x1 - odd.x0 + odd.y1 - odd.y0) * 2 * row / odd.area());
  // An empty window is all void.
  EXPECT_DOUBLE_EQ(porosity(grains, {1.0, 1.0, 1.1, 1.1}), 1.0);
}

}  // namespace
}  // namespace shearbox
