#pragma once
// The arithmetic of one contact within a step (docs/integrator.md): its relative velocity, the
// impulse it exchanges, and one Gauss-Seidel visit of its implicit dashpots. Used by the scalar
// pair loops (pair_kernels.cpp) and the wall contacts (world.cpp), and written again, operation
// for operation, in the vector kernels (pair_kernels_avx2.cpp, pair_kernels_avx512.cpp), so that
// all give the same bits: a change here is a change to all three files, which
// tests/engine/pair_kernels_test.cpp compares bit for bit.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "engine/contact_law.hpp"
#include "engine/grains.hpp"

namespace shearbox {

// One side of a contact as the solver sees it: a grain, or a wall (zero inverse mass).
struct Body {
  Velocity* v;
  double inv_m;
  double inv_i;
};

// Where a contact acts: the unit normal from i to j and the lever arms of both sides.
struct ContactFrame {
  double nx, ny, arm_i, arm_j;
};

struct Relative {
  double approach;  // d(delta)/dt, m/s: positive while the bodies close
  double slide;     // u_t, m/s: velocity of i's surface relative to j's along t
};

inline Relative relative(const ContactFrame& f, const Velocity& a, const Velocity& b) {
  const double dvx = a.vx - b.vx, dvy = a.vy - b.vy;
  return {dvx * f.nx + dvy * f.ny, -dvx * f.ny + dvy * f.nx + a.w * f.arm_i + b.w * f.arm_j};
}

// Adds the impulse dt*(-fn n + ft t) to i and its opposite to j; the torques about the contact
// point keep angular momentum (see docs/integrator.md).
inline void apply_impulse(const ContactFrame& f, Body i, Body j, double dt, double fn, double ft) {
  const double px = dt * (-fn * f.nx - ft * f.ny), py = dt * (-fn * f.ny + ft * f.nx);
  i.v->vx += px * i.inv_m;
  i.v->vy += py * i.inv_m;
  i.v->w += dt * f.arm_i * ft * i.inv_i;
  j.v->vx -= px * j.inv_m;
  j.v->vy -= py * j.inv_m;
  j.v->w += dt * f.arm_j * ft * j.inv_i;
}

// What a visit needs besides the frame: the springs and the pair's implicit response.
struct ContactSprings {
  double spring_n, spring_t, gain_n, gain_t, w_n, w_t;
};

// A contact's implicit response to its dashpots given the inverse effective masses w_n (along n)
// and w_t (along t, spins included).
struct ImplicitGains {
  double gain_n, gain_t;
};
inline ImplicitGains implicit_gains(const ContactLaw& law, double w_n, double w_t, double dt) {
  return {1.0 / (1.0 + dt * law.eta_n * w_n), 1.0 / (1.0 + dt * law.eta_s * w_t)};
}

// The contact's dashpot forces, updated in place by a visit.
struct DashpotForces {
  double& dash_n;
  double& dash_t;
  std::uint8_t& sliding;
};

// One Gauss-Seidel visit: the exact implicit dashpot response of this contact alone, given the
// current velocities, projected on the no-tension and Coulomb limits. Returns the largest
// velocity change it made, m/s.
inline double solve_contact(const ContactFrame& f, const ContactSprings& s, const ContactLaw& law,
                            DashpotForces d, Body i, Body j, double dt) {
  const Relative u = relative(f, *i.v, *j.v);
  double dash_n = d.dash_n + (law.eta_n * u.approach - d.dash_n) * s.gain_n;
  if (s.spring_n + dash_n < 0.0) dash_n = -s.spring_n;  // never attractive
  const double fn = s.spring_n + dash_n;
  double dash_t = d.dash_t + (-law.eta_s * u.slide - d.dash_t) * s.gain_t;
  double ft = s.spring_t + dash_t;
  const double cap = law.mu * fn;
  d.sliding = std::abs(ft) > cap;
  if (d.sliding) {
    ft = std::copysign(cap, ft);
    dash_t = ft - s.spring_t;
  }
  const double d_n = dash_n - d.dash_n, d_t = dash_t - d.dash_t;
  d.dash_n = dash_n;
  d.dash_t = dash_t;
  apply_impulse(f, i, j, dt, d_n, d_t);
  return dt * std::max(std::abs(d_n) * s.w_n, std::abs(d_t) * s.w_t);
}

// The finish of a touching contact over a step: its new tangential stretch and the step's energy
// terms, with the relative velocities of the step's start (u_old) and end (u_new) averaged so that
// dKE = dt F.v_mean holds exactly. `tangential` is the slider's loss while it slides, the
// tangential dashpot's otherwise.
struct FinishedContact {
  double xi;          // m
  double normal;      // J/m, normal dashpot (and the no-tension clamp)
  double tangential;  // J/m
};
inline FinishedContact finish_touching(const ContactLaw& law, bool sliding, double xi_old, double spring_t,
                                       double dash_n, double dash_t, const Relative& u_new, const Relative& u_old,
                                       double dt) {
  const double approach = 0.5 * (u_new.approach + u_old.approach);
  const double slide = 0.5 * (u_new.slide + u_old.slide);
  const double ft = spring_t + dash_t;
  FinishedContact c{xi_old + dt * u_new.slide, dt * dash_n * approach, 0.0};
  if (sliding) {
    // The slider rule: the stretch is reset so that spring plus dashpot equal the cap. While the
    // slider holds, it sets the force, so the step's tangential loss is all its own. (The rule can
    // also store energy in the reset spring when the dashpot alone exceeds the cap; the budget
    // shows that as negative slip rather than hiding it.)
    c.xi = law.ks > 0.0 ? -(ft + law.eta_s * u_new.slide) / law.ks + dt * u_new.slide : 0.0;
    c.tangential = -dt * ft * slide - 0.5 * law.ks * (c.xi * c.xi - xi_old * xi_old);
  } else {
    c.tangential = -dt * dash_t * slide;
  }
  return c;
}

// The implicit scheme's extrapolated warm start for one dashpot force d, given the d of the step
// before (kept in single precision: only the guess depends on it): d + (d - before) where the
// last step changed d by less than half of it, d elsewhere (World::extrapolate_dashpots()).
inline double extrapolated_guess(double d, float before) {
  const double change = d - double(before);
  return std::abs(change) < 0.5 * std::abs(d) ? d + change : d;
}

// The spring energy a stretch holds, lost when its contact opens.
inline double opening_loss(const ContactLaw& law, double xi) { return 0.5 * law.ks * xi * xi; }

// Explicit dashpots at the relative velocity u of the step's start (the scheme of LAMMPS-like
// codes), with the same limits.
inline void explicit_dashpots(double spring_n, double spring_t, const ContactLaw& law, const Relative& u,
                              DashpotForces d) {
  d.dash_n = law.eta_n * u.approach;
  if (spring_n + d.dash_n < 0.0) d.dash_n = -spring_n;
  const double fn = spring_n + d.dash_n;
  double ft = spring_t - law.eta_s * u.slide;
  d.sliding = std::abs(ft) > law.mu * fn;
  if (d.sliding) ft = std::copysign(law.mu * fn, ft);
  d.dash_t = ft - spring_t;
}

}  // namespace shearbox
