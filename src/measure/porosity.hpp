#pragma once
// Porosity of a window with disks cut by its edges counted by their exact intersection area
// (DESIGN.md section 3).
#include "engine/grains.hpp"
#include "measure/window.hpp"

namespace shearbox {

// Exact area, m^2, of the intersection of the disk of centre (cx, cy) and radius r with the
// rectangle: every case (inside, cut by one or two sides, rectangle inside the disk, disjoint).
double disk_rect_overlap_area(double cx, double cy, double r, const Rect& rect);

// 1 - (area of the disks inside the window) / (window area). Cost linear in the grain count.
// Overlapping disks count their overlap twice, so a squeezed bed may read slightly low.
double porosity(const Grains& grains, const Rect& window);

}  // namespace shearbox
