#pragma once
// Horizontal velocity against height, and the width of the shear zone it shows (for the
// inertial number of DESIGN.md section 3).
#include <cstddef>
#include <vector>

#include "engine/grains.hpp"

namespace shearbox {

struct ProfileBin {
  double y_low = 0.0, y_high = 0.0;  // band [y_low, y_high), m
  double y_mid = 0.0;                // its middle, m: where mean_vx is taken to hold
  double mean_vx = 0.0;              // mean vx of the grains with centre in the band, m/s (NaN if none)
  std::size_t count = 0;
};

// Bands of `bin_height` from y0 to y1 (the last one may be lower), over the grains whose centre
// has x in [x0, x1].
std::vector<ProfileBin> velocity_profile(const Grains& grains, double x0, double x1, double y0,
                                         double y1, double bin_height);

// Width, m, of the band over which the mean vx passes from 10 % to 90 % of the way from v_low to
// v_high. The profile is the piecewise-linear interpolation of mean_vx between the middles of
// consecutive non-empty bins; the width is the total height over which it lies strictly between
// the two levels. For a monotone profile that is |y(90 %) - y(10 %)|, whichever way the velocity
// runs; noise that crosses a level back and forth adds only the heights actually inside, instead
// of jumping to another crossing. Heights outside the first and last bin middles do not count.
double shear_zone_width(const std::vector<ProfileBin>& profile, double v_low, double v_high);

}  // namespace shearbox
