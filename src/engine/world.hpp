#pragma once
// The engine: disks among segment walls under gravity, advanced one step at a time. It knows
// nothing of shear boxes; drivers (scenarios) set wall velocities between steps and read the
// state, contacts, wall forces and energy ledger.
//
// One step, dt (docs/integrator.md says why):
//   1. contact geometry at x_n; springs (normal kn*delta, tangential -ks*xi) and gravity are
//      explicit: v* = v_n + dt M^-1 (F_spring + F_gravity);
//   2. the dashpots are implicit, (M + dt C) v_{n+1} = M v*, solved by projected Gauss-Seidel
//      over the contacts with accumulated dashpot forces; each visit is an exact two-body solve
//      whose impulse is equal and opposite, and is projected on Fn >= 0 and |Ft| <= mu*Fn;
//   3. x_{n+1} = x_n + dt v_{n+1}; xi_{n+1} = xi + dt u_t(v_{n+1}).
#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>

#include "engine/contact_law.hpp"
#include "engine/contacts.hpp"
#include "engine/energy.hpp"
#include "engine/kernel_set.hpp"
#include "engine/grains.hpp"
#include "engine/neighbor.hpp"
#include "engine/pair_kernels.hpp"
#include "engine/parallel.hpp"
#include "engine/rebuild_tuner.hpp"
#include "engine/sweep_order.hpp"
#include "engine/thread_tuner.hpp"
#include "engine/walls.hpp"

namespace shearbox {

enum class Scheme {
  implicit_dashpots,  // default: stable at Table 1 and dt = 1e-4 s
  explicit_euler,     // symplectic Euler with the dashpots at v_n (what LAMMPS-like codes do)
};

enum class SweepOrderChoice { chosen, tiles, whole };

struct IntegratorSettings {
  Scheme scheme = Scheme::implicit_dashpots;
  int max_sweeps = 50;       // Gauss-Seidel sweeps per step at most
  double tolerance = 1e-6;   // m/s: stop when no sweep changes a contact's velocity by more
  bool warm_start = true;    // start each step from the last step's dashpot forces
  bool extrapolate_warm_start = true;  // ... extrapolated from the last two steps' where they
                                       // change smoothly (grain pairs; fewer sweeps to the same
                                       // tolerance: docs/integrator.md)
  bool skip_unchanged = true;  // leave out of a sweep each block of eight grain pairs whose grains'
                               // velocities have changed by less than the tolerance since its
                               // last visit (docs/integrator.md; false: every pair, every sweep)
  // Where each region has two tiles of grains or more: sweep each tile again while it changes,
  // before the next (tiles), whole sweeps (whole), or each step the order that visited the pairs
  // fewer times lately (chosen: SweepOrder; docs/integrator.md).
  SweepOrderChoice sweep_order = SweepOrderChoice::chosen;
  bool vector_kernel = true; // visit eight pairs at a time where the processor has AVX-512, four
                             // where it has AVX2 (the same bits as the scalar loop; off only to
                             // compare the two)
  VectorIsa widest_kernels = VectorIsa::avx512;  // narrower only to compare the vector kernels
};

// `s` on the kernels of `isa` (scalar: the scalar loops), where the processor has them.
inline IntegratorSettings with_kernels(IntegratorSettings s, VectorIsa isa) {
  s.vector_kernel = isa != VectorIsa::scalar;
  s.widest_kernels = isa;
  return s;
}

struct WorldSettings {
  double dt = 1e-4;                 // s
  Vec2 gravity{0.0, -9.81};         // m/s^2
  IntegratorSettings integrator;
  NeighborSettings neighbor;
  // With two threads or more available: choose one thread or two, list by list, from the
  // processor time the steps get (ThreadTuner: on a machine whose other core is busy, one thread
  // is faster), and for the rebuilds of lists stepped on two, from the rebuilds' own times
  // (RebuildTuner); the same bits either way. Off: always two.
  bool adapt_threads = true;
};

struct SolverStats {
  std::uint64_t steps = 0;
  std::uint64_t sweeps = 0;         // total over all steps
  int last_sweeps = 0;
  int max_sweeps_used = 0;
  std::uint64_t unconverged_steps = 0;  // steps that hit max_sweeps
  double last_residual = 0.0;       // m/s, the largest velocity change of the last sweep
};

class World {
 public:
  World(Grains grains, Walls walls, ContactLawTable laws, WorldSettings settings);

