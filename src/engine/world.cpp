#include "engine/world.hpp"

#include <emmintrin.h>
#include <xmmintrin.h>
#include <omp.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <ctime>
#include <exception>

#include "engine/contact_solve.hpp"
#include "engine/geometry.hpp"
#include "engine/kernel_set.hpp"
#include "engine/pair_prefetch.hpp"
#include "engine/parallel.hpp"

namespace shearbox {
namespace {

// Below this many candidate pairs the contact passes run on one thread: a pass costs the team
// two barriers (docs/performance.md).
constexpr std::size_t kPairsParallel = 2000;

inline bool is_finite(double x) { return x - x == 0.0; }

ContactFrame frame_of(const ContactSet& s, std::size_t k) { return {s.nx[k], s.ny[k], s.arm_i[k], s.arm_j[k]}; }
// A wall contact's springs; its inverse effective masses as wall_geometry() found them.
ContactSprings wall_springs_of(const ContactSet& s, std::size_t k, const InverseMass& q) {
  const double w_n = q.mass, w_t = w_n + s.arm_i[k] * s.arm_i[k] * q.inertia;
  return {s.spring_n[k], s.spring_t[k], s.gain_n[k], s.gain_t[k], w_n, w_t};
}
DashpotForces dashpots_of(ContactSet& s, std::size_t k) { return {s.dash_n[k], s.dash_t[k], s.sliding[k]}; }
Body grain_body(Grains& g, std::uint32_t i) { return {&g.vel[i], g.inverse[i].mass, g.inverse[i].inertia}; }

// Fills the geometry and springs of contact k, found at overlap `delta` along unit normal n.
inline void set_contact(ContactSet& s, std::size_t k, const ContactLaw& law, double nx, double ny, double delta,
                        double arm_i, double arm_j) {
  s.nx[k] = nx, s.ny[k] = ny, s.arm_i[k] = arm_i, s.arm_j[k] = arm_j;
  s.spring_n[k] = law.kn * delta, s.spring_t[k] = -law.ks * s.xi[k];
  s.active[k] = 1;
}

// Candidate k is not touching this step. Its tangential stretch stays until finish_contact()
// books the spring energy it held as lost and forgets it.
inline void set_apart(ContactSet& s, std::size_t k) {
  s.active[k] = 0;
  s.sliding[k] = 0;
  s.dash_n[k] = s.dash_t[k] = 0.0;
}

}  // namespace

World::World(Grains grains, Walls walls, ContactLawTable laws, WorldSettings settings)
    : grains_(std::move(grains)),
      walls_(std::move(walls)),
      laws_(std::move(laws)),
      settings_(settings),
      neighbors_(settings.neighbor) {}

bool World::team_possible() const { return pairs_.size() >= kPairsParallel && omp_get_max_threads() > 1; }
bool World::threaded() const { return team_possible() && (two_threads_ || !settings_.adapt_threads); }

VectorIsa World::kernel_isa() const {
  const IntegratorSettings& s = settings_.integrator;
  return s.vector_kernel ? std::min(widest_vector_isa(), s.widest_kernels) : VectorIsa::scalar;
}

const KernelSet& World::kernels() const { return kernel_set(kernel_isa()); }

// The grains of region r (Colouring): those below the split, or from it on.
std::pair<std::size_t, std::size_t> World::region_grains(int r) const {
  const std::size_t split = colouring_.split;
  return r == 0 ? std::pair{std::size_t{0}, split} : std::pair{split, grains_.size()};
}
// The wall contacts of region r (the list is sorted by grain).
std::pair<std::size_t, std::size_t> World::region_walls(int r) const {
  const auto split = std::size_t(std::lower_bound(wall_contacts_.first.begin(), wall_contacts_.first.end(),
                                                  colouring_.split) - wall_contacts_.first.begin());
  return r == 0 ? std::pair{std::size_t{0}, split} : std::pair{split, wall_contacts_.size()};
}
// The pairs of group g: regions 0 and 1, then those joining them.
std::pair<std::size_t, std::size_t> World::group_pairs(int g) const {
  if (colouring_.pair_offsets.empty()) return {0, 0};
  return {colouring_.pair_offsets[colouring_.group_begin[g]], colouring_.pair_offsets[colouring_.group_begin[g + 1]]};
}

// The velocities of the joining pairs' grains in region `region`, every line asked for at once.
// Forced inline for the reason prefetch.hpp gives: as a call, GCC dropped it.
__attribute__((always_inline)) inline void World::prefetch_joining_grains(int region) const {
  const auto [begin, end] = group_pairs(2);
  const std::uint32_t* grain = (region == 0 ? pairs_.first : pairs_.second).data();
  const Velocity* v = grains_.vel.data();
  for (std::size_t k = begin; k < end; ++k) {
    const Velocity& g = v[grain[k]];
    _mm_prefetch(reinterpret_cast<const char*>(&g.vx), _MM_HINT_T0);
    _mm_prefetch(reinterpret_cast<const char*>(&g.w), _MM_HINT_T0);  // a record may end on the next line
  }
}

// Visits every candidate in the fixed colour order (Colouring): group by group, and within a
// colour its pairs (handed to pair_run(begin, end, group)) then its wall contacts (one by one to
// wall_visit(k)). In a team, threads 0 and 1 take the two regions at once (they share no grain)
// and, after a barrier, thread 1 the group joining them; the caller puts a barrier after. Alone,
// one thread runs it all. Either way the result is the same to the bit. Returns the largest value
// this thread's visits returned.
// Thread 1, not thread 0, because the joining pairs then write region 1's boundary grains and the
// start of the joining group's part of each array from the core that writes the rest of them
// at every sweep: in.shear2d implicit took 5.68 to 5.83 s against 5.87 to 5.91 s with thread 0
// (alternated; region 1's passes 9.8 to 10.1 against 9.9 to 10.0 billion ticks, the joining
// pairs' 0.59 against 0.68), the paper run 9.23 and 9.35 s against 9.44 and 9.85 s
// (docs/performance.md, item 51).
template <class PairRun, class WallVisit>
double World::in_colour_order(PairRun&& pair_run, WallVisit&& wall_visit, bool team) {
  return groups_in_order([&](std::size_t g) { return in_group_order(pair_run, wall_visit, g); }, team);
}

// in_colour_order() with each group visited by group_visit(g).
template <class GroupVisit>
double World::groups_in_order(GroupVisit&& group_visit, bool team) {
  double largest = 0.0;
  if (!team) {
    for (std::size_t g = 0; g < Colouring::kGroups; ++g) largest = std::max(largest, group_visit(g));
    return largest;
  }
  const int t = omp_get_thread_num();
  // Region 0's grains that the joining pairs share were written last by the other thread (in
  // the last sweep's joining group, and now in this one's): asked for at once.
  if (t == 0) prefetch_joining_grains(0);
  if (t < 2) largest = group_visit(std::size_t(t));
  team_barrier_.wait(t);
  if (t == joining_thread_) {  // 1 here
    prefetch_joining_grains(0);
    largest = std::max(largest, group_visit(2));
  }
  return largest;
}

// One group of in_colour_order().
template <class PairRun, class WallVisit>
double World::in_group_order(PairRun&& pair_run, WallVisit&& wall_visit, std::size_t group) {
  return in_colours(pair_run, wall_visit, colouring_.group_begin[group], colouring_.group_begin[group + 1], group);
}

// The colours [from, to) of `group`, in order.
template <class PairRun, class WallVisit>
double World::in_colours(PairRun&& pair_run, WallVisit&& wall_visit, std::uint32_t from, std::uint32_t to,
                         std::size_t group) {
  double largest = 0.0;
  for (std::uint32_t c = from; c < to; ++c) {
    largest = std::max(largest, pair_run(colouring_.pair_offsets[c], colouring_.pair_offsets[c + 1], group));
    for (std::uint32_t m = colouring_.wall_offsets[c]; m < colouring_.wall_offsets[c + 1]; ++m)
      largest = std::max(largest, wall_visit(colouring_.wall_order[m]));
  }
  return largest;
}

// A contact pass of a team with the joining pairs' impulses logged (log_joining_): thread 0 visits
// the joining group first, once region 1's step has started, into joining_log_; then each thread
// visits its region and adds the logged impulses of its own grains, in the joining pairs' order.
// Each grain gets the same additions in the same order as when the joining group is visited after
// both regions (in_colour_order): the same bits, without the barrier.
template <class PairRunWith, class WallVisit>
void World::in_region_order_joining_logged(const PairView& view, PairRunWith&& pair_run_with, WallVisit&& wall_visit) {
  const int t = omp_get_thread_num();
  if (t == 0) {
    const auto [begin, end] = group_pairs(2);
    for (std::vector<double>& part : joining_log_) part.resize(end - begin);
    const ImpulseLog log{joining_log_[0].data(), joining_log_[1].data(), joining_log_[2].data(),
                         joining_log_[3].data(), joining_log_[4].data(), joining_log_[5].data(), begin};
    PairView logged = view;
    logged.log = &log;
    region1_started_.wait(team_step_);  // its starting velocities are written
    // The joining group has pairs only: a wall contact is its grain's, in the grain's region.
    in_group_order([&](std::size_t b, std::size_t e, std::size_t group) { return pair_run_with(logged, b, e, group); },
                   wall_visit, 2);
    joining_logged_.post(team_step_);
  }
  auto pair_run = [&](std::size_t b, std::size_t e, std::size_t group) { return pair_run_with(view, b, e, group); };
  if (t < 2) in_group_order(pair_run, wall_visit, std::size_t(t));
  if (t == 1) joining_logged_.wait(team_step_);
  if (t < 2) add_logged_impulses(t);
}

// One step (see world.hpp). With two threads or more and a bed large enough to pay for it, the
// whole step is one parallel region in which threads 0 and 1 own the two regions of grains, their
// pairs and their wall contacts through every pass, so that a region's data stay in its core's
// cache; the pairs joining the regions are logged by thread 0 in the contact pass and fall to
// thread 1 between barriers in the sweeps (run() keeps one region over many steps). Every sum is
// taken region by region and added in a fixed order: the result does not depend on the number of
// threads.
void World::step(bool complete) {
  if (rebuild_due()) rebuild_lists();
  begin_step(complete);
  if (threaded()) {
#pragma omp parallel num_threads(2)
    step_passes(omp_get_num_threads() > 1);
  } else {
    step_passes(false);
  }
  end_step();
}

bool World::rebuild_due() const {
  const double move2 = std::max(region_drift_[0].value.move2, region_drift_[1].value.move2);
  return force_rebuild_ || neighbors_.outlived(step_count_) ||
         (moves_measured_ ? neighbors_.stale_after(grains_.size(), move2, walls_) : neighbors_.stale(grains_, walls_));
}

namespace {
bool same_bits(double x, double y) { return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y); }
bool same_bits(Vec2 p, Vec2 q) { return same_bits(p.x, q.x) && same_bits(p.y, q.y); }

// The processor time of the whole program, all threads, s.
double processor_seconds() { return double(std::clock()) / double(CLOCKS_PER_SEC); }

// While the steps run on one thread (choose_threads()), so does the rebuild (and while
// RebuildTuner finds one thread faster): its parallel loops would wait for the other core just as
// the steps' meetings do (in.shear2d under a build: 47 s with the steps alone and the rebuilds on
// two threads, 21 s with everything on one).
class OneThreadWhile {
 public:
  explicit OneThreadWhile(bool alone) : threads_(omp_get_max_threads()), alone_(alone && threads_ > 1) {
    if (alone_) omp_set_num_threads(1);
  }
  ~OneThreadWhile() {
    if (alone_) omp_set_num_threads(threads_);
  }
  OneThreadWhile(const OneThreadWhile&) = delete;
  OneThreadWhile& operator=(const OneThreadWhile&) = delete;

