#include "engine/pair_kernels.hpp"

#include "engine/contact_solve.hpp"

namespace shearbox {

PairView PairView::of(ContactSet& s, Grains& g, const ContactLawTable& laws, double dt, bool warm_start) {
  return {s.first.data(),    s.second.data(),   s.nx.data(),       s.ny.data(),       s.arm_i.data(),
          s.arm_j.data(),    s.spring_n.data(), s.spring_t.data(), s.gain_n.data(),   s.gain_t.data(),
          s.dash_n.data(),   s.dash_t.data(),   s.xi.data(),       s.law.data(),      s.active.data(),
          s.sliding.data(),  g.pos.data(),      g.vel.data(),      g.radius.data(),   g.inverse.data(),
          g.material.data(), laws.data(),       static_cast<std::uint32_t>(laws.materials()), dt, warm_start};
}

void spring_pairs_scalar(const PairView& p, std::size_t begin, std::size_t end) {
  for (std::size_t k = begin; k < end; ++k) {
    const std::uint32_t i = p.i[k], j = p.j[k];
    p.law[k] = p.material[i] * p.materials + p.material[j];
    const double dx = p.pos[j].x - p.pos[i].x, dy = p.pos[j].y - p.pos[i].y;
    const double d = std::sqrt(dx * dx + dy * dy);
    const double ri = p.radius[i], rj = p.radius[j];
    const double delta = ri + rj - d;
    if (delta <= 0.0) {  // apart: its stretch stays until finish_contact() books it as lost
      p.active[k] = p.sliding[k] = 0;
      p.dash_n[k] = p.dash_t[k] = 0.0;
      continue;
    }
    const double nx = d > 0.0 ? dx / d : 1.0, ny = d > 0.0 ? dy / d : 0.0;
    const double arm_i = ri - 0.5 * delta, arm_j = rj - 0.5 * delta;
    const InverseMass qi = p.inverse[i], qj = p.inverse[j];
    const double w_n = qi.mass + qj.mass;
    const double w_t = w_n + arm_i * arm_i * qi.inertia + arm_j * arm_j * qj.inertia;
    const ContactSprings s = springs_at(p.laws[p.law[k]], delta, p.xi[k], w_n, w_t, p.dt);
    p.nx[k] = nx, p.ny[k] = ny, p.arm_i[k] = arm_i, p.arm_j[k] = arm_j;
    p.spring_n[k] = s.spring_n, p.spring_t[k] = s.spring_t, p.gain_n[k] = s.gain_n, p.gain_t[k] = s.gain_t;
    p.active[k] = 1;
    if (!p.warm_start) p.dash_n[k] = p.dash_t[k] = 0.0;
    apply_impulse({nx, ny, arm_i, arm_j}, Body{&p.vel[i], qi.mass, qi.inertia}, Body{&p.vel[j], qj.mass, qj.inertia}, p.dt,
                  s.spring_n + p.dash_n[k], s.spring_t + p.dash_t[k]);
  }
}

double sweep_pairs_scalar(const PairView& p, std::size_t begin, std::size_t end) {
  double largest = 0.0;
  for (std::size_t n = begin; n < end; ++n) {
    if (!p.active[n]) continue;
    const std::uint32_t i = p.i[n], j = p.j[n];
    const ContactFrame f{p.nx[n], p.ny[n], p.arm_i[n], p.arm_j[n]};
    const InverseMass qi = p.inverse[i], qj = p.inverse[j];
    const double w_n = qi.mass + qj.mass;  // as the spring pass found them: the same bits
    const double w_t = w_n + f.arm_i * f.arm_i * qi.inertia + f.arm_j * f.arm_j * qj.inertia;
    const ContactSprings s{p.spring_n[n], p.spring_t[n], p.gain_n[n], p.gain_t[n], w_n, w_t};
    const double change = solve_contact(f, s, p.laws[p.law[n]], {p.dash_n[n], p.dash_t[n], p.sliding[n]},
                                        Body{&p.vel[i], qi.mass, qi.inertia}, Body{&p.vel[j], qj.mass, qj.inertia}, p.dt);
    largest = std::max(largest, change);
  }
  return largest;
}

}  // namespace shearbox
