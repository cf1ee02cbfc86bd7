#include "engine/pair_sweep.hpp"

#include "engine/contact_solve.hpp"

namespace shearbox {

PairSweep PairSweep::of(ContactSet& pairs, Grains& grains, const ContactLawTable& laws, double dt) {
  return {pairs.first.data(),  pairs.second.data(),   pairs.nx.data(),       pairs.ny.data(),
          pairs.arm_i.data(),  pairs.arm_j.data(),    pairs.spring_n.data(), pairs.spring_t.data(),
          pairs.gain_n.data(), pairs.gain_t.data(),   pairs.w_n.data(),      pairs.w_t.data(),
          pairs.dash_n.data(), pairs.dash_t.data(),   pairs.law.data(),      pairs.active.data(),
          pairs.sliding.data(), grains.vel.data(),    grains.inv_mass.data(), grains.inv_inertia.data(),
          laws.data(),         dt};
}

double sweep_pairs_scalar(const PairSweep& p, std::size_t begin, std::size_t end) {
  double largest = 0.0;
  for (std::size_t n = begin; n < end; ++n) {
    if (!p.active[n]) continue;
    const std::uint32_t i = p.i[n], j = p.j[n];
    const ContactFrame f{p.nx[n], p.ny[n], p.arm_i[n], p.arm_j[n]};
    const ContactSprings s{p.spring_n[n], p.spring_t[n], p.gain_n[n], p.gain_t[n], p.w_n[n], p.w_t[n]};
    const double change = solve_contact(f, s, p.laws[p.law[n]], {p.dash_n[n], p.dash_t[n], p.sliding[n]},
                                        Body{&p.vel[i], p.inv_m[i], p.inv_i[i]}, Body{&p.vel[j], p.inv_m[j], p.inv_i[j]}, p.dt);
    largest = std::max(largest, change);
  }
  return largest;
}

}  // namespace shearbox