 private:
  int threads_;
  bool alone_;
};
}  // namespace

void World::rebuild_lists() {
  const auto started = std::chrono::steady_clock::now();
  choose_threads();
  // With the steps on two threads, the rebuild runs on the count RebuildTuner finds faster.
  const bool tuned = settings_.adapt_threads && two_threads_ && omp_get_max_threads() > 1;
  const bool rebuild_on_two = !settings_.adapt_threads || (two_threads_ && rebuild_tuner_.two());
  const OneThreadWhile alone(!rebuild_on_two);
  complete_step();  // the pending finish needs the list it was computed on
  // The kept dashpot forces belong to the old list, and the last step's velocities are not
  // needed until a step is pending again (on a big list, never): given back before the
  // rebuild's own peak.
  LineAlignedVector<float>().swap(dash_before_n_);
  LineAlignedVector<float>().swap(dash_before_t_);
  Velocities().swap(vel_before_);
  LineAlignedVector<double>().swap(pair_seen_);
  dash_before_step_ = kNoStep;
  const bool reordered =
      neighbors_.rebuild(grains_, walls_, pairs_, wall_contacts_, colouring_, step_count_, !force_rebuild_, kernel_isa());
  line_up_wall_regions();
  // A pair's law depends only on its grains' materials: found once a list, not every step.
  parallel_for(pairs_.size(), [&](std::size_t k) {
    pairs_.law[k] = std::uint32_t(laws_.index(grains_.material[pairs_.first[k]], grains_.material[pairs_.second[k]]));
  }, kRebuildForkPairs);
  force_rebuild_ = false;
  list_started_ = std::chrono::steady_clock::now();
  const double seconds = std::chrono::duration<double>(list_started_ - started).count();
  rebuild_seconds_ += seconds;
  // A rebuild that reorders the grains (one in NeighborSettings::sort_every) does more work: left
  // out of the comparison.
  if (tuned && !reordered) rebuild_tuner_.took(rebuild_on_two, pairs_.size() + wall_contacts_.size(), seconds);
  list_cpu_started_ = processor_seconds();
  list_first_step_ = step_count_;
  list_timed_ = true;
}

