#pragma once
// Table 1 of the paper and the 2-D mass convention, for the engine's tests.
#include <cmath>
#include <numbers>

#include "engine/world.hpp"

namespace shearbox::test {

inline constexpr double kRadius = 0.5e-3;    // m
inline constexpr double kDensity = 1607.0;   // kg/m^3 (1 m deep disks)
inline const double kMass = kDensity * std::numbers::pi * kRadius * kRadius;

inline ContactLaw grain_grain() { return {20000.0, 5000.0, 7.10, 3.55, 1.0}; }
inline ContactLaw grain_wall() { return {30000.0, 7500.0, 8.70, 4.35, 0.5}; }

// Material 0: grains; material 1: walls.
inline ContactLawTable paper_laws(ContactLaw gg = grain_grain(), ContactLaw gw = grain_wall()) {
  ContactLawTable laws(2);
  laws.set(0, 0, gg);
  laws.set(0, 1, gw);
  laws.set(1, 1, ContactLaw{});
  return laws;
}

inline WorldSettings settings(double dt, Vec2 gravity = {0.0, 0.0}) {
  WorldSettings s;
  s.dt = dt;
  s.gravity = gravity;
  s.integrator.tolerance = 1e-12;
  s.integrator.max_sweeps = 200;
  s.adapt_threads = false;  // a test of two threads runs on two throughout
  return s;
}

// Coefficient of restitution and duration of a no-tension Voigt contact (Schwager and Poeschel
// 2007): the contact ends when kn*delta + eta*d(delta)/dt reaches zero, and then e = exp(-beta t).
struct Impact {
  double restitution;
  double duration;  // s
};
inline Impact no_tension_impact(double k, double eta, double m_eff) {
  const double w0 = std::sqrt(k / m_eff), beta = eta / (2.0 * m_eff);
  double t = 0.0;
  if (beta < w0 * (1.0 - 1e-9)) {
    const double w = std::sqrt(w0 * w0 - beta * beta);
    t = (std::numbers::pi - 2.0 * std::atan(beta / w)) / w;
  } else if (beta > w0 * (1.0 + 1e-9)) {
    const double W = std::sqrt(beta * beta - w0 * w0);
    t = std::log((beta + W) / (beta - W)) / W;
  } else {
    t = 2.0 / beta;
  }
  return {std::exp(-beta * t), t};
}

}  // namespace shearbox::test
