#pragma once
// Stress and fabric of a window from its contacts (DESIGN.md section 3).
#include "engine/world.hpp"
#include "measure/window.hpp"

namespace shearbox {

// A 2x2 tensor; (a (x) b)_ij = a_i b_j, so xy = a_x b_y.
struct Tensor2 {
  double xx = 0.0, xy = 0.0, yx = 0.0, yy = 0.0;
};

// Love-Weber mean stress of the window, Pa, compression positive:
//   sigma = -(1/A) sum over grains i with centre in the window, over i's active contacts c
//           (grain-grain and grain-wall), of f_c (x) l_c,
// f_c the force of the contact ON grain i (N/m) and l_c the branch vector from i's centre to the
// contact point. A is the window's area. The minus sign makes a squeezed window positive: a
// contact pushes a grain away from itself, against its branch vector.
// At static equilibrium a grain's sum is exactly the integral of the stress over the grain
// (gravity acts at the centre and adds nothing) and the voids carry none, so this is the window's
// mean stress up to the grains its edges cut: those count whole or not at all, by their centre.
Tensor2 love_weber_stress(const World& world, const Rect& window);

// Fabric tensor: mean of n (x) n over the active contacts, grain-grain and grain-wall, of the
// grains whose centre lies in the window. A grain-grain contact counts once per grain of it in
// the window (twice when both are inside), the same weighting as the stress. n (x) n does not
// depend on n's sign, so the trace is 1. Zero when there is no contact.
Tensor2 fabric(const World& world, const Rect& window);

}  // namespace shearbox