// The two regions' wall contacts on cache lines apart. The two threads write them at every step,
// and a line that held some of each would pass between the cores at each write: in the converged
// peer that made the wall contacts' geometry three times as costly on two threads as on one
// (docs/performance.md, item 44). Unused slots fill the line where region 0's end. The list stays
// sorted by grain (the slots take region 0's last grain), and the slots are in no colour.
void World::line_up_wall_regions() {
  ContactSet& s = wall_contacts_;
  const std::size_t at = region_walls(1).first;
  const std::size_t slots = (kCacheLine - at % kCacheLine) % kCacheLine;  // a line holds 64 flags
  if (at == 0 || at == s.size() || slots == 0) return;
  const auto where = std::ptrdiff_t(at);
  s.for_each_array([&](auto& v) { v.insert(v.begin() + where, slots, {}); });
  std::fill_n(s.first.begin() + where, slots, colouring_.split - 1);
  std::fill_n(s.second.begin() + where, slots, kUnusedSlot);
  for (std::uint32_t& k : colouring_.wall_order)
    if (k >= at) k += std::uint32_t(slots);
}

// The list that ends was stepped on the threads two_threads_ chose since list_started_ (the
// rebuild's own time, the same on either, is left out).
void World::choose_threads() {
  if (!settings_.adapt_threads || !list_timed_ || !team_possible()) return;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - list_started_).count();
  const double cpu = processor_seconds() - list_cpu_started_;
  const std::uint64_t steps = step_count_ - list_first_step_;
  two_threads_ = choose_threads_ ? choose_threads_(two_threads_, steps, seconds)
                                 : tuner_.next(two_threads_, steps, seconds, cpu);
}

void World::begin_step(bool complete) {
  const bool implicit = settings_.integrator.scheme == Scheme::implicit_dashpots;
  if (pairs_pending_ && implicit) vel_old_.swap(vel_before_);
  vel_old_.resize(grains_.size());
  refresh_wall_views();
  // The implicit scheme folds its finish into the next step only on a list that the caches hold
  // (kPrefetchPairs): on a bigger one its sweeps are most of the step and the fold gained nothing
  // measurable, while the velocities it keeps (vel_before_) raised the peak by 24 bytes a grain.
  finish_pairs_now_ = complete || (implicit && pairs_.size() >= kPrefetchPairs);
  // Thread 0 logs the joining pairs of the implicit spring pass and of a folded explicit step
  // (in_region_order_joining_logged); wherever they need a barrier, thread 1 visits them
  // (in_colour_order).
  joining_thread_ = !implicit && !finish_pairs_now_ ? 0 : 1;
  log_joining_ = implicit || !finish_pairs_now_;
  wall_at_end_.resize(wall_contacts_.size());  // wall_geometry() sets it for each touching contact, the only ones read
  if (threaded()) ++team_step_;
  const IntegratorSettings& integ = settings_.integrator;
  keep_dash_before_ = implicit && integ.warm_start && integ.extrapolate_warm_start;
  extrapolate_now_ = keep_dash_before_ && dash_before_step_ != kNoStep && dash_before_step_ + 1 == step_count_;
  if (keep_dash_before_) {
    dash_before_n_.resize(pairs_.size());
    dash_before_t_.resize(pairs_.size());
    dash_before_step_ = step_count_;
  }
  if (implicit && integ.skip_unchanged) pair_seen_.resize(pairs_.size());
}

// Each wall's view written only where it differs, so that an unchanged view stays in the caches
// of both cores.
void World::refresh_wall_views() {
  wall_views_.resize(walls_.size());
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const Wall& wall = walls_[w];
    WallView& view = wall_views_[w];
    if (!same_bits(view.a, wall.a)) view.a = wall.a;
    if (!same_bits(view.b, wall.b)) view.b = wall.b;
    if (!same_bits(Vec2{view.velocity.vx, view.velocity.vy}, wall.velocity))
      view.velocity = {wall.velocity.x, wall.velocity.y, 0.0};
    if (view.material != wall.material) view.material = wall.material;
  }
}

void World::end_step() {
  if (pairs_pending_) {  // the last step's terms, completed by this step's contact pass
    for (std::size_t g = 0; g < Colouring::kGroups; ++g) pending_sums_[g] = fused_sums_[g].total();
    for (const EnergyLedger& part : pending_sums_) ledger_ += part;
    pairs_pending_ = false;
  }
  if (finish_pairs_now_) {
    for (const OnItsOwnLine<EnergyLedger>& part : step_sums_) ledger_ += part.value;
  } else {
    for (std::size_t p = 0; p < step_sums_.size(); ++p)  // the walls' terms; the pairs' come with the next step
      pending_sums_[p] = step_sums_[p].value;
    pairs_pending_ = true;
  }
  bool finite = region_drift_[0].value.finite && region_drift_[1].value.finite;
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    walls_[w].force = wall_loads_[0][w].force + wall_loads_[1][w].force;
    walls_[w].torque = wall_loads_[0][w].torque + wall_loads_[1][w].torque;
    finite = finite && is_finite(walls_[w].force.x) && is_finite(walls_[w].force.y);
  }
  last_step_finite_ = finite;
  for (Wall& w : walls_) {
    const Vec2 step = settings_.dt * w.velocity;
    w.a = w.a + step;
    w.b = w.b + step;
    w.displacement = w.displacement + step;
  }
  moves_measured_ = true;
  time_ += settings_.dt;
  ++step_count_;
  ++stats_.steps;
}

