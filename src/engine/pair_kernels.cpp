#include "engine/pair_kernels.hpp"

#include "engine/contact_solve.hpp"

namespace shearbox {

PairView PairView::of(ContactSet& s, Grains& g, const ContactLawTable& laws, double dt, bool warm_start,
                      const Velocity* vel_start) {
  PairView v{};
  v.i = s.first.data(), v.j = s.second.data();
  v.nx = s.nx.data(), v.ny = s.ny.data(), v.arm_i = s.arm_i.data(), v.arm_j = s.arm_j.data();
  v.spring_n = s.spring_n.data(), v.spring_t = s.spring_t.data(), v.gain_n = s.gain_n.data(), v.gain_t = s.gain_t.data();
  v.dash_n = s.dash_n.data(), v.dash_t = s.dash_t.data(), v.xi = s.xi.data(), v.law = s.law.data();
  v.active = s.active.data(), v.sliding = s.sliding.data();
  v.pos = g.pos.data(), v.vel = g.vel.data(), v.vel_start = vel_start;
  v.start_approach = s.gain_n.data(), v.start_slide = s.gain_t.data();
  v.radius = g.radius.data(), v.inverse = g.inverse.data(), v.laws = laws.data();
  v.dt = dt, v.warm_start = warm_start;
  v.prefetch = s.size() >= kPrefetchPairs;
  return v;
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

// Pair k's impulse dt * (fn, ft) in its frame: added to its grains, or with p.log set written there,
// computed from -0.0 (see ImpulseLog).
inline void apply_or_log(const PairView& p, std::size_t k, const PairGeometry& g, double fn, double ft) {
  const std::uint32_t i = p.i[k], j = p.j[k];
  if (!p.log) {
    apply_impulse(g.frame, Body{&p.vel[i], g.qi.mass, g.qi.inertia}, Body{&p.vel[j], g.qj.mass, g.qj.inertia}, p.dt,
                  fn, ft);
    return;
  }
  Velocity a{-0.0, -0.0, -0.0}, b{-0.0, -0.0, -0.0};
  apply_impulse(g.frame, Body{&a, g.qi.mass, g.qi.inertia}, Body{&b, g.qj.mass, g.qj.inertia}, p.dt, fn, ft);
  const ImpulseLog& log = *p.log;
  const std::size_t e = k - log.origin;
  log.ix[e] = a.vx, log.iy[e] = a.vy, log.iw[e] = a.w;
  log.jx[e] = b.vx, log.jy[e] = b.vy, log.jw[e] = b.w;
}

// explicit_pairs_scalar() for pair k.
inline void explicit_pair(const PairView& p, std::size_t k) {
  PairGeometry g;
  if (!pair_geometry(p, k, g)) return;
  const std::uint32_t i = p.i[k], j = p.j[k];
  const Relative u = relative(g.frame, p.vel_start[i], p.vel_start[j]);
  p.start_approach[k] = u.approach, p.start_slide[k] = u.slide;
  explicit_dashpots(g.spring_n, g.spring_t, p.laws[p.law[k]], u, {p.dash_n[k], p.dash_t[k], p.sliding[k]});
  apply_or_log(p, k, g, g.spring_n + p.dash_n[k], g.spring_t + p.dash_t[k]);
}

// finish_pairs_scalar() for pair k, into `lane` of the sums.
inline void finish_pair(const PairView& p, std::size_t k, std::size_t lane, FinishSums& sums, const Velocity* end_vel,
                        const Velocity* start_vel) {
  const ContactLaw& law = p.laws[p.law[k]];
  if (!p.active[k]) {
    if (p.xi[k] != 0.0) {
      sums.opening[lane] += opening_loss(law, p.xi[k]);
      p.xi[k] = 0.0;
    }
    return;
  }
  const std::uint32_t i = p.i[k], j = p.j[k];
  const ContactFrame f{p.nx[k], p.ny[k], p.arm_i[k], p.arm_j[k]};
  const Relative u_old = start_vel ? relative(f, start_vel[i], start_vel[j]) : Relative{p.start_approach[k], p.start_slide[k]};
  const FinishedContact c = finish_touching(law, p.sliding[k], p.xi[k], p.spring_t[k], p.dash_n[k], p.dash_t[k],
                                            relative(f, end_vel[i], end_vel[j]), u_old, p.dt);
  sums.normal[lane] += c.normal;
  (p.sliding[k] ? sums.slip : sums.tangential)[lane] += c.tangential;
  p.xi[k] = c.xi;
}

// spring_pairs_scalar() for pair k.
inline void spring_pair(const PairView& p, std::size_t k) {
  PairGeometry g;
  if (!pair_geometry(p, k, g)) return;
  const ContactFrame& f = g.frame;
  const double w_n = g.qi.mass + g.qj.mass;
  const double w_t = w_n + f.arm_i * f.arm_i * g.qi.inertia + f.arm_j * f.arm_j * g.qj.inertia;
  const ImplicitGains gains = implicit_gains(p.laws[p.law[k]], w_n, w_t, p.dt);
  p.gain_n[k] = gains.gain_n, p.gain_t[k] = gains.gain_t;
  if (!p.warm_start) p.dash_n[k] = p.dash_t[k] = 0.0;
  apply_or_log(p, k, g, g.spring_n + p.dash_n[k], g.spring_t + p.dash_t[k]);
}

// Pair k's dashpot forces kept for the next step, and with p.extrapolate replaced by the guess.
inline void keep_dashpots(const PairView& p, std::size_t k) {
  const double n = p.dash_n[k], t = p.dash_t[k];
  if (p.extrapolate) {
    p.dash_n[k] = extrapolated_guess(n, p.before_n[k]);
    p.dash_t[k] = extrapolated_guess(t, p.before_t[k]);
  }
  p.before_n[k] = float(n);
  p.before_t[k] = float(t);
}

}  // namespace

void spring_pairs_scalar(const PairView& p, std::size_t begin, std::size_t end) {
  for (std::size_t k = begin; k < end; ++k) spring_pair(p, k);
}

void spring_pairs_fused_scalar(const PairView& p, std::size_t begin, std::size_t end, std::size_t origin,
                               FinishSums& sums) {
  for (std::size_t k = begin; k < end; ++k) {
    finish_pair(p, k, (k - origin) & 7u, sums, p.vel_start, p.vel_before);
    if (p.before_n) keep_dashpots(p, k);
    spring_pair(p, k);
  }
}

void explicit_pairs_scalar(const PairView& p, std::size_t begin, std::size_t end) {
  for (std::size_t k = begin; k < end; ++k) explicit_pair(p, k);
}

void explicit_pairs_fused_scalar(const PairView& p, std::size_t begin, std::size_t end, std::size_t origin,
                                 FinishSums& sums) {
  for (std::size_t k = begin; k < end; ++k) {
    finish_pair(p, k, (k - origin) & 7u, sums, p.vel_start, nullptr);
    explicit_pair(p, k);
  }
}

// A block's pairs [begin, end) can be left out of this sweep when, for each active one, its grains'
// recorded changes have grown by less than skip_below since its last visit: |dvx| + |dvy| + r |dw|
// of each grain bounds the change of the pair's relative velocity (normal and tangential, the
// lever arms being at most the radii), and right after its visit a pair's implicit dashpot solves
// its two-body problem exactly, so the visit it is spared would change that velocity by less.
bool block_unchanged(const PairView& p, std::size_t begin, std::size_t end) {
  for (std::size_t n = begin; n < end; ++n) {
    if (!p.active[n]) continue;
    const double since = (p.vel[p.i[n]].moved + p.vel[p.j[n]].moved) - p.seen[n];
    if (!(since < p.skip_below)) return false;
  }
  return true;
}

namespace {

// Velocity::moved of both grains grown by a visit's impulse, and their sum kept as the pair's seen.
// r |dw| = r arm |dt d_t| / I <= 2 |dt d_t| / m for a disk (I = m r^2 / 2, arm <= r), so the
// spin's part needs no radius.
inline void record_visit(const PairView& p, std::size_t n, const ContactFrame& f, double d_n, double d_t) {
  const std::uint32_t i = p.i[n], j = p.j[n];
  const double px = p.dt * (-d_n * f.nx - d_t * f.ny), py = p.dt * (-d_n * f.ny + d_t * f.nx);
  const double size = (std::abs(px) + std::abs(py)) + 2.0 * std::abs(p.dt * d_t);
  p.vel[i].moved += p.inverse[i].mass * size;
  p.vel[j].moved += p.inverse[j].mass * size;
  p.seen[n] = p.vel[i].moved + p.vel[j].moved;
}

double sweep_block_scalar(const PairView& p, std::size_t begin, std::size_t end) {
  double largest = 0.0;
  for (std::size_t n = begin; n < end; ++n) {
    if (!p.active[n]) continue;
    const std::uint32_t i = p.i[n], j = p.j[n];
    const ContactFrame f{p.nx[n], p.ny[n], p.arm_i[n], p.arm_j[n]};
    const InverseMass qi = p.inverse[i], qj = p.inverse[j];
    const double w_n = qi.mass + qj.mass;  // as the spring pass found them: the same bits
    const double w_t = w_n + f.arm_i * f.arm_i * qi.inertia + f.arm_j * f.arm_j * qj.inertia;
    const ContactSprings s{p.spring_n[n], p.spring_t[n], p.gain_n[n], p.gain_t[n], w_n, w_t};
    const double dn0 = p.dash_n[n], dt0 = p.dash_t[n];
    const double change = solve_contact(f, s, p.laws[p.law[n]], {p.dash_n[n], p.dash_t[n], p.sliding[n]},
                                        Body{&p.vel[i], qi.mass, qi.inertia}, Body{&p.vel[j], qj.mass, qj.inertia}, p.dt);
    if (p.seen) record_visit(p, n, f, p.dash_n[n] - dn0, p.dash_t[n] - dt0);
    largest = std::max(largest, change);
  }
  return largest;
}

}  // namespace

double sweep_pairs_scalar(const PairView& p, std::size_t begin, std::size_t end) {
  if (!p.seen) return sweep_block_scalar(p, begin, end);
  double largest = 0.0;
  for (std::size_t b = begin; b < end; b += kSkipBlock) {
    const std::size_t e = std::min(end, b + kSkipBlock);
    if (p.skip_below > 0.0 && block_unchanged(p, b, e)) continue;
    largest = std::max(largest, sweep_block_scalar(p, b, e));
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

void finish_pairs_scalar(const PairView& p, std::size_t begin, std::size_t end, std::size_t origin, FinishSums& sums,
                         const Velocity* end_vel, const Velocity* start_vel) {
  for (std::size_t k = begin; k < end; ++k) finish_pair(p, k, (k - origin) & 7u, sums, end_vel, start_vel);
}

}  // namespace shearbox
