#include "engine/stability.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include <fmt/format.h>

namespace shearbox {

StabilityReport stability_limits(const Grains& grains, const Walls& walls, const ContactLawTable& laws,
                                 const WorldSettings& settings) {
  StabilityReport rep;
  rep.dt = settings.dt;
  if (grains.size() == 0) {
    rep.stable = true;
    rep.dt_limit = INFINITY;
    rep.explanation = "no grains";
    return rep;
  }
  const auto [rmin_it, rmax_it] = std::minmax_element(grains.radius.begin(), grains.radius.end());
  const double r_min = *rmin_it, r_max = *rmax_it;
  // Kissing number of the largest disk among the smallest ones (6 for equal disks).
  rep.max_contacts = static_cast<int>(std::floor(std::numbers::pi / std::asin(r_min / (r_max + r_min)) + 1e-9));

  // The stiffest and most damped single contact any grain can have, per unit of its own mass:
  // against the lightest partner of any material present, or against a wall.
  std::set<std::uint32_t> grain_materials(grains.material.begin(), grains.material.end());
  std::set<std::uint32_t> wall_materials;
  for (const Wall& w : walls) wall_materials.insert(w.material);
  double inv_m_max = 0.0;
  for (std::size_t i = 0; i < grains.size(); ++i) inv_m_max = std::max(inv_m_max, grains.inverse[i].mass);
  // For a disk I = m r^2 / 2, so arm^2/I = 2/m: W_t = 3/m against a wall, 6/m between equals.
  const double w_n_pair = 2.0 * inv_m_max, w_t_pair = 6.0 * inv_m_max;
  const double w_n_wall = inv_m_max, w_t_wall = 3.0 * inv_m_max;
  double stiff = 0.0, damp = 0.0;
  for (std::uint32_t a : grain_materials) {
    for (std::uint32_t b : grain_materials)
      if (laws.has(a, b)) {
        const ContactLaw& l = laws.get(a, b);
        stiff = std::max(stiff, l.kn * w_n_pair + l.ks * w_t_pair);
        damp = std::max(damp, l.eta_n * w_n_pair + l.eta_s * w_t_pair);
      }
    for (std::uint32_t b : wall_materials)
      if (laws.has(a, b)) {
        const ContactLaw& l = laws.get(a, b);
        stiff = std::max(stiff, l.kn * w_n_wall + l.ks * w_t_wall);
        damp = std::max(damp, l.eta_n * w_n_wall + l.eta_s * w_t_wall);
      }
  }
  rep.omega_max = std::sqrt(rep.max_contacts * stiff);
  rep.damping_rate_max = rep.max_contacts * damp;
  const double w = rep.omega_max, c = rep.damping_rate_max;
  if (settings.integrator.scheme == Scheme::implicit_dashpots) {
    rep.dt_limit = w > 0.0 ? 2.0 / w : INFINITY;
    rep.stable = settings.dt < rep.dt_limit;
    rep.explanation = fmt::format(
        "implicit dashpots: the springs need omega_max*dt < 2; omega_max <= {:.4g} rad/s for up to {} "
        "contacts a grain, so dt must be below {:.4g} s (asked {:.4g} s, omega_max*dt = {:.3g})",
        w, rep.max_contacts, rep.dt_limit, settings.dt, w * settings.dt);
  } else {
    // Largest dt with (w dt)^2 + 2 c dt < 4.
    rep.dt_limit = w > 0.0 ? (-c + std::sqrt(c * c + 4.0 * w * w)) / (w * w) : (c > 0.0 ? 2.0 / c : INFINITY);
    rep.stable = settings.dt < rep.dt_limit;
    rep.explanation = fmt::format(
        "explicit dashpots: need (omega_max dt)^2 + 2 c_max dt < 4 with omega_max <= {:.4g} rad/s and "
        "c_max <= {:.4g} 1/s for up to {} contacts a grain, so dt must be below {:.4g} s (asked {:.4g} s: "
        "(omega dt)^2 + 2 c dt = {:.3g}); the implicit scheme takes this step",
        w, c, rep.max_contacts, rep.dt_limit, settings.dt,
        w * w * settings.dt * settings.dt + 2.0 * c * settings.dt);
  }
  return rep;
}

}  // namespace shearbox