void World::run(std::uint64_t steps) {
  run(steps, [steps](std::uint64_t k) { return k + 1 == steps; }, [](std::uint64_t) {});
}

// The steps of step(), with one parallel region from one neighbour rebuild to the next (a rebuild
// runs outside it, with its own parallel loops). In the region, after each step's passes thread 0
// ends the step, runs after(), and begins the next step while thread 1 waits; then both go on, or
// leave when a rebuild is due, the steps are done, or after() threw.
void World::run(std::uint64_t steps, const std::function<bool(std::uint64_t)>& complete,
                const std::function<void(std::uint64_t)>& after) {
  run(steps, complete, after, {});
}

// With each_thread: after thread 0 has ended the step, both threads of the team call it (thread 1
// as soon as the passes are done: end_step() writes nothing it may read), and meet again before
// thread 0 runs after().
void World::run(std::uint64_t steps, const std::function<bool(std::uint64_t)>& complete,
                const std::function<void(std::uint64_t)>& after,
                const std::function<void(int thread, bool team)>& each_thread) {
  std::uint64_t k = 0;
  std::exception_ptr error;
  while (k < steps && !error) {
    if (rebuild_due()) rebuild_lists();
    begin_step(complete(k));
    if (!threaded()) {
      step_passes(false);
      end_step();
      const auto callbacks = std::chrono::steady_clock::now();
      if (each_thread) each_thread(0, false);
      after(k++);
      callback_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - callbacks).count();
      continue;
    }
    bool leave = false;
#pragma omp parallel num_threads(2)
    {
      const bool team = omp_get_num_threads() > 1;
      const int t = omp_get_thread_num();
      while (!leave) {
        step_passes(team);
        if (team) team_barrier_.wait(t);  // both regions' results are in
        if (t == 0) {
          try {
            end_step();
          } catch (...) {
            error = std::current_exception();
          }
        }
        // Thread 0 times the callbacks (callback_seconds_); thread 1 reads no clock.
        const auto callbacks = t == 0 ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point{};
        if (each_thread) {
          // Called even after an error: the other thread may already be inside it, waiting.
          if (t < 2) each_thread(t, team);
          if (team) team_barrier_.wait(t);  // both threads' parts are in
        }
        if (t == 0) {
          try {
            if (!error) {
              after(k++);
              callback_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - callbacks).count();
              leave = k == steps || rebuild_due() || !threaded();
              if (!leave) begin_step(complete(k));
            }
          } catch (...) {
            error = std::current_exception();
          }
          if (error) leave = true;
        }
        if (team) team_barrier_.wait(t);  // the next step is begun, or the run leaves the region
      }
    }
  }
  if (error) std::rethrow_exception(error);
}

// The pairs' finish of a step that left it to the next, as a pass of its own: the velocities are
// still that step's end velocities.
void World::complete_step() {
  if (!pairs_pending_) return;
  // The two regions' groups share no pair, and each group's sums are its own: the same bits on
  // one thread or two. Before a rebuild this pass is the other thread's only work.
  run_both(pairs_.size() >= kRebuildForkPairs, [&] { pending_sums_[0] = finish_pairs(0); },
           [&] { pending_sums_[1] = finish_pairs(1); });
  pending_sums_[2] = finish_pairs(2);
  for (const EnergyLedger& part : pending_sums_) ledger_ += part;
  pairs_pending_ = false;
}

void World::step_passes(bool team) {
  const int t = team ? omp_get_thread_num() : 0;
  auto barrier = [&] {
    if (team) team_barrier_.wait(t);
  };
  // f(r) for both regions: region t on thread t in a team, one after the other alone.
  auto each_region = [&](auto&& f) {
    if (!team) {
      f(0), f(1);
    } else if (t < 2) {
      f(t);
    }
  };
  // The contact pass's joining pairs need only the step's start: in a team, thread 0 logs their
  // impulses while thread 1 works on its region, and each thread adds those of its own grains, with
  // no barrier (in_region_order_joining_logged); each region's sweeps then start as soon as its own
  // thread is done. When the explicit pairs' finish is due this step, it needs every grain's end
  // velocity: the joining pairs then go between barriers, as in the implicit sweeps.
  const bool implicit = settings_.integrator.scheme == Scheme::implicit_dashpots;
  const bool log_joining = team && log_joining_;
  // A region's springs need only its own gravity and wall contacts: no barrier before them (the
  // joining pairs wait for region 1's start, or for both regions, inside the contact pass).
  each_region([&](int r) {
    zero_sums(r);
    start_step(r);
    if (log_joining && r == 1) region1_started_.post(team_step_);
    wall_geometry(r);
  });
  if (implicit) {
    apply_springs(team, log_joining);
    if (!log_joining) barrier();
    solve_dashpots_implicit(team);
  } else {
    apply_forces_explicit(team, log_joining);
    if (!log_joining) barrier();
  }
  // Finishing reads velocities and the region's own positions; drift writes positions: each
  // thread drifts its region as soon as it has finished it.
  each_region([&](int r) {
    if (finish_pairs_now_) step_sums_[std::size_t(r)].value = finish_pairs(r);
    finish_walls(r);
    if (r == joining_thread_ && finish_pairs_now_) step_sums_[2].value = finish_pairs(2);
    drift(r);
  });
}

// The step's sums that region r's thread adds to (its groups' and its wall contacts'; the
// threads that visit the joining group also its sums), zeroed by that thread: zeroed by thread 0
// for both, a line would pass to the other core and back at every step.
void World::zero_sums(int region) {
  const auto r = std::size_t(region);
  step_sums_[r].value = {};
  step_sums_[3 + r].value = {};
  fused_sums_[r] = {};
  if (region == joining_thread_) step_sums_[2].value = {};
  if (region == contact_pass_joining_thread()) fused_sums_[2] = {};
}