  // One step. With complete = false the step leaves the pairs' finishing pass (their new
  // stretches and energy terms) to the next step's contact pass (the explicit pass, or the
  // implicit scheme's spring pass), which does it in the same visit of each pair, to the same
  // bits; until then ledger(), elastic_energy() and the stretches lag this step. Positions,
  // velocities, forces and the walls' loads never lag.
  void step(bool complete = true);
  // `steps` steps, each one's finish folded into the next; complete after the last.
  void run(std::uint64_t steps);
  // `steps` steps k = 0 .. steps - 1, as step(complete(k)) each followed by after(k), the same to
  // the bit; after() may read the world, set the walls' velocities for the next step (a servo), and
  // throw (the run stops there and the exception comes out here). On two threads the steps between
  // two neighbour rebuilds share one parallel region: complete() and after() run on the calling
  // thread while the other waits at a spinning barrier, instead of a fork and a join a step (two
  // futex wakes, 3 us on this project's VMs).
  void run(std::uint64_t steps, const std::function<bool(std::uint64_t)>& complete,
           const std::function<void(std::uint64_t)>& after);
  // The same, with each_thread(thread, team) called after each step and before after(k): in a
  // team by both threads at once (thread 0 and 1, team true), else once (0, false). It may only
  // read the world and must not throw. It is for sums that each thread takes over its own part
  // (region_grains(thread), region_walls(thread), group_pairs(thread), and on joining_thread()
  // group 2), whose data its core holds after the step; two threads meeting inside it use their
  // own barrier.
  void run(std::uint64_t steps, const std::function<bool(std::uint64_t)>& complete,
           const std::function<void(std::uint64_t)>& after,
           const std::function<void(int thread, bool team)>& each_thread);
  // Does the pending finish, if a step left one; then everything is up to date.
  void complete_step();
  bool step_complete() const { return !pairs_pending_; }

  double time() const { return time_; }
  // True when the last step left every grain's position, velocity and spin and every wall's load
  // finite (checked as the step wrote them, at no extra pass; engine/guards.hpp checks any state).
  bool last_step_finite() const { return last_step_finite_; }
  std::uint64_t step_count() const { return step_count_; }
  double dt() const { return settings_.dt; }
  const WorldSettings& settings() const { return settings_; }
  // Between steps only; the scheme's choices take effect from the next step (a pending finish is
  // done first, by the scheme that left it).
  void set_integrator(const IntegratorSettings& s) {
    complete_step();
    settings_.integrator = s;
  }

  // Hands out the grains to change: the next step checks the neighbour list against every
  // grain's position instead of trusting the moves its own drift measured.
  Grains& grains() {
    moves_measured_ = false;
    return grains_;
  }
  const Grains& grains() const { return grains_; }
  Walls& walls() { return walls_; }
  const Walls& walls() const { return walls_; }
  const ContactLawTable& laws() const { return laws_; }
  const ContactSet& pairs() const { return pairs_; }
  const ContactSet& wall_contacts() const { return wall_contacts_; }
  const EnergyLedger& ledger() const { return ledger_; }
  const SolverStats& solver_stats() const { return stats_; }
  const NeighborList& neighbor_list() const { return neighbors_; }
  const Colouring& colouring() const { return colouring_; }
  // Wall-clock seconds this World (this copy, in this process) has spent rebuilding the lists:
  // where a fast bed's time goes besides the steps (docs/performance.md). Not saved in checkpoints.
  double rebuild_seconds() const { return rebuild_seconds_; }
  // Wall-clock seconds run() has spent in its callbacks on thread 0 (`after` and `each_thread`:
  // a scenario's probes, guards, recordings and checkpoints), the other thread waiting meanwhile.
  // Not saved in checkpoints.
  double callback_seconds() const { return callback_seconds_; }

