#include "engine/pair_kernels.hpp"

#include "engine/contact_solve.hpp"

namespace shearbox {

PairView PairView::of(ContactSet& s, Grains& g, const ContactLawTable& laws, double dt, bool warm_start,
                      const Velocity* vel_start) {
  return {s.first.data(),    s.second.data(),   s.nx.data(),       s.ny.data(),       s.arm_i.data(),
          s.arm_j.data(),    s.spring_n.data(), s.spring_t.data(), s.gain_n.data(),   s.gain_t.data(),
          s.dash_n.data(),   s.dash_t.data(),   s.xi.data(),       s.law.data(),      s.active.data(),
          s.sliding.data(),  g.pos.data(),      g.vel.data(),      vel_start,         g.radius.data(),
          g.inverse.data(),  laws.data(),
          dt,                warm_start};
}

namespace {

// Where pair k touches at x_n, and its springs; false (the pair marked apart) when it does not.
struct PairGeometry {
  ContactFrame frame;
  InverseMass qi, qj;
  double spring_n, spring_t;
};
inline bool pair_geometry(const PairView& p, std::size_t k, PairGeometry& g) {
  const std::uint32_t i = p.i[k], j = p.j[k];
  const double dx = p.pos[j].x - p.pos[i].x, dy = p.pos[j].y - p.pos[i].y;
  const double d = std::sqrt(dx * dx + dy * dy);
  const double ri = p.radius[i], rj = p.radius[j];
  const double delta = ri + rj - d;
  if (delta <= 0.0) {  // apart: its stretch stays until finish_contact() books it as lost
    p.active[k] = p.sliding[k] = 0;
    p.dash_n[k] = p.dash_t[k] = 0.0;
    return false;
  }
  const double nx = d > 0.0 ? dx / d : 1.0, ny = d > 0.0 ? dy / d : 0.0;
  g.frame = {nx, ny, ri - 0.5 * delta, rj - 0.5 * delta};
  g.qi = p.inverse[i], g.qj = p.inverse[j];
  const ContactLaw& law = p.laws[p.law[k]];
  g.spring_n = law.kn * delta, g.spring_t = -law.ks * p.xi[k];
  p.nx[k] = nx, p.ny[k] = ny, p.arm_i[k] = g.frame.arm_i, p.arm_j[k] = g.frame.arm_j;
  p.spring_n[k] = g.spring_n, p.spring_t[k] = g.spring_t;
  p.active[k] = 1;
  return true;
}

}  // namespace

void spring_pairs_scalar(const PairView& p, std::size_t begin, std::size_t end) {
  PairGeometry g;
  for (std::size_t k = begin; k < end; ++k) {
    if (!pair_geometry(p, k, g)) continue;
    const std::uint32_t i = p.i[k], j = p.j[k];
    const ContactFrame& f = g.frame;
    const double w_n = g.qi.mass + g.qj.mass;
    const double w_t = w_n + f.arm_i * f.arm_i * g.qi.inertia + f.arm_j * f.arm_j * g.qj.inertia;
    const ImplicitGains gains = implicit_gains(p.laws[p.law[k]], w_n, w_t, p.dt);
    p.gain_n[k] = gains.gain_n, p.gain_t[k] = gains.gain_t;
    if (!p.warm_start) p.dash_n[k] = p.dash_t[k] = 0.0;
    apply_impulse(f, Body{&p.vel[i], g.qi.mass, g.qi.inertia}, Body{&p.vel[j], g.qj.mass, g.qj.inertia}, p.dt,
                  g.spring_n + p.dash_n[k], g.spring_t + p.dash_t[k]);
  }
}

void explicit_pairs_scalar(const PairView& p, std::size_t begin, std::size_t end) {
  PairGeometry g;
  for (std::size_t k = begin; k < end; ++k) {
    if (!pair_geometry(p, k, g)) continue;
    const std::uint32_t i = p.i[k], j = p.j[k];
    explicit_dashpots(g.spring_n, g.spring_t, p.laws[p.law[k]], relative(g.frame, p.vel_start[i], p.vel_start[j]),
                      {p.dash_n[k], p.dash_t[k], p.sliding[k]});
    apply_impulse(g.frame, Body{&p.vel[i], g.qi.mass, g.qi.inertia}, Body{&p.vel[j], g.qj.mass, g.qj.inertia}, p.dt,
                  g.spring_n + p.dash_n[k], g.spring_t + p.dash_t[k]);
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

EnergyLedger FinishSums::total() const {
  EnergyLedger e;
  for (int l = 0; l < 8; ++l) {
    e.dissipated_normal += normal[l];
    e.dissipated_tangential += tangential[l];
    e.dissipated_slip += slip[l];
    e.lost_at_opening += opening[l];
  }
  return e;
}

void finish_pairs_scalar(const PairView& p, std::size_t begin, std::size_t end, std::size_t origin, FinishSums& sums) {
  const double dt = p.dt;
  for (std::size_t k = begin; k < end; ++k) {
    const std::size_t lane = (k - origin) & 7u;
    const ContactLaw& law = p.laws[p.law[k]];
    if (!p.active[k]) {
      if (p.xi[k] != 0.0) {
        sums.opening[lane] += 0.5 * law.ks * p.xi[k] * p.xi[k];
        p.xi[k] = 0.0;
      }
      continue;
    }
    const std::uint32_t i = p.i[k], j = p.j[k];
    const ContactFrame f{p.nx[k], p.ny[k], p.arm_i[k], p.arm_j[k]};
    const Relative u_new = relative(f, p.vel[i], p.vel[j]), u_old = relative(f, p.vel_start[i], p.vel_start[j]);
    const double approach = 0.5 * (u_new.approach + u_old.approach);
    const double slide = 0.5 * (u_new.slide + u_old.slide);
    const double ft = p.spring_t[k] + p.dash_t[k];
    sums.normal[lane] += dt * p.dash_n[k] * approach;
    const double xi_old = p.xi[k];
    double xi = xi_old + dt * u_new.slide;
    if (p.sliding[k]) {
      // The slider rule: the stretch is reset so that spring plus dashpot equal the cap (see
      // World::finish_contact(), which says what the budget books).
      xi = law.ks > 0.0 ? -(ft + law.eta_s * u_new.slide) / law.ks + dt * u_new.slide : 0.0;
      sums.slip[lane] += -dt * ft * slide - 0.5 * law.ks * (xi * xi - xi_old * xi_old);
    } else {
      sums.tangential[lane] += -dt * p.dash_t[k] * slide;
    }
    p.xi[k] = xi;
  }
}

}  // namespace shearbox