// v_n is kept for the energy bookkeeping; gravity acts first.
void World::start_step(int region) {
  const double dt = settings_.dt;
  const Vec2 g = settings_.gravity;
  const auto [begin, end] = region_grains(region);
  kernels().start_grains(grains_.vel.data(), vel_old_.data(), begin, end, dt, g);
}

// The wall contacts of a region, grain by grain (a joint of two walls is decided over all the
// walls a grain touches).
void World::wall_geometry(int region) {
  const double dt = settings_.dt;
  ContactSet& s = wall_contacts_;
  const bool implicit = settings_.integrator.scheme == Scheme::implicit_dashpots;
  const auto [begin, end] = region_walls(region);
  for (std::size_t k = begin; k < end; ++k) {
    if (s.second[k] == kUnusedSlot) continue;
    const std::uint32_t i = s.first[k];
    const WallView& wall = wall_views_[s.second[k]];
    s.law[k] = static_cast<std::uint32_t>(laws_.index(grains_.material[i], wall.material));
    const Vec2 p{grains_.pos[i].x, grains_.pos[i].y};
    const SegmentPoint q = closest_on_segment(p, wall.a, wall.b);
    const double d = std::sqrt(q.distance2);
    const double ri = grains_.radius[i];
    const double delta = ri - d;
    if (delta <= 0.0) {
      set_apart(s, k);
      continue;
    }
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
    const ContactLaw& law = laws_.at(s.law[k]);
    set_contact(s, k, law, nx, ny, delta, arm, 0.0);
    if (implicit) {  // the sweeps' response to the dashpots, which the explicit scheme never asks for
      const double w_n = grains_.inverse[i].mass;
      const double w_t = w_n + arm * arm * grains_.inverse[i].inertia;
      const ImplicitGains gains = implicit_gains(law, w_n, w_t, dt);
      s.gain_n[k] = gains.gain_n, s.gain_t[k] = gains.gain_t;
    }
    if (!settings_.integrator.warm_start || !implicit) s.dash_n[k] = s.dash_t[k] = 0.0;
    wall_at_end_[k] = q.at_end;
  }
  step_sums_[3 + std::size_t(region)].value.lost_at_opening += drop_duplicate_wall_ends(begin, end);
}

// Where segments meet (a box corner, a lip on a wall, two boxes' walls in line), a grain near the
// joint would touch a rounded end as well as the neighbouring segment and feel the wall twice.
// An end contact counts only if no other wall the grain touches already covers that point.
double World::drop_duplicate_wall_ends(std::size_t from, std::size_t m) {
  double lost = 0.0;
  ContactSet& s = wall_contacts_;
  std::size_t begin = from;
  while (begin < m) {
    std::size_t end = begin + 1;
    while (end < m && s.first[end] == s.first[begin]) ++end;
    if (end - begin > 1) {
      const std::uint32_t i = s.first[begin];
      const Vec2 p{grains_.pos[i].x, grains_.pos[i].y};
      const double tol = 1e-6 * grains_.radius[i];
      for (std::size_t a = begin; a < end; ++a) {
        if (!s.active[a] || !wall_at_end_[a]) continue;
        const Vec2 qa = closest_on_segment(p, wall_views_[s.second[a]].a, wall_views_[s.second[a]].b).point;
        for (std::size_t b = begin; b < end; ++b) {
          if (b == a || !s.active[b]) continue;
          const WallView& wb = wall_views_[s.second[b]];
          const bool covered = wall_at_end_[b]
                                   ? (b < a && length(closest_on_segment(p, wb.a, wb.b).point - qa) < tol)
                                   : closest_on_segment(qa, wb.a, wb.b).distance2 < tol * tol;
          if (covered) {
            lost += opening_loss(laws_.at(s.law[a]), s.xi[a]);
            s.clear(a);
            break;
          }
        }
      }
    }
    begin = end;
  }
  return lost;
}

// The implicit scheme's first pass: pair geometry at x_n, computed here colour by colour, and the
// explicit springs (with the warm-started dashpot forces) of every contact: v* = v_n + dt M^-1 (F_spring + F_gravity).
// When the last step left its pairs' finish pending, each pair is finished first in the same
// visit (its end velocities are this step's v_n, its starting ones vel_before_), into that
// step's sums, group by group, and its dashpot forces kept for the warm start there.
// With log_joining (a team, step_passes()), thread 0 logs the joining pairs' impulses
// (in_region_order_joining_logged), and each region's sweeps start without waiting for the other.
void World::apply_springs(bool team, bool log_joining) {
  const bool fused = pairs_pending_;
  if (keep_dash_before_ && !fused) {  // each thread its own groups, before its spring pass visits them
    const int t = team ? omp_get_thread_num() : 0;
    if (!team || t == 0) extrapolate_dashpots(0);
    if (!team || t == 1) extrapolate_dashpots(1);
    if (!team || t == contact_pass_joining_thread()) extrapolate_dashpots(2);
  }
  const double dt = settings_.dt;
  Grains& g = grains_;
  PairView view = PairView::of(pairs_, grains_, laws_, dt, settings_.integrator.warm_start, vel_old_.data());
  if (fused) {
    view.vel_before = vel_before_.data();
    if (keep_dash_before_) {
      view.before_n = dash_before_n_.data(), view.before_t = dash_before_t_.data();
      view.extrapolate = extrapolate_now_;
    }
  }
  const KernelSet& kernels = this->kernels();
  auto pair_run_with = [&](const PairView& v, std::size_t begin, std::size_t end, std::size_t group) {
    if (fused) {
      kernels.spring_pairs_fused(v, begin, end, fused_sums_[group]);
    } else {
      kernels.spring_pairs(v, begin, end);
    }
    return 0.0;
  };
  ContactSet& w = wall_contacts_;
  auto wall_visit = [&](std::uint32_t k) {
    if (!w.active[k]) return 0.0;
    const std::uint32_t i = w.first[k];
    Velocity wall_velocity = wall_views_[w.second[k]].velocity;  // immovable: inverse mass 0
    apply_impulse(frame_of(w, k), grain_body(g, i), Body{&wall_velocity, 0.0, 0.0}, dt, w.spring_n[k] + w.dash_n[k],
                  w.spring_t[k] + w.dash_t[k]);
    return 0.0;
  };
  if (log_joining) {
    in_region_order_joining_logged(view, pair_run_with, wall_visit);
    return;
  }
  auto pair_run = [&](std::size_t begin, std::size_t end, std::size_t group) {
    return pair_run_with(view, begin, end, group);
  };
  in_colour_order(pair_run, wall_visit, team);
}

