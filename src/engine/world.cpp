#include "engine/world.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "engine/geometry.hpp"
#include "engine/parallel.hpp"

namespace shearbox {
namespace {

// One side of a contact as the solver sees it: a grain, or a wall (zero inverse mass).
struct Body {
  Velocity* v;
  double inv_m;
  double inv_i;
};

struct Relative {
  double approach;  // d(delta)/dt, m/s: positive while the bodies close
  double slide;     // u_t, m/s: velocity of i's surface relative to j's along t
};

// Below this many solver rows (a bed of about 6000 grains) the spring pass and the sweeps run on
// one thread: each colour costs the team a barrier, and on a shared machine a barrier waits for
// a thread that another process may hold (docs/performance.md).
constexpr std::size_t kRowsParallel = 16384;

template <class Row>
inline Relative relative(const Row& r, const Velocity& a, const Velocity& b) {
  const double dvx = a.vx - b.vx, dvy = a.vy - b.vy;
  return {dvx * r.nx + dvy * r.ny, -dvx * r.ny + dvy * r.nx + a.w * r.arm_i + b.w * r.arm_j};
}

// Adds the impulse dt*(-fn n + ft t) to i and its opposite to j; the torques about the contact
// point keep angular momentum (see docs/integrator.md).
template <class Row>
inline void apply_impulse(const Row& r, Body i, Body j, double dt, double fn, double ft) {
  const double px = dt * (-fn * r.nx - ft * r.ny), py = dt * (-fn * r.ny + ft * r.nx);
  i.v->vx += px * i.inv_m;
  i.v->vy += py * i.inv_m;
  i.v->w += dt * r.arm_i * ft * i.inv_i;
  j.v->vx -= px * j.inv_m;
  j.v->vy -= py * j.inv_m;
  j.v->w += dt * r.arm_j * ft * j.inv_i;
}

// One Gauss-Seidel visit: the exact implicit dashpot response of this contact alone, given the
// current velocities, projected on the no-tension and Coulomb limits. Returns the largest
// velocity change it made, m/s.
template <class Row, class Law>
inline double solve_contact(Row& r, const Law& law, Body i, Body j, double dt) {
  const Relative u = relative(r, *i.v, *j.v);
  double dash_n = r.dash_n + (law.eta_n * u.approach - r.dash_n) * r.gain_n;
  if (r.spring_n + dash_n < 0.0) dash_n = -r.spring_n;  // never attractive
  const double fn = r.spring_n + dash_n;
  double dash_t = r.dash_t + (-law.eta_s * u.slide - r.dash_t) * r.gain_t;
  double ft = r.spring_t + dash_t;
  const double cap = law.mu * fn;
  r.sliding = std::abs(ft) > cap;
  if (r.sliding) {
    ft = std::copysign(cap, ft);
    dash_t = ft - r.spring_t;
  }
  const double d_n = dash_n - r.dash_n, d_t = dash_t - r.dash_t;
  r.dash_n = dash_n;
  r.dash_t = dash_t;
  apply_impulse(r, i, j, dt, d_n, d_t);
  return dt * std::max(std::abs(d_n) * r.w_n, std::abs(d_t) * r.w_t);
}

// Explicit dashpots at v_n (the scheme of LAMMPS-like codes), with the same limits.
inline void explicit_dashpots(ContactRow& r, const ContactLaw& law, const Relative& u) {
  r.dash_n = law.eta_n * u.approach;
  if (r.spring_n + r.dash_n < 0.0) r.dash_n = -r.spring_n;
  const double fn = r.spring_n + r.dash_n;
  double ft = r.spring_t - law.eta_s * u.slide;
  r.sliding = std::abs(ft) > law.mu * fn;
  if (r.sliding) ft = std::copysign(law.mu * fn, ft);
  r.dash_t = ft - r.spring_t;
}

// Fills the geometry and springs of a contact found at overlap `delta` along unit normal n.
inline void set_row(ContactRow& r, const ContactLaw& law, double nx, double ny, double delta,
                    double arm_i, double arm_j, double w_n, double w_t, double xi, double dt) {
  r.nx = nx;
  r.ny = ny;
  r.delta = delta;
  r.arm_i = arm_i;
  r.arm_j = arm_j;
  r.w_n = w_n;
  r.w_t = w_t;
  r.spring_n = law.kn * delta;
  r.spring_t = -law.ks * xi;
  r.gain_n = 1.0 / (1.0 + dt * law.eta_n * w_n);
  r.gain_t = 1.0 / (1.0 + dt * law.eta_s * w_t);
}

struct EnergySums {
  EnergyLedger ledger;
  double elastic = 0.0;
  EnergySums& operator+=(const EnergySums& o) {
    ledger += o.ledger;
    elastic += o.elastic;
    return *this;
  }
};

}  // namespace

// Visits every active contact in the fixed colour order: pairs of colour 0, wall contacts of
// colour 0, pairs of colour 1, ... No grain appears twice within a colour, so a colour may be
// split among threads without changing a single bit of the result. Returns the largest value
// the visits returned (a maximum does not depend on the order it is taken in).
template <class Visit>
double World::for_each_contact_in_order(Visit&& visit) {
  double largest = 0.0;
  auto pair = [&](std::uint32_t k) {
    ContactRow& r = pairs_.row[k];
    if (!r.active) return 0.0;
    const std::uint32_t i = pairs_.first[k], j = pairs_.second[k];
    return visit(r, Body{&grains_.vel[i], grains_.inv_mass[i], grains_.inv_inertia[i]},
                 Body{&grains_.vel[j], grains_.inv_mass[j], grains_.inv_inertia[j]});
  };
  auto wall = [&](std::uint32_t k) {
    ContactRow& r = wall_contacts_.row[k];
    if (!r.active) return 0.0;
    const std::uint32_t i = wall_contacts_.first[k];
    const Wall& w = walls_[wall_contacts_.second[k]];
    Velocity wall_velocity{w.velocity.x, w.velocity.y, 0.0};  // immovable: inverse mass 0
    return visit(r, Body{&grains_.vel[i], grains_.inv_mass[i], grains_.inv_inertia[i]}, Body{&wall_velocity, 0.0, 0.0});
  };
  // A colour is split among threads only when it is large enough to pay for the fork.
  auto run = [&](const std::vector<std::uint32_t>& order, long begin, long end, auto&& body) {
    if (end - begin >= long(kParallelThreshold / 4)) {
#pragma omp parallel for schedule(static) reduction(max : largest)
      for (long n = begin; n < end; ++n) largest = std::max(largest, body(order[std::size_t(n)]));
    } else {
      for (long n = begin; n < end; ++n) largest = std::max(largest, body(order[std::size_t(n)]));
    }
  };
  const std::size_t colours = colouring_.colours();
  for (std::size_t c = 0; c < colours; ++c) {
    run(colouring_.pair_order, colouring_.pair_offsets[c], colouring_.pair_offsets[c + 1], pair);
    run(colouring_.wall_order, colouring_.wall_offsets[c], colouring_.wall_offsets[c + 1], wall);
  }
  return largest;
}

// Called by every thread of the current team (or by one thread outside a parallel region):
// visits the solver rows colour by colour, each colour split among the team, with a barrier
// after each colour. Returns the largest value this thread's visits returned.
template <class Visit>
double World::visit_rows(Visit&& visit) {
  double largest = 0.0;
  const std::size_t colours = row_offsets_.empty() ? 0 : row_offsets_.size() - 1;
  SolveRow* rows = rows_.data();
  Velocity* vel = grains_.vel.data();
  const double* inv_m = grains_.inv_mass.data();
  const double* inv_i = grains_.inv_inertia.data();
  const Velocity* wall_vel = wall_vel_.data();
  for (std::size_t c = 0; c < colours; ++c) {
    const long begin = long(row_offsets_[c]), end = long(row_offsets_[c + 1]);
#pragma omp for schedule(static)
    for (long n = begin; n < end; ++n) {
      SolveRow& r = rows[n];
      const Body bi{&vel[r.i], inv_m[r.i], inv_i[r.i]};
      if (r.wall) {
        Velocity wv = wall_vel[r.j];  // immovable: inverse mass 0
        largest = std::max(largest, visit(r, bi, Body{&wv, 0.0, 0.0}));
      } else {
        largest = std::max(largest, visit(r, bi, Body{&vel[r.j], inv_m[r.j], inv_i[r.j]}));
      }
    }
  }
  return largest;
}

// Copies this step's active contacts into rows_, in the colour order of
// for_each_contact_in_order.
void World::gather_rows() {
  const std::size_t colours = colouring_.colours();
  row_offsets_.assign(colours + 1, 0);
  wall_vel_.resize(walls_.size());
  for (std::size_t w = 0; w < walls_.size(); ++w) wall_vel_[w] = {walls_[w].velocity.x, walls_[w].velocity.y, 0.0};
  // Sized for every candidate once (no reallocation while filling), trimmed to the active ones.
  rows_.resize(pairs_.size() + wall_contacts_.size());
  SolveRow* out = rows_.data();
  std::size_t m = 0;
  auto add = [&](const ContactSet& set, std::uint32_t k, std::uint8_t wall) {
    const ContactRow& c = set.row[k];
    if (!c.active) return;
    const ContactLaw& law = laws_.at(c.law);
    out[m++] = SolveRow{c.nx, c.ny, c.arm_i, c.arm_j, c.spring_n, c.spring_t, c.dash_n, c.dash_t, c.gain_n,
                        c.gain_t, c.w_n, c.w_t, law.eta_n, law.eta_s, law.mu, set.first[k], set.second[k], k,
                        wall, c.sliding};
  };
  for (std::size_t c = 0; c < colours; ++c) {
    for (std::uint32_t n = colouring_.pair_offsets[c]; n < colouring_.pair_offsets[c + 1]; ++n)
      add(pairs_, colouring_.pair_order[n], 0);
    for (std::uint32_t n = colouring_.wall_offsets[c]; n < colouring_.wall_offsets[c + 1]; ++n)
      add(wall_contacts_, colouring_.wall_order[n], 1);
    row_offsets_[c + 1] = std::uint32_t(m);
  }
  rows_.resize(m);
}

// Returns the sweeps' dashpot forces and slider states to the contact sets.
void World::scatter_rows() {
  parallel_for(rows_.size(), [&](std::size_t n) {
    const SolveRow& r = rows_[n];
    ContactRow& c = (r.wall ? wall_contacts_ : pairs_).row[r.k];
    c.dash_n = r.dash_n;
    c.dash_t = r.dash_t;
    c.sliding = r.sliding;
  });
}

World::World(Grains grains, Walls walls, ContactLawTable laws, WorldSettings settings)
    : grains_(std::move(grains)),
      walls_(std::move(walls)),
      laws_(std::move(laws)),
      settings_(settings),
      neighbors_(settings.neighbor) {}

void World::step() {
  if (force_rebuild_ || neighbors_.stale(grains_, walls_)) {
    neighbors_.rebuild(grains_, walls_, pairs_, wall_contacts_, colouring_);
    force_rebuild_ = false;
  }
  contact_geometry();
  gather_rows();
  apply_springs_and_gravity();
  if (settings_.integrator.scheme == Scheme::implicit_dashpots) {
    solve_dashpots_implicit();
    scatter_rows();
  } else {
    apply_dashpots_explicit();
  }
  finish_contacts();
  drift();
}

void World::contact_geometry() {
  const double dt = settings_.dt;
  const bool warm = settings_.integrator.warm_start && settings_.integrator.scheme == Scheme::implicit_dashpots;
  // An opened contact's tangential spring energy is lost with it: booked, not forgotten.
  auto close = [&](ContactSet& set, std::size_t k, EnergySums& e) {
    ContactRow& r = set.row[k];
    if (r.active) {
      const double ks = laws_.at(r.law).ks;
      e.ledger.lost_at_opening += 0.5 * ks * set.xi[k] * set.xi[k];
    }
    r = ContactRow{};
    set.xi[k] = 0.0;
    set.fn[k] = set.ft[k] = 0.0;
  };

  const EnergySums pair_sums = blocked_reduce<EnergySums>(pairs_.size(), [&](EnergySums& e, std::size_t k) {
    const std::uint32_t i = pairs_.first[k], j = pairs_.second[k];
    const double dx = grains_.pos[j].x - grains_.pos[i].x, dy = grains_.pos[j].y - grains_.pos[i].y;
    const double d = std::sqrt(dx * dx + dy * dy);
    const double ri = grains_.radius[i], rj = grains_.radius[j];
    const double delta = ri + rj - d;
    if (delta <= 0.0) {
      close(pairs_, k, e);
      return;
    }
    ContactRow& r = pairs_.row[k];
    r.law = static_cast<std::uint32_t>(laws_.index(grains_.material[i], grains_.material[j]));
    const ContactLaw& law = laws_.at(r.law);
    const double nx = d > 0.0 ? dx / d : 1.0, ny = d > 0.0 ? dy / d : 0.0;
    const double arm_i = ri - 0.5 * delta, arm_j = rj - 0.5 * delta;
    const double w_n = grains_.inv_mass[i] + grains_.inv_mass[j];
    const double w_t = w_n + arm_i * arm_i * grains_.inv_inertia[i] + arm_j * arm_j * grains_.inv_inertia[j];
    set_row(r, law, nx, ny, delta, arm_i, arm_j, w_n, w_t, pairs_.xi[k], dt);
    if (!warm || !r.active) r.dash_n = r.dash_t = 0.0;
    r.active = 1;
  });

  // Wall contacts, grain by grain (the list is sorted by grain).
  EnergySums wall_sums;
  wall_at_end_.assign(wall_contacts_.size(), 0);
  for (std::size_t k = 0; k < wall_contacts_.size(); ++k) {
    const std::uint32_t i = wall_contacts_.first[k];
    const Wall& wall = walls_[wall_contacts_.second[k]];
    const Vec2 p{grains_.pos[i].x, grains_.pos[i].y};
    const SegmentPoint q = closest_on_segment(p, wall.a, wall.b);
    const double d = std::sqrt(q.distance2);
    const double ri = grains_.radius[i];
    const double delta = ri - d;
    if (delta <= 0.0) {
      close(wall_contacts_, k, wall_sums);
      continue;
    }
    ContactRow& r = wall_contacts_.row[k];
    r.law = static_cast<std::uint32_t>(laws_.index(grains_.material[i], wall.material));
    const ContactLaw& law = laws_.at(r.law);
    double nx = 0.0, ny = 0.0;
    if (d > 0.0) {
      nx = (q.point.x - p.x) / d;
      ny = (q.point.y - p.y) / d;
    } else {  // centre on the wall: push along the wall's normal
      const Vec2 ab = wall.b - wall.a;
      nx = ab.y / length(ab);
      ny = -ab.x / length(ab);
    }
    const double arm = ri - 0.5 * delta;
    const double w_n = grains_.inv_mass[i];
    const double w_t = w_n + arm * arm * grains_.inv_inertia[i];
    set_row(r, law, nx, ny, delta, arm, 0.0, w_n, w_t, wall_contacts_.xi[k], dt);
    if (!warm || !r.active) r.dash_n = r.dash_t = 0.0;
    r.active = 1;
    wall_at_end_[k] = q.at_end;
  }
  wall_sums.ledger.lost_at_opening += drop_duplicate_wall_ends();
  ledger_ += pair_sums.ledger;
  ledger_ += wall_sums.ledger;
}

// Where segments meet (a box corner, a lip on a wall, two boxes' walls in line), a grain near the
// joint would touch a rounded end as well as the neighbouring segment and feel the wall twice.
// An end contact counts only if no other wall the grain touches already covers that point.
double World::drop_duplicate_wall_ends() {
  double lost = 0.0;
  const std::size_t m = wall_contacts_.size();
  std::size_t begin = 0;
  while (begin < m) {
    std::size_t end = begin + 1;
    while (end < m && wall_contacts_.first[end] == wall_contacts_.first[begin]) ++end;
    if (end - begin > 1) {
      const std::uint32_t i = wall_contacts_.first[begin];
      const Vec2 p{grains_.pos[i].x, grains_.pos[i].y};
      const double tol = 1e-6 * grains_.radius[i];
      for (std::size_t a = begin; a < end; ++a) {
        if (!wall_contacts_.row[a].active || !wall_at_end_[a]) continue;
        const Vec2 qa = closest_on_segment(p, walls_[wall_contacts_.second[a]].a, walls_[wall_contacts_.second[a]].b).point;
        for (std::size_t b = begin; b < end; ++b) {
          if (b == a || !wall_contacts_.row[b].active) continue;
          const Wall& wb = walls_[wall_contacts_.second[b]];
          const bool covered = wall_at_end_[b]
                                   ? (b < a && length(closest_on_segment(p, wb.a, wb.b).point - qa) < tol)
                                   : closest_on_segment(qa, wb.a, wb.b).distance2 < tol * tol;
          if (covered) {
            lost += 0.5 * laws_.at(wall_contacts_.row[a].law).ks * wall_contacts_.xi[a] * wall_contacts_.xi[a];
            wall_contacts_.row[a] = ContactRow{};
            wall_contacts_.xi[a] = 0.0;
            break;
          }
        }
      }
    }
    begin = end;
  }
  return lost;
}

void World::apply_springs_and_gravity() {
  const double dt = settings_.dt;
  const Vec2 g = settings_.gravity;
  vel_old_.resize(grains_.size());
  parallel_for(grains_.size(), [&](std::size_t i) {
    vel_old_[i] = grains_.vel[i];
    grains_.vel[i].vx += dt * g.x;
    grains_.vel[i].vy += dt * g.y;
  });
  const bool threaded = rows_.size() >= kRowsParallel && omp_get_max_threads() > 1;
#pragma omp parallel if (threaded)
  visit_rows(
      [&](SolveRow& r, Body bi, Body bj) {
        apply_impulse(r, bi, bj, dt, r.spring_n + r.dash_n, r.spring_t + r.dash_t);
        return 0.0;
      });
}

void World::solve_dashpots_implicit() {
  const double dt = settings_.dt;
  const IntegratorSettings& s = settings_.integrator;
  int sweep = 0;
  double residual = 0.0;
  const bool threaded = rows_.size() >= kRowsParallel && omp_get_max_threads() > 1;
  // Each thread's largest change of a sweep, double-buffered by the sweep's parity so that a
  // thread may start the next sweep while another still reads this one's.
  std::vector<double> largest(2 * std::size_t(omp_get_max_threads()), 0.0);
#pragma omp parallel if (threaded)
  {
    const auto t = std::size_t(omp_get_thread_num()), team = std::size_t(omp_get_num_threads());
    for (int n = 0; n < s.max_sweeps; ++n) {
      double* slot = largest.data() + std::size_t(n & 1) * team;
      slot[t] = visit_rows([&](SolveRow& r, Body bi, Body bj) { return solve_contact(r, r, bi, bj, dt); });
#pragma omp barrier
      double res = 0.0;
      for (std::size_t k = 0; k < team; ++k) res = std::max(res, slot[k]);
      if (t == 0) {
        sweep = n + 1;
        residual = res;
      }
      if (res <= s.tolerance) break;  // every thread sees the same res and stops together
    }
  }
  stats_.sweeps += std::uint64_t(sweep);
  stats_.last_sweeps = sweep;
  stats_.max_sweeps_used = std::max(stats_.max_sweeps_used, sweep);
  stats_.last_residual = residual;
  if (residual > s.tolerance) ++stats_.unconverged_steps;
}

void World::apply_dashpots_explicit() {
  const double dt = settings_.dt;
  for_each_contact_in_order([&](ContactRow& r, Body bi, Body bj) {
    // v_n of both sides: the grains' saved velocities, or the wall's own.
    const std::size_t i = static_cast<std::size_t>(bi.v - grains_.vel.data());
    const Velocity& vi = vel_old_[i];
    const Velocity& vj = bj.inv_m == 0.0 ? *bj.v : vel_old_[static_cast<std::size_t>(bj.v - grains_.vel.data())];
    explicit_dashpots(r, laws_.at(r.law), relative(r, vi, vj));
    apply_impulse(r, bi, bj, dt, r.dash_n, r.dash_t);
    return 0.0;
  });
}

void World::finish_contacts() {
  const double dt = settings_.dt;
  // Per contact: the recorded forces, the new tangential stretch and the step's energy terms,
  // with velocities averaged over the step so that dKE = dt F.v_mean holds exactly.
  auto finish = [&](ContactSet& set, std::size_t k, const Velocity& i_new, const Velocity& i_old,
                    const Velocity& j_new, const Velocity& j_old, EnergyLedger& e) {
    ContactRow& r = set.row[k];
    if (!r.active) return;
    const ContactLaw& law = laws_.at(r.law);
    const Relative u_new = relative(r, i_new, j_new), u_old = relative(r, i_old, j_old);
    const double approach = 0.5 * (u_new.approach + u_old.approach);
    const double slide = 0.5 * (u_new.slide + u_old.slide);
    const double fn = r.spring_n + r.dash_n, ft = r.spring_t + r.dash_t;
    set.fn[k] = fn;
    set.ft[k] = ft;
    e.dissipated_normal += dt * r.dash_n * approach;
    const double xi_old = set.xi[k];
    double xi = xi_old + dt * u_new.slide;
    if (r.sliding) {
      // The slider rule: the stretch is reset so that spring plus dashpot equal the cap. While
      // the slider holds, it sets the force, so the step's tangential loss is all its own. (The
      // rule can also store energy in the reset spring when the dashpot alone exceeds the cap;
      // the budget shows that as negative slip rather than hiding it.)
      xi = law.ks > 0.0 ? -(ft + law.eta_s * u_new.slide) / law.ks + dt * u_new.slide : 0.0;
      e.dissipated_slip += -dt * ft * slide - 0.5 * law.ks * (xi * xi - xi_old * xi_old);
    } else {
      e.dissipated_tangential += -dt * r.dash_t * slide;
    }
    set.xi[k] = xi;
  };

  const EnergyLedger pair_energy = blocked_reduce<EnergyLedger>(pairs_.size(), [&](EnergyLedger& e, std::size_t k) {
    const std::uint32_t i = pairs_.first[k], j = pairs_.second[k];
    finish(pairs_, k, grains_.vel[i], vel_old_[i], grains_.vel[j], vel_old_[j], e);
  });
  ledger_ += pair_energy;

  EnergyLedger wall_energy;
  for (Wall& w : walls_) {
    w.force = {};
    w.torque = 0.0;
  }
  for (std::size_t k = 0; k < wall_contacts_.size(); ++k) {
    if (!wall_contacts_.row[k].active) continue;
    const std::uint32_t i = wall_contacts_.first[k];
    Wall& wall = walls_[wall_contacts_.second[k]];
    const Velocity vw{wall.velocity.x, wall.velocity.y, 0.0};
    finish(wall_contacts_, k, grains_.vel[i], vel_old_[i], vw, vw, wall_energy);
    const Vec2 f = wall_contact_force(k);  // on the grain
    wall_energy.wall_work += dt * dot(f, wall.velocity);
    wall.force = wall.force - f;
    wall.torque += cross(wall_contact_point(k) - wall.a, Vec2{-f.x, -f.y});
  }
  ledger_ += wall_energy;
}

void World::drift() {
  const double dt = settings_.dt;
  parallel_for(grains_.size(), [&](std::size_t i) {
    grains_.pos[i].x += dt * grains_.vel[i].vx;
    grains_.pos[i].y += dt * grains_.vel[i].vy;
    grains_.angle[i] += dt * grains_.vel[i].w;
  });
  for (Wall& w : walls_) {
    const Vec2 step = dt * w.velocity;
    w.a = w.a + step;
    w.b = w.b + step;
    w.displacement = w.displacement + step;
  }
  time_ += dt;
  ++step_count_;
  ++stats_.steps;
}

double World::kinetic_energy() const {
  struct Sum {
    double e = 0.0;
    Sum& operator+=(const Sum& o) { e += o.e; return *this; }
  };
  return blocked_reduce<Sum>(grains_.size(), [&](Sum& s, std::size_t i) {
    const Velocity& v = grains_.vel[i];
    s.e += 0.5 * (v.vx * v.vx + v.vy * v.vy) / grains_.inv_mass[i] + 0.5 * v.w * v.w / grains_.inv_inertia[i];
  }).e;
}

double World::elastic_energy() const {
  struct Sum {
    double e = 0.0;
    Sum& operator+=(const Sum& o) { e += o.e; return *this; }
  };
  const double pairs = blocked_reduce<Sum>(pairs_.size(), [&](Sum& s, std::size_t k) {
    const std::uint32_t i = pairs_.first[k], j = pairs_.second[k];
    const ContactLaw& law = laws_.get(grains_.material[i], grains_.material[j]);
    const double dx = grains_.pos[j].x - grains_.pos[i].x, dy = grains_.pos[j].y - grains_.pos[i].y;
    const double delta = grains_.radius[i] + grains_.radius[j] - std::sqrt(dx * dx + dy * dy);
    if (delta > 0.0) s.e += 0.5 * law.kn * delta * delta;
    if (pairs_.row[k].active) s.e += 0.5 * law.ks * pairs_.xi[k] * pairs_.xi[k];
  }).e;
  double walls = 0.0;
  for (std::size_t k = 0; k < wall_contacts_.size(); ++k) {
    const std::uint32_t i = wall_contacts_.first[k];
    const Wall& w = walls_[wall_contacts_.second[k]];
    const ContactLaw& law = laws_.get(grains_.material[i], w.material);
    if (!wall_contacts_.row[k].active) continue;  // a wall contact counts only once, as the step found it
    const double d = std::sqrt(closest_on_segment({grains_.pos[i].x, grains_.pos[i].y}, w.a, w.b).distance2);
    const double delta = grains_.radius[i] - d;
    if (delta > 0.0) walls += 0.5 * law.kn * delta * delta;
    walls += 0.5 * law.ks * wall_contacts_.xi[k] * wall_contacts_.xi[k];
  }
  return pairs + walls;
}

double World::potential_energy() const {
  struct Sum {
    double e = 0.0;
    Sum& operator+=(const Sum& o) { e += o.e; return *this; }
  };
  const Vec2 g = settings_.gravity;
  return blocked_reduce<Sum>(grains_.size(), [&](Sum& s, std::size_t i) {
    s.e -= (g.x * grains_.pos[i].x + g.y * grains_.pos[i].y) / grains_.inv_mass[i];
  }).e;
}

Vec2 World::pair_point(std::size_t k) const {
  const ContactRow& r = pairs_.row[k];
  const Position& p = grains_.pos[pairs_.first[k]];
  return {p.x + r.arm_i * r.nx, p.y + r.arm_i * r.ny};
}

Vec2 World::wall_contact_point(std::size_t k) const {
  const ContactRow& r = wall_contacts_.row[k];
  const Position& p = grains_.pos[wall_contacts_.first[k]];
  return {p.x + r.arm_i * r.nx, p.y + r.arm_i * r.ny};
}

namespace {
Vec2 force_on_first(const ContactSet& set, std::size_t k) {
  const ContactRow& r = set.row[k];
  if (!r.active) return {};
  const double fn = set.fn[k], ft = set.ft[k];
  return {-fn * r.nx - ft * r.ny, -fn * r.ny + ft * r.nx};
}
}  // namespace

Vec2 World::pair_force(std::size_t k) const { return force_on_first(pairs_, k); }
Vec2 World::wall_contact_force(std::size_t k) const { return force_on_first(wall_contacts_, k); }

}  // namespace shearbox
