#pragma once
// The free surface of a bed (DESIGN.md section 3): per column, the top of the highest grain that
// touches the bed.
#include <vector>

#include "engine/world.hpp"

namespace shearbox {

struct SurfacePoint {
  double x = 0.0;  // centre of the column, m
  double y = 0.0;  // top (y + r) of the highest grain of the column that touches the bed, m
};

// Columns of `column_width` from x0 to x1 (the last one may be narrower); a grain belongs to the
// column that holds its centre, half-open [left, right). "Touches the bed" means at least one
// active contact, with a grain or a wall, in the last step: a grain in flight over the bed does
// not make the surface (two grains colliding in flight would, for the steps they touch). A column
// with no such grain gets y = NaN, so that a gap shows as a gap rather than a made-up height.
std::vector<SurfacePoint> free_surface(const World& world, double x0, double x1, double column_width);

// Per grain, 1 if it had an active contact (grain or wall) in the last step.
std::vector<unsigned char> touching_grains(const World& world);

}  // namespace shearbox