// The warm start of group g's pairs extrapolated from the last two steps: d + (d - d_before)
// where the last step changed d by less than half of it, d elsewhere. In a bed that moves
// steadily the dashpot forces change little from one step to the next, and mostly as they did in
// the step before, so the sweeps start nearer their solution; where a force jumped (an impact, a
// contact opening or closing, a slider taking hold) the jump does not go on, and extrapolating it
// costs sweeps (docs/integrator.md). Only the starting guess moves: the sweeps still run to the
// same tolerance and project onto the same limits. Keeps d for the next step.
void World::extrapolate_dashpots(int group) {
  const auto [begin, end] = group_pairs(group);
  double* dash_n = pairs_.dash_n.data();
  double* dash_t = pairs_.dash_t.data();
  float* before_n = dash_before_n_.data();
  float* before_t = dash_before_t_.data();
  std::size_t k = begin;
  if (extrapolate_now_) {
    // Without branches, two pairs at a time (SSE2, which every x86-64 processor has): the choice
    // differs from pair to pair, and as a branch its mispredictions cost more than the rest of
    // the loop (4 % of the paper run). The same bits as the scalar loop below.
    const __m128d sign = _mm_set1_pd(-0.0), half = _mm_set1_pd(0.5);
    auto guess = [&](__m128d d, __m128d before) {
      const __m128d change = _mm_sub_pd(d, before);
      const __m128d smooth = _mm_cmplt_pd(_mm_andnot_pd(sign, change), _mm_mul_pd(half, _mm_andnot_pd(sign, d)));
      return _mm_or_pd(_mm_and_pd(smooth, _mm_add_pd(d, change)), _mm_andnot_pd(smooth, d));
    };
    auto load2 = [](const float* f) {
      return _mm_cvtps_pd(_mm_castsi128_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(f))));
    };
    auto store2 = [](float* f, __m128d d) {
      _mm_storel_epi64(reinterpret_cast<__m128i*>(f), _mm_castps_si128(_mm_cvtpd_ps(d)));
    };
    for (; k + 2 <= end; k += 2) {
      const __m128d n = _mm_loadu_pd(dash_n + k), t = _mm_loadu_pd(dash_t + k);
      _mm_storeu_pd(dash_n + k, guess(n, load2(before_n + k)));
      _mm_storeu_pd(dash_t + k, guess(t, load2(before_t + k)));
      store2(before_n + k, n);
      store2(before_t + k, t);
    }
  }
  for (; k < end; ++k) {
    const double n = dash_n[k], t = dash_t[k];
    if (extrapolate_now_) {
      dash_n[k] = extrapolated_guess(n, before_n[k]);
      dash_t[k] = extrapolated_guess(t, before_t[k]);
    }
    before_n[k] = float(n);
    before_t[k] = float(t);
  }
}

