#include "scenarios/shear_box/shear_results.hpp"

#include <algorithm>
#include <cmath>

namespace shearbox {

nlohmann::json ShearResults::summary() const {
  if (d_.empty()) return nullptr;
  // Peak: the largest mean over a bin of 0.1 mm of shear, of the stress carried across the plane.
  const double bin = 1e-4, end = d_.back();
  double peak = -INFINITY, peak_d = 0.0, peak_lid = 0.0;
  for (double from = 0.0; from < end; from += bin) {
    double tau = 0, d = 0, lid = 0;
    int n = 0;
    for (std::size_t k = 0; k < d_.size(); ++k)
      if (d_[k] > from && d_[k] <= from + bin) tau += rows_[k].plane, d += d_[k], lid += rows_[k].lid_displacement, ++n;
    if (n > 0 && tau / n > peak) {
      peak = tau / n;
      peak_d = d / n;
      peak_lid = lid / n;
    }
  }
  // Residual: the last quarter of the shear.
  const double from = 0.75 * end;
  double tau = 0, sigma = 0, wall = 0, box = 0, lid = 0, inertial = 0, inertial_mean = 0;
  int n = 0;
  for (std::size_t k = 0; k < d_.size(); ++k) {
    inertial = std::max(inertial, rows_[k].inertial);
    inertial_mean += rows_[k].inertial / double(d_.size());
    if (d_[k] < from) continue;
    tau += rows_[k].plane, sigma += rows_[k].normal_plane, wall += rows_[k].wall, box += rows_[k].upper_box, lid += rows_[k].lid;
    ++n;
  }
  n = std::max(n, 1);
  return {{"peak", {{"shear_stress_Pa", peak}, {"shear_displacement_mm", peak_d * 1e3}, {"lid_displacement_mm", peak_lid * 1e3}}},
          {"residual", {{"shear_stress_Pa", tau / n}, {"from_mm", from * 1e3}, {"to_mm", end * 1e3},
                        {"shear_stress_wall_Pa", wall / n}, {"shear_stress_upper_box_Pa", box / n}, {"lid_stress_Pa", lid / n}}},
          {"normal_stress_plane_Pa", sigma / n},
          {"friction_coefficient_residual", sigma / n > 0 ? tau / sigma : 0.0},
          // kn/(sigma L), L = 1 m: the overlap under the load is about 1/this of a diameter (the
          // paper's self-weight case: about 65 at its shear plane).
          {"stiffness_number_at_plane", sigma / n > 0 ? kn_ / (sigma / n * 1.0) : 0.0},
          {"stress_measure", "shear_stress_plane_Pa"},
          {"inertial_number_max", inertial},
          {"inertial_number_mean", inertial_mean}};
}

}  // namespace shearbox