  // State energies, J/m: kinetic (translation + spin), gravitational (relative to y = 0) and
  // elastic (springs at the current positions; a stretch not yet released by an opened contact
  // still counts until the next step books it as lost).
  double kinetic_energy() const;
  double potential_energy() const;
  double elastic_energy() const;

  // Contact point of candidate k (pairs or wall contacts), m.
  Vec2 pair_point(std::size_t k) const;
  Vec2 wall_contact_point(std::size_t k) const;
  // Total contact force on the first grain of candidate k, N/m (zero when not in contact).
  Vec2 pair_force(std::size_t k) const;
  Vec2 wall_contact_force(std::size_t k) const;

  // How a step shares its work (Colouring), for passes over the state that want each thread to
  // read the data its core already holds: the grains of region 0 or 1 (index ranges) and their
  // wall contacts, the pairs of group 0 or 1 (within a region) or 2 (joining them), and whether
  // steps run on two threads (then thread r works on region r, and joining_thread() on the
  // joining pairs).
  std::pair<std::size_t, std::size_t> region_grains(int region) const;
  std::pair<std::size_t, std::size_t> region_walls(int region) const;
  std::pair<std::size_t, std::size_t> group_pairs(int group) const;
  bool threaded() const;
  // The thread that worked on the joining pairs last in the step just taken: thread 0 logs them in
  // a folded explicit step (apply_forces_explicit), thread 1 sweeps or finishes them otherwise.
  int joining_thread() const { return joining_thread_; }
  // Who picks one thread or two at each rebuild when settings().adapt_threads (a ThreadTuner
  // unless set): given whether the list that ended ran on two, its steps and seconds, whether the
  // next runs on two. Tests set their own to switch on chosen lists.
  using ThreadChoice = std::function<bool(bool two, std::uint64_t steps, double seconds)>;
  void choose_threads_with(ThreadChoice choose) { choose_threads_ = std::move(choose); }

  // Forces the solver is about to act with come from the current lists (candidates, and each
  // pair's contact law from its grains' materials); call after changing grains or walls by hand
  // (e.g. after placing them, or giving a grain another material) so that the lists are rebuilt.
  void invalidate_neighbors() { force_rebuild_ = true; }

 private:
  friend struct WorldStateAccess;  // checkpoints: engine/world_state.hpp

  // step() in its parts: the rebuild when one is due, the bookkeeping before and after the passes.
  bool rebuild_due() const;
  void rebuild_lists();
  bool team_possible() const;
  void choose_threads();
  void begin_step(bool complete);
  void step_passes(bool team);
  void end_step();
  void start_step(int region);
  void refresh_wall_views();
  void zero_sums(int region);
  void wall_geometry(int region);
  void line_up_wall_regions();
  double drop_duplicate_wall_ends(std::size_t begin, std::size_t end);
  void apply_springs(bool team, bool log_joining);
  void extrapolate_dashpots(int group);
  void solve_dashpots_implicit(bool team);
  void apply_forces_explicit(bool team, bool log_joining);
  void add_logged_impulses(int region);
  void finish_contact(ContactSet& s, std::size_t k, const Velocity& i_new, const Velocity& i_old,
                      const Velocity& j_new, const Velocity& j_old, EnergyLedger& e);
  EnergyLedger finish_pairs(int group);
  void finish_walls(int region);
  void drift(int region);
  template <class PairRun, class WallVisit>
  double in_colour_order(PairRun&& pair_run, WallVisit&& wall_visit, bool team);
  template <class GroupVisit>
  double groups_in_order(GroupVisit&& group_visit, bool team);
  template <class PairRun, class WallVisit>
  double in_group_order(PairRun&& pair_run, WallVisit&& wall_visit, std::size_t group);
  template <class PairRun, class WallVisit>
  double in_colours(PairRun&& pair_run, WallVisit&& wall_visit, std::uint32_t from, std::uint32_t to, std::size_t group);
  template <class PairRunWith, class WallVisit>
  void in_region_order_joining_logged(const PairView& view, PairRunWith&& pair_run_with, WallVisit&& wall_visit);
  // The thread that visits the joining pairs in the step's contact pass (and keeps their sums).
  int contact_pass_joining_thread() const { return log_joining_ ? 0 : joining_thread_; }
  void prefetch_joining_grains(int region) const;
  // The widest kernels this processor runs, unless the settings ask for narrower (the same bits),
  // and their instruction set, which the neighbour search uses too.
  const KernelSet& kernels() const;
  VectorIsa kernel_isa() const;