// The sweeps; ends with every thread past the last one.
void World::solve_dashpots_implicit(bool team) {
  const double dt = settings_.dt;
  const IntegratorSettings& set = settings_.integrator;
  // With skip_unchanged, every sweep but the first leaves out the blocks of pairs whose grains
  // changed by less than the tolerance since the block's visit (PairView::seen): such a visit
  // would change its pairs' velocities by less than the tolerance, the sweeps' own criterion.
  // The wall contacts are few: always visited, their changes recorded for the pairs' tests.
  const bool record = set.skip_unchanged;
  PairView first_view = PairView::of(pairs_, grains_, laws_, dt, set.warm_start);
  if (record) first_view.seen = pair_seen_.data();
  PairView later_view = first_view;
  if (record) later_view.skip_below = set.tolerance;
  const KernelSet& kernels = this->kernels();
  int sweep = 0;
  auto pair_run = [&](std::size_t begin, std::size_t end, std::size_t) {
    return kernels.sweep_pairs(sweep == 0 ? first_view : later_view, begin, end);
  };
  auto pair_run_again = [&](std::size_t begin, std::size_t end, std::size_t) {
    return kernels.sweep_pairs(later_view, begin, end);
  };
  Grains& g = grains_;
  ContactSet& w = wall_contacts_;
  auto wall_visit = [&](std::uint32_t k) {
    if (!w.active[k]) return 0.0;
    const std::uint32_t i = w.first[k];
    Velocity wall_velocity = wall_views_[w.second[k]].velocity;
    Velocity& v = g.vel[i];
    const Velocity before = v;
    const double change = solve_contact(frame_of(w, k), wall_springs_of(w, k, g.inverse[i]), laws_.at(w.law[k]),
                                        dashpots_of(w, k), grain_body(g, i), Body{&wall_velocity, 0.0, 0.0}, dt);
    if (record) v.moved += (std::abs(v.vx - before.vx) + std::abs(v.vy - before.vy)) + g.radius[i] * std::abs(v.w - before.w);
    return change;
  };
  // IntegratorSettings::sweep_order: a region's tiles one at a time, each swept again while its
  // visit changed a velocity by more than the tolerance (at most max_sweeps times), while its
  // grains and pairs are in cache; the sweep's largest change is that of each tile's first visit.
  // A sweep whose tiles all changed by no more than the tolerance visited each once, so the
  // sweeps stop where they would without it. Each tile's visits depend only on its region's data:
  // one thread or two, the same bits. Only where each region has two tiles or more: a region of
  // one swept to its own solution before the pairs joining the regions cost more time than it
  // saved (docs/integrator.md). By default SweepOrder picks whole sweeps or tiles step by step.
  const bool tiles_possible = set.sweep_order != SweepOrderChoice::whole &&
                              colouring_.tile_starts[0].size() > 2 && colouring_.tile_starts[1].size() > 2;
  const bool choose = tiles_possible && set.sweep_order == SweepOrderChoice::chosen;
  const bool by_tile = tiles_possible && (!choose || sweep_order_.tiles());
  if (!team || omp_get_thread_num() == 0) tile_repeats_[0].value = 0;
  if (!team || omp_get_thread_num() == 1) tile_repeats_[1].value = 0;
  auto group_by_tiles = [&](std::size_t group) {
    if (group >= 2) return in_group_order(pair_run, wall_visit, group);  // the joining pairs: once a sweep
    const std::vector<std::uint32_t>& starts = colouring_.tile_starts[group];
    double largest = 0.0;
    for (std::size_t b = 0; b + 1 < starts.size(); ++b) {
      double change = in_colours(pair_run, wall_visit, starts[b], starts[b + 1], group);
      largest = std::max(largest, change);
      for (int again = 1; again < set.max_sweeps && change > set.tolerance; ++again) {
        change = in_colours(pair_run_again, wall_visit, starts[b], starts[b + 1], group);
        tile_repeats_[group].value += colouring_.pair_offsets[starts[b + 1]] - colouring_.pair_offsets[starts[b]];
      }
    }
    return largest;
  };
  auto one_sweep = [&](bool in_team) {
    return by_tile ? groups_in_order(group_by_tiles, in_team) : in_colour_order(pair_run, wall_visit, in_team);
  };
  double residual = 0.0;
  if (!team) {
    while (sweep < set.max_sweeps) {
      residual = one_sweep(false);
      ++sweep;
      if (residual <= set.tolerance) break;
    }
  } else {
    // Each thread's largest change of a sweep, double-buffered by the sweep's parity so that a
    // thread may start the next sweep while the other still reads this one's.
    const auto t = std::size_t(omp_get_thread_num());
    // The joining pairs' arrays, which thread 0 wrote in the spring pass (log_joining_), asked
    // for at once: they come while this thread sweeps its region.
    if (log_joining_ && int(t) == joining_thread_) {
      const auto [begin, end] = group_pairs(2);
      prefetch_sweep_run(first_view, begin, end);
    }
    while (sweep < set.max_sweeps) {
      const auto parity = std::size_t(sweep & 1);
      const double mine = one_sweep(true);
      if (t < 2) sweep_largest_[t].value[parity] = mine;
      team_barrier_.wait(int(t));
      const double res = std::max(sweep_largest_[0].value[parity], sweep_largest_[1].value[parity]);
      ++sweep;
      residual = res;
      if (res <= set.tolerance) break;  // both threads see the same res and stop together
    }
  }
  if (team && omp_get_thread_num() != 0) return;
  stats_.sweeps += std::uint64_t(sweep);
  stats_.last_sweeps = sweep;
  stats_.max_sweeps_used = std::max(stats_.max_sweeps_used, sweep);
  stats_.last_residual = residual;
  if (residual > set.tolerance) ++stats_.unconverged_steps;
  if (choose) {  // the regions' pairs: all but the few joining them
    const double region_pairs = double(group_pairs(0).second - group_pairs(0).first + group_pairs(1).second -
                                       group_pairs(1).first);
    const double repeats = double(tile_repeats_[0].value + tile_repeats_[1].value);
    sweep_order_.took(by_tile, sweep, region_pairs > 0.0 ? repeats / region_pairs : 0.0);
  }
}

// The explicit scheme in one pass: each contact's geometry and springs at x_n and its dashpots at
// v_n (the velocities of the step's start), applied as one impulse. When the last step left its
// pairs' finish pending, each pair is finished first in the same visit (its end velocities are
// this step's v_n), into that step's sums, group by group.
// With log_joining (a team, step_passes()), thread 0 logs the joining pairs' impulses
// (in_region_order_joining_logged).
void World::apply_forces_explicit(bool team, bool log_joining) {
  const double dt = settings_.dt;
  Grains& g = grains_;
  const PairView view = PairView::of(pairs_, grains_, laws_, dt, false, vel_old_.data());
  const KernelSet& kernels = this->kernels();
  const bool fused = pairs_pending_;
  auto pair_run_with = [&](const PairView& v, std::size_t begin, std::size_t end, std::size_t group) {
    if (fused) {
      kernels.explicit_pairs_fused(v, begin, end, fused_sums_[group]);
    } else {
      kernels.explicit_pairs(v, begin, end);
    }
    return 0.0;
  };
  ContactSet& w = wall_contacts_;
  auto wall_visit = [&](std::uint32_t k) {
    if (!w.active[k]) return 0.0;
    const std::uint32_t i = w.first[k];
    Velocity wall_velocity = wall_views_[w.second[k]].velocity;  // immovable: inverse mass 0
    const ContactFrame f = frame_of(w, k);
    explicit_dashpots(w.spring_n[k], w.spring_t[k], laws_.at(w.law[k]), relative(f, vel_old_[i], wall_velocity),
                      dashpots_of(w, k));
    apply_impulse(f, grain_body(g, i), Body{&wall_velocity, 0.0, 0.0}, dt, w.spring_n[k] + w.dash_n[k],
                  w.spring_t[k] + w.dash_t[k]);
    return 0.0;
  };
  if (log_joining) {
    in_region_order_joining_logged(view, pair_run_with, wall_visit);
    return;
  }
  auto pair_run = [&](std::size_t begin, std::size_t end, std::size_t group) {
    return pair_run_with(view, begin, end, group);
  };
  in_colour_order(pair_run, wall_visit, team);
}

// A region's share of the joining pairs' logged impulses: a joining pair's first grain is in
// region 0 and its second in region 1 (the regions split the grains by index, first < second).
void World::add_logged_impulses(int region) {
  const auto [begin, end] = group_pairs(2);
  const std::size_t side = region == 0 ? 0 : 3;
  const double *dx = joining_log_[side].data(), *dy = joining_log_[side + 1].data(), *dw = joining_log_[side + 2].data();
  const LineAlignedVector<std::uint32_t>& grain = region == 0 ? pairs_.first : pairs_.second;
  for (std::size_t k = begin; k < end; ++k) {
    if (!pairs_.active[k]) continue;
    Velocity& v = grains_.vel[grain[k]];
    const std::size_t e = k - begin;
    v.vx += dx[e];
    v.vy += dy[e];
    v.w += dw[e];
  }
}

