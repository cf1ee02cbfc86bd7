#include "measure/velocity_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "measure/window.hpp"

namespace shearbox {

std::vector<ProfileBin> velocity_profile(const Grains& grains, double x0, double x1, double y0,
                                         double y1, double bin_height) {
  const std::size_t bins = band_count(y1 - y0, bin_height);
  std::vector<ProfileBin> profile(bins);
  if (bins == 0) return profile;
  std::vector<double> sum(bins, 0.0);
  for (std::size_t i = 0; i < grains.size(); ++i) {
    const double x = grains.pos[i].x, y = grains.pos[i].y;
    if (!(x >= x0 && x <= x1 && y >= y0 && y < y1)) continue;
    const std::size_t b = std::min(bins - 1, static_cast<std::size_t>((y - y0) / bin_height));
    sum[b] += grains.vel[i].vx;
    ++profile[b].count;
  }
  for (std::size_t b = 0; b < bins; ++b) {
    ProfileBin& bin = profile[b];
    bin.y_low = y0 + static_cast<double>(b) * bin_height;
    bin.y_high = std::min(bin.y_low + bin_height, y1);
    bin.y_mid = 0.5 * (bin.y_low + bin.y_high);
    bin.mean_vx = bin.count > 0 ? sum[b] / static_cast<double>(bin.count)
                                : std::numeric_limits<double>::quiet_NaN();
  }
  return profile;
}

double shear_zone_width(const std::vector<ProfileBin>& profile, double v_low, double v_high) {
  const double span = v_high - v_low;
  if (span == 0.0) return std::numeric_limits<double>::quiet_NaN();
  // u: the fraction of the way from v_low to v_high; the zone is where 0.1 < u < 0.9.
  auto u = [&](const ProfileBin& b) { return (b.mean_vx - v_low) / span; };
  constexpr double lo = 0.1, hi = 0.9;
  double width = 0.0;
  const ProfileBin* previous = nullptr;
  for (const ProfileBin& bin : profile) {
    if (bin.count == 0) continue;
    if (previous != nullptr) {
      const double ua = u(*previous), ub = u(bin), height = bin.y_mid - previous->y_mid;
      if (ua == ub) {
        if (ua > lo && ua < hi) width += height;
      } else {
        // Linear between the middles: the part of [min u, max u] inside (lo, hi) is the part of
        // the height inside the zone.
        const double inside = std::min(std::max(ua, ub), hi) - std::max(std::min(ua, ub), lo);
        if (inside > 0.0) width += height * inside / std::abs(ub - ua);
      }
    }
    previous = &bin;
  }
  return width;
}

}  // namespace shearbox