  Grains grains_;
  Walls walls_;
  ContactLawTable laws_;
  WorldSettings settings_;
  NeighborList neighbors_;
  ContactSet pairs_;
  ContactSet wall_contacts_;
  Colouring colouring_;
  LineAlignedVector<std::uint8_t> wall_at_end_;  // this step: the wall contact is at a rounded end
  // The walls as the step's passes read them, apart from walls_, whose loads thread 0 writes at
  // every step: a region's thread reading walls_ would take those lines from the other core each
  // step. begin_step() rewrites a wall's view only where a value changed (a moving wall's ends).
  struct WallView {
    Vec2 a, b;          // end points, m
    Velocity velocity;  // as a body of zero inverse mass
    std::uint32_t material = 0;
  };
  LineAlignedVector<WallView> wall_views_;
  // This step's energy terms: pairs of regions 0 and 1, joining pairs, wall contacts of regions 0
  // and 1, each on a line of its own and zeroed by the thread that adds to it; and the loads each
  // region's wall contacts put on the walls (summed after the step).
  std::array<OnItsOwnLine<EnergyLedger>, 5> step_sums_;
  // A step whose pairs' finish is pending: its terms wait in pending_sums_ (the walls' at once, the
  // pairs' from the next step's contact pass, the explicit pass or the implicit spring pass, which
  // sums them group by group in fused_sums_).
  bool finish_pairs_now_ = true;
  int joining_thread_ = 1;
  // In a team, thread 0 logs the joining pairs' impulses in the step's contact pass (the explicit
  // pass when its finish is folded, the implicit spring pass always) while thread 1 works on its
  // region: no barrier (in_region_order_joining_logged).
  bool log_joining_ = false;
  bool pairs_pending_ = false;
  std::array<EnergyLedger, 5> pending_sums_;
  std::array<FinishSums, Colouring::kGroups> fused_sums_;
  struct WallLoad {
    Vec2 force;
    double torque = 0.0;
  };
  std::array<LineAlignedVector<WallLoad>, 2> wall_loads_;  // each region's on lines of its own
  // The sweeps' largest changes, by thread (each on its own line: both write at every sweep) and parity.
  std::array<OnItsOwnLine<std::array<double, 2>>, 2> sweep_largest_{};
  // The joining pairs' impulses of a contact pass on two threads (log_joining_), logged by thread 0
  // (ImpulseLog: i's changes, then j's), and the signals of a threaded step (team_step_ numbers
  // them): region 1's step has started, the log is written.
  std::array<std::vector<double>, 6> joining_log_;
  PassSignal region1_started_, joining_logged_;
  PairBarrier team_barrier_;  // the barriers of a threaded step
  std::uint64_t team_step_ = 0;
  // One thread or two (settings_.adapt_threads): the choice for the current list, and when, at
  // what processor time and at which step the list began stepping.
  ThreadTuner tuner_;
  RebuildTuner rebuild_tuner_;  // and for the rebuilds of lists stepped on two threads
  SweepOrder sweep_order_;      // whole sweeps or tile by tile (IntegratorSettings::sweep_order)
  OnItsOwnLine<std::uint64_t> tile_repeats_[2];  // each region's pairs visited again in a tile this step
  ThreadChoice choose_threads_;
  bool two_threads_ = true;
  bool list_timed_ = false;
  std::chrono::steady_clock::time_point list_started_{};
  double list_cpu_started_ = 0.0;  // the program's processor time then, s
  std::uint64_t list_first_step_ = 0;
  double rebuild_seconds_ = 0.0;
  double callback_seconds_ = 0.0;
  Velocities vel_old_;  // v_n, for energy bookkeeping over the step
  // The implicit scheme's v_(n-1) while step n-1's finish is pending: its spring pass finishes
  // each pair first, which needs the starting velocities of the step it finishes (the explicit
  // pass keeps each pair's instead). Swapped with vel_old_, never copied.
  Velocities vel_before_;
  // The extrapolated warm start (IntegratorSettings::extrapolate_warm_start): each pair's dashpot
  // forces as the step before the last left them, kept by the spring pass of step
  // dash_before_step_ (kNoStep when none has kept them on this list: a rebuild gives them back).
  // Usable only by the step right after.
  static constexpr std::uint64_t kNoStep = ~std::uint64_t(0);
  LineAlignedVector<float> dash_before_n_, dash_before_t_;  // a guess's memory: single precision will do
  // IntegratorSettings::skip_unchanged: each pair's sum of its grains' Velocity::moved after its
  // last visit in this step's sweeps (PairView::seen), sized in begin_step.
  LineAlignedVector<double> pair_seen_;
  std::uint64_t dash_before_step_ = kNoStep;
  bool keep_dash_before_ = false;  // this step's spring pass keeps them (set by begin_step)
  bool extrapolate_now_ = false;   // ... and extrapolates from them first
  EnergyLedger ledger_;
  SolverStats stats_;
  double time_ = 0.0;
  std::uint64_t step_count_ = 0;
  bool force_rebuild_ = true;
  // What each region's drift found: whether it wrote only finite values, and its grains' largest
  // squared move from the neighbour list's reference positions (measured as it moves them, so
  // that no thread reads the other's grains to decide on a rebuild; valid while moves_measured_).
  std::array<OnItsOwnLine<DriftResult>, 2> region_drift_{};
  bool moves_measured_ = false;
  bool last_step_finite_ = true;
};

// Defined here, inline: the measurements call them for every contact at every step (the shear-box
// probes' pass over the pairs took 9.4 % of the paper run's samples with a call a contact, 7.4 %
// inlined).
namespace contact_detail {
inline Vec2 point_of(const ContactSet& s, const Grains& g, std::size_t k) {
  const Position& p = g.pos[s.first[k]];
  return {p.x + s.arm_i[k] * s.nx[k], p.y + s.arm_i[k] * s.ny[k]};
}
inline Vec2 force_on_first(const ContactSet& s, std::size_t k) {
  if (!s.active[k]) return {};
  const double fn = s.fn(k), ft = s.ft(k), nx = s.nx[k], ny = s.ny[k];
  return {-fn * nx - ft * ny, -fn * ny + ft * nx};
}
}  // namespace contact_detail
inline Vec2 World::pair_point(std::size_t k) const { return contact_detail::point_of(pairs_, grains_, k); }
inline Vec2 World::wall_contact_point(std::size_t k) const { return contact_detail::point_of(wall_contacts_, grains_, k); }
inline Vec2 World::pair_force(std::size_t k) const { return contact_detail::force_on_first(pairs_, k); }
inline Vec2 World::wall_contact_force(std::size_t k) const { return contact_detail::force_on_first(wall_contacts_, k); }

}  // namespace shearbox