// Per contact: the recorded forces, the new tangential stretch and the step's energy terms,
// with velocities averaged over the step so that dKE = dt F.v_mean holds exactly. A candidate
// that stopped touching this step loses the spring energy its stretch held.
void World::finish_contact(ContactSet& s, std::size_t k, const Velocity& i_new, const Velocity& i_old,
                           const Velocity& j_new, const Velocity& j_old, EnergyLedger& e) {
  const ContactLaw& law = laws_.at(s.law[k]);
  if (!s.active[k]) {
    if (s.xi[k] != 0.0) {
      e.lost_at_opening += opening_loss(law, s.xi[k]);
      s.xi[k] = 0.0;
    }
    return;
  }
  const ContactFrame f = frame_of(s, k);
  const FinishedContact c = finish_touching(law, s.sliding[k], s.xi[k], s.spring_t[k], s.dash_n[k], s.dash_t[k],
                                            relative(f, i_new, j_new), relative(f, i_old, j_old), settings_.dt);
  e.dissipated_normal += c.normal;
  (s.sliding[k] ? e.dissipated_slip : e.dissipated_tangential) += c.tangential;
  s.xi[k] = c.xi;
}

// A group's pairs colour by colour, as the fused pass visits them, so that both sum alike. The
// implicit scheme takes the starting velocities from v_n, the explicit one from what its pass kept.
EnergyLedger World::finish_pairs(int group) {
  const PairView view = PairView::of(pairs_, grains_, laws_, settings_.dt, false, vel_old_.data());
  const Velocity* start = settings_.integrator.scheme == Scheme::implicit_dashpots ? vel_old_.data() : nullptr;
  const KernelSet& kernels = this->kernels();
  FinishSums sums;
  for (std::uint32_t c = colouring_.group_begin[group]; c < colouring_.group_begin[group + 1]; ++c)
    kernels.finish_pairs(view, colouring_.pair_offsets[c], colouring_.pair_offsets[c + 1], sums, grains_.vel.data(), start);
  return sums.total();
}

// A region's wall contacts: their energy terms into the region's part of the step's sums, the
// force and torque they put on each wall into the region's part of the walls' loads. The sums
// are kept in a local until the end, where the thread stores them once.
void World::finish_walls(int region) {
  const double dt = settings_.dt;
  EnergyLedger e = step_sums_[3 + std::size_t(region)].value;
  LineAlignedVector<WallLoad>& loads = wall_loads_[std::size_t(region)];
  loads.assign(walls_.size(), WallLoad{});  // by the region's own thread, on its own lines
  const auto [begin, end] = region_walls(region);
  for (std::size_t k = begin; k < end; ++k) {
    const std::uint32_t i = wall_contacts_.first[k], w = wall_contacts_.second[k];
    if (w == kUnusedSlot) continue;
    const WallView& wall = wall_views_[w];
    const Velocity& vw = wall.velocity;
    finish_contact(wall_contacts_, k, grains_.vel[i], vel_old_[i], vw, vw, e);
    if (!wall_contacts_.active[k]) continue;
    const Vec2 f = wall_contact_force(k);  // on the grain
    e.wall_work += dt * dot(f, Vec2{vw.vx, vw.vy});
    loads[w].force = loads[w].force - f;
    loads[w].torque += cross(wall_contact_point(k) - wall.a, Vec2{-f.x, -f.y});
  }
  step_sums_[3 + std::size_t(region)].value = e;
}

// Also tells whether the region's new state is finite, and how far its grains are from the
// neighbour list's reference positions.
void World::drift(int region) {
  const auto [begin, end] = region_grains(region);
  const Position* ref = neighbors_.reference_positions().data();  // sized as the grains: step() rebuilt
  region_drift_[std::size_t(region)].value =
      kernels().drift_grains(grains_.pos.data(), grains_.angle.data(), grains_.vel.data(), ref, begin, end, settings_.dt);
}

namespace {
// One energy summed block by block (blocked_reduce: the same bits on one thread or two).
struct EnergySum {
  double e = 0.0;
  EnergySum& operator+=(const EnergySum& o) {
    e += o.e;
    return *this;
  }
};
}  // namespace

double World::kinetic_energy() const {
  return blocked_reduce<EnergySum>(grains_.size(), [&](EnergySum& s, std::size_t i) { s.e += grains_.kinetic_energy(i); }).e;
}

double World::elastic_energy() const {
  const double pairs = blocked_reduce<EnergySum>(pairs_.size(), [&](EnergySum& s, std::size_t k) {
    const std::uint32_t i = pairs_.first[k], j = pairs_.second[k];
    const ContactLaw& law = laws_.get(grains_.material[i], grains_.material[j]);
    const double dx = grains_.pos[j].x - grains_.pos[i].x, dy = grains_.pos[j].y - grains_.pos[i].y;
    const double delta = grains_.radius[i] + grains_.radius[j] - std::sqrt(dx * dx + dy * dy);
    if (delta > 0.0) s.e += 0.5 * law.kn * delta * delta;
    if (pairs_.active[k]) s.e += 0.5 * law.ks * pairs_.xi[k] * pairs_.xi[k];
  }).e;
  double walls = 0.0;
  for (std::size_t k = 0; k < wall_contacts_.size(); ++k) {
    if (!wall_contacts_.active[k]) continue;  // a wall contact counts only once, as the step found it
    const std::uint32_t i = wall_contacts_.first[k];
    const Wall& w = walls_[wall_contacts_.second[k]];
    const ContactLaw& law = laws_.get(grains_.material[i], w.material);
    const double d = std::sqrt(closest_on_segment({grains_.pos[i].x, grains_.pos[i].y}, w.a, w.b).distance2);
    const double delta = grains_.radius[i] - d;
    if (delta > 0.0) walls += 0.5 * law.kn * delta * delta;
    walls += 0.5 * law.ks * wall_contacts_.xi[k] * wall_contacts_.xi[k];
  }
  return pairs + walls;
}

double World::potential_energy() const {
  const Vec2 g = settings_.gravity;
  return blocked_reduce<EnergySum>(grains_.size(), [&](EnergySum& s, std::size_t i) {
    s.e -= (g.x * grains_.pos[i].x + g.y * grains_.pos[i].y) / grains_.inverse[i].mass;
  }).e;
}

}  // namespace shearbox
