// Beds at the paper's step and constants: they stay finite and come to rest, the step changes
// the packing little, and the results are deterministic whatever the number of threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <numbers>
#include <thread>
#include <utility>
#include <vector>
#include <omp.h>

#include "engine/pair_kernels.hpp"
#include "paper_constants.hpp"
#include "scene/generators.hpp"
#include "touching_lattice.hpp"
#include "vector_isas.hpp"

namespace shearbox::test {
namespace {

Walls box(double width, double height) {
  return {Wall{.name = "floor", .a = {0, 0}, .b = {width, 0}, .material = 1},
          Wall{.name = "left", .a = {0, 0}, .b = {0, height}, .material = 1},
          Wall{.name = "right", .a = {width, 0}, .b = {width, height}, .material = 1}};
}

World random_bed(std::size_t n, double width, double height, double dt, std::uint64_t seed) {
  Walls walls = box(width, height);
  Grains g;
  Random rng(seed);
  const std::size_t placed = add_random_grains(g, walls, {0, 0, width, height}, n, {kRadius, 0.0}, kDensity, 0, rng);
  EXPECT_EQ(placed, n);
  return World(std::move(g), std::move(walls), paper_laws(), settings(dt, {0.0, -9.81}));
}

bool all_inside(const World& w, double width) {
  for (const Position& p : w.grains().pos)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || p.x < 0 || p.x > width || p.y < 0) return false;
  return true;
}

double kinetic_per_nmgd(const World& w) {
  return w.kinetic_energy() / (double(w.grains().size()) * kMass * 9.81 * 2.0 * kRadius);
}

// Packing fraction from the centre of mass height of a bed of width W: phi = N pi r^2 / (W 2 y_cm).
double packing_fraction(const World& w, double width) {
  double y = 0.0;
  for (const Position& p : w.grains().pos) y += p.y;
  y /= double(w.grains().size());
  return double(w.grains().size()) * std::numbers::pi * kRadius * kRadius / (width * 2.0 * y);
}

double mean_contacts(const World& w) {
  std::size_t c = 0;
  for (std::size_t k = 0; k < w.pairs().size(); ++k) c += w.pairs().active[k];
  for (std::size_t k = 0; k < w.wall_contacts().size(); ++k) c += w.wall_contacts().active[k];
  return 2.0 * double(c) / double(w.grains().size());
}

TEST(Settling, HexPackedBedAtRestStaysAtRest) {
  // The explicit scheme gives NaN at once here (DESIGN.md); the bed must simply stay.
  const double width = 0.0305;
  Grains g;
  Random rng(1);
  add_lattice_grains(g, LatticeKind::hex, {kRadius, kRadius}, 2.0 * kRadius, 30, 20, {kRadius, 0.0}, kDensity, 0, rng);
  World w(std::move(g), box(width, 0.1), paper_laws(), settings(1e-4, {0.0, -9.81}));
  w.run(10000);
  EXPECT_TRUE(all_inside(w, width));
  EXPECT_LT(kinetic_per_nmgd(w), 1e-5);
}

TEST(Settling, ThreeThousandDisksFromARandomCloudComeToRest) {
  // The paper's filling of a 60 mm box up to 120 mm. The bed relaxes in intermittent collapses:
  // after 1 s KE/(N m g d) is still about 1e-4 in every scheme, the explicit one at 2.5e-5 s too
  // (docs/integrator.md); by 2 s it is at rest.
  World w = random_bed(3000, 0.06, 0.12, 1e-4, 1);
  w.run(10000);
  EXPECT_TRUE(all_inside(w, 0.06));
  EXPECT_LT(kinetic_per_nmgd(w), 1e-3);
  w.run(10000);
  EXPECT_TRUE(all_inside(w, 0.06));
  EXPECT_LT(kinetic_per_nmgd(w), 1e-5);
}

TEST(Settling, PaperStepAndConvergedStepAgreeOnPackingAndContacts) {
  // 300 disks settle for 1.5 s at dt = 1e-4 s and 2.5e-5 s from the same random starts. One
  // settling is chaotic (a 300-disk bed scatters by about 1 % in packing), so each step is
  // averaged over four seeds.
  const double width = 0.02;
  double phi_coarse = 0, phi_fine = 0, z_coarse = 0, z_fine = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    World coarse = random_bed(300, width, 0.05, 1e-4, seed);
    World fine = random_bed(300, width, 0.05, 2.5e-5, seed);
    coarse.run(15000);
    fine.run(60000);
    phi_coarse += packing_fraction(coarse, width) / 4;
    phi_fine += packing_fraction(fine, width) / 4;
    z_coarse += mean_contacts(coarse) / 4;
    z_fine += mean_contacts(fine) / 4;
  }
  EXPECT_NEAR(phi_coarse, phi_fine, 0.01 * phi_fine);
  EXPECT_NEAR(z_coarse, z_fine, 0.03 * z_fine);
}

struct ThreadRun {
  std::vector<Position> positions;  // by grain id
  EnergyLedger ledger;
};

ThreadRun result_of(World& w) {
  ThreadRun out{std::vector<Position>(w.grains().size()), w.ledger()};
  for (std::size_t i = 0; i < w.grains().size(); ++i) out.positions[w.grains().id[i]] = w.grains().pos[i];
  return out;
}

ThreadRun run_threads(int threads, Scheme scheme = Scheme::implicit_dashpots) {
  omp_set_num_threads(threads);
  // Large enough that the parallel loops are taken (kParallelThreshold items). The explicit
  // scheme needs a step within its damping limit.
  World w = random_bed(12000, 0.2, 0.12, scheme == Scheme::explicit_euler ? 2e-5 : 1e-4, 3);
  IntegratorSettings s = w.settings().integrator;
  s.scheme = scheme;
  w.set_integrator(s);
  w.run(300);
  EXPECT_GT(w.pairs().size(), 2000u);  // the contact passes are shared by two threads from 2 000 (world.cpp)
  omp_set_num_threads(omp_get_num_procs());
  return result_of(w);
}

bool same_ledger(const EnergyLedger& a, const EnergyLedger& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same_run(const ThreadRun& a, const ThreadRun& b) {
  ASSERT_EQ(a.positions.size(), b.positions.size());
  EXPECT_EQ(0, std::memcmp(a.positions.data(), b.positions.data(), a.positions.size() * sizeof(Position)));
  EXPECT_TRUE(same_ledger(a.ledger, b.ledger));
}

TEST(Determinism, SameRunGivesBitIdenticalResultsOnOneAndTwoThreads) {
  const ThreadRun one = run_threads(1), again = run_threads(1), two = run_threads(2);
  expect_same_run(one, again);
  expect_same_run(one, two);
}

TEST(Determinism, ExplicitSchemeGivesBitIdenticalResultsOnOneAndTwoThreads) {
  expect_same_run(run_threads(1, Scheme::explicit_euler), run_threads(2, Scheme::explicit_euler));
}

// The LAMMPS peer's start (bench/lammps-peer-converged.toml): a square lattice 1.2 mm apart falls
// onto the floor and its rows collapse, so the grains along the walls get colours of wall
// contacts only, and the two threads fold each step's finish into the next (World::run).
World collapsing_lattice(bool adapt_threads = false) {
  Grains g;
  Random rng(1);
  add_lattice_grains(g, LatticeKind::square, {0.6e-3, 0.6e-3}, 1.2e-3, 50, 60, {kRadius, 0.0}, kDensity, 0, rng);
  WorldSettings s = settings(2.5e-5, {0.0, -9.81});
  s.integrator.scheme = Scheme::explicit_euler;
  s.adapt_threads = adapt_threads;
  return World(std::move(g), box(0.06, 0.12), paper_laws(), s);
}

ThreadRun run_collapsing_lattice(int threads) {
  omp_set_num_threads(threads);
  World w = collapsing_lattice();
  w.run(2400);
  EXPECT_GT(w.pairs().size(), 2000u);
  omp_set_num_threads(omp_get_num_procs());
  return result_of(w);
}

TEST(Determinism, CollapsingLatticeGivesTheSameLedgerOnOneAndTwoThreads) {
  expect_same_run(run_collapsing_lattice(1), run_collapsing_lattice(2));
}

// With adapt_threads the world picks one thread or two at each rebuild (ThreadTuner): a choice
// that switches list by list, through run() and through step(), gives the bits of one thread.
TEST(Determinism, ThreadsChosenListByListGiveTheBitsOfOneThread) {
  const ThreadRun one = run_collapsing_lattice(1);
  for (bool standing : {true, false}) {
    omp_set_num_threads(2);
    World w = collapsing_lattice(true);
    std::uint64_t lists = 0, steps_on_two = 0, steps_on_one = 0;
    w.choose_threads_with([&](bool, std::uint64_t, double) { return ++lists % 3 != 0; });  // two, two, one
    auto count = [&](std::uint64_t) { ++(w.threaded() ? steps_on_two : steps_on_one); };
    auto last = [](std::uint64_t k) { return k + 1 == 2400; };  // as run(2400): the last step complete
    if (standing) {
      w.run(2400, last, count);
    } else {
      for (std::uint64_t k = 0; k < 2400; ++k) w.step(last(k)), count(k);
    }
    omp_set_num_threads(omp_get_num_procs());
    EXPECT_GT(lists, 30u);
    EXPECT_GT(steps_on_two, 400u);
    EXPECT_GT(steps_on_one, 200u);
    expect_same_run(one, result_of(w));
  }
}

// World::run(steps, complete, after) against step(complete(k)) then after(k), one step at a time,
// on two threads: the peer's collapsing lattice (explicit, a rebuild every few tens of steps, so
// that the run's standing parallel region is left and entered again) and a settling bed (implicit).
// after() reads the state each step, as a driver's records do; complete() asks for a complete step
// now and then, so that both the folded and the complete explicit steps are taken.
struct SteppedRun {
  std::vector<double> seen;  // what after() read each step: kinetic energy, floor force, time
  LineAlignedVector<Position> positions;
  EnergyLedger ledger;
  std::uint64_t rebuilds = 0;
};

SteppedRun stepped(World w, std::uint64_t steps, bool standing) {
  omp_set_num_threads(2);
  SteppedRun out;
  auto complete = [&](std::uint64_t k) { return k % 97 == 96 || k + 1 == steps; };
  auto after = [&](std::uint64_t) {
    out.seen.push_back(w.kinetic_energy());
    out.seen.push_back(w.walls()[0].force.y);
    out.seen.push_back(w.time());
  };
  const std::uint64_t rebuilds0 = w.neighbor_list().rebuilds();
  if (standing) {
    w.run(steps, complete, after);
  } else {
    for (std::uint64_t k = 0; k < steps; ++k) {
      w.step(complete(k));
      after(k);
    }
  }
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_TRUE(w.threaded());
  out.positions = w.grains().pos;
  out.ledger = w.ledger();
  out.rebuilds = w.neighbor_list().rebuilds() - rebuilds0;
  return out;
}

void expect_same_stepping(const SteppedRun& a, const SteppedRun& b) {
  ASSERT_EQ(a.seen.size(), b.seen.size());
  EXPECT_EQ(0, std::memcmp(a.seen.data(), b.seen.data(), a.seen.size() * sizeof(double)));
  ASSERT_EQ(a.positions.size(), b.positions.size());
  EXPECT_EQ(0, std::memcmp(a.positions.data(), b.positions.data(), a.positions.size() * sizeof(Position)));
  EXPECT_TRUE(same_ledger(a.ledger, b.ledger));
  EXPECT_EQ(a.rebuilds, b.rebuilds);
}

TEST(Determinism, RunWithCallbacksGivesTheBitsOfStepByStep) {
  const SteppedRun by_run = stepped(collapsing_lattice(), 1200, true);
  EXPECT_GT(by_run.rebuilds, 5u);  // the region was left and entered again
  expect_same_stepping(by_run, stepped(collapsing_lattice(), 1200, false));
  World bed = random_bed(12000, 0.2, 0.12, 1e-4, 3);
  bed.run(100);
  expect_same_stepping(stepped(bed, 150, true), stepped(bed, 150, false));
}

// An exception from after() stops the run at that step and comes out of run(); the world is left
// after that step, and goes on stepping as one stepped by hand would.
TEST(Determinism, RunStopsAtTheStepWhoseAfterThrows) {
  struct Stop {};
  omp_set_num_threads(2);
  World a = random_bed(12000, 0.2, 0.12, 1e-4, 3);
  a.run(100);
  ASSERT_TRUE(a.threaded());
  World b = a;
  std::uint64_t calls = 0;
  EXPECT_THROW(a.run(
                   500, [](std::uint64_t) { return false; },
                   [&](std::uint64_t k) {
                     ++calls;
                     if (k == 123) throw Stop{};
                   }),
               Stop);
  EXPECT_EQ(calls, 124u);
  EXPECT_EQ(a.step_count(), 224u);
  for (int k = 0; k < 124; ++k) b.step(false);
  a.run(50);
  b.run(50);
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_EQ(0, std::memcmp(a.grains().pos.data(), b.grains().pos.data(), a.grains().size() * sizeof(Position)));
  EXPECT_TRUE(same_ledger(a.ledger(), b.ledger()));
}

// World::run with each_thread: on two threads both call it after every step, each on its own
// part, before after() reads what they summed; the sums are those one thread takes over the same
// parts in the same order, and the run keeps the bits of the run without the hook. An exception
// from after() still stops the run (the other thread is not left waiting inside the hook).
TEST(Determinism, RunWithEachThreadSumsThePartsOnTheirThreads) {
  struct Stop {};
  omp_set_num_threads(2);
  World bed = random_bed(12000, 0.2, 0.12, 1e-4, 3);
  bed.run(100);
  ASSERT_TRUE(bed.threaded());
  World plain = bed;
  // Part p: the kinetic energy of region p's grains (p = 0, 1) and the normal forces of group p's pairs.
  auto part_sum = [](const World& w, int p) {
    double sum = 0.0;
    if (p < 2) {
      const auto [begin, end] = w.region_grains(p);
      for (std::size_t i = begin; i < end; ++i) sum += w.grains().kinetic_energy(i);
    }
    const auto [begin, end] = w.group_pairs(p);
    for (std::size_t k = begin; k < end; ++k) sum += w.pairs().fn(k);
    return sum;
  };
  std::array<double, 3> parts{};
  std::array<std::uint64_t, 2> calls_by_thread{};
  std::uint64_t team_calls = 0, after_calls = 0, mismatches = 0;
  auto each_thread = [&](int t, bool team) {
    ++calls_by_thread[std::size_t(t)];  // each thread its own counter
    if (!team) {
      for (int p = 0; p < 3; ++p) parts[std::size_t(p)] = part_sum(bed, p);
      return;
    }
    if (t == 0) ++team_calls;
    parts[std::size_t(t)] = part_sum(bed, t);
    if (t == 0) parts[2] = part_sum(bed, 2);
  };
  auto after = [&](std::uint64_t) {
    ++after_calls;
    for (int p = 0; p < 3; ++p) mismatches += parts[std::size_t(p)] != part_sum(bed, p);
  };
  const std::uint64_t steps = 300;
  auto complete = [&](std::uint64_t k) { return k + 1 == steps; };
  bed.run(steps, complete, after, each_thread);
  plain.run(steps, complete, [](std::uint64_t) {});
  EXPECT_EQ(after_calls, steps);
  EXPECT_EQ(mismatches, 0u);
  EXPECT_EQ(calls_by_thread[0], steps);
  EXPECT_GT(team_calls, steps / 2);  // most steps ran in the team (the rebuilds' steps may not)
  EXPECT_EQ(calls_by_thread[1], team_calls);
  EXPECT_EQ(0, std::memcmp(bed.grains().pos.data(), plain.grains().pos.data(), bed.grains().size() * sizeof(Position)));
  EXPECT_TRUE(same_ledger(bed.ledger(), plain.ledger()));

  std::uint64_t calls = 0;
  EXPECT_THROW(bed.run(
                   100, complete,
                   [&](std::uint64_t k) {
                     if (++calls, k == 42) throw Stop{};
                   },
                   each_thread),
               Stop);
  EXPECT_EQ(calls, 43u);
  omp_set_num_threads(omp_get_num_procs());
}

// World::callback_seconds(): the wall-clock time of run()'s callbacks (each_thread and after) is
// counted once a step, on one thread or two, and the steps' own time is not.
TEST(Determinism, RunTimesItsCallbacksOnce) {
  using namespace std::chrono;
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    // A bed pressing together, whose steps (about 1 ms each here) are long against the few
    // microseconds the threads take to meet in a callback: grains falling apart take 20 us a step,
    // and the bounds below then leave room for 5 us of meeting a step, which a loaded machine exceeds.
    World bed = touching_lattice(12000, Scheme::implicit_dashpots, 1e-4);
    const auto warm = steady_clock::now();
    bed.run(20);
    ASSERT_EQ(bed.threaded(), threads == 2);
    // Each nap as long as a step, so that the naps outweigh a quarter of the steps (under the
    // sanitizers too) and counting them twice would show.
    const auto nap_length = std::max<steady_clock::duration>(microseconds(200), (steady_clock::now() - warm) / 20);
    double own = 0.0;  // the callbacks' time on thread 0 by their own clock
    auto nap = [&] {
      const auto from = steady_clock::now();
      std::this_thread::sleep_for(nap_length);
      own += duration<double>(steady_clock::now() - from).count();
    };
    auto each_thread = [&](int t, bool) {
      if (t == 0) nap();
    };
    const double before = bed.callback_seconds();
    const auto start = steady_clock::now();
    bed.run(20, [](std::uint64_t) { return false; }, [&](std::uint64_t) { nap(); }, each_thread);
    const double elapsed = duration<double>(steady_clock::now() - start).count();
    const double counted = bed.callback_seconds() - before;
    EXPECT_GE(counted, own) << threads << " threads";
    // Counted twice a step, or with the steps, it would exceed the naps by a quarter of the
    // steps' time or more (the steps, the rebuilds and the waits are what elapsed holds besides).
    EXPECT_LT(counted - own, 0.25 * (elapsed - own)) << threads << " threads";
    EXPECT_GT(own, 0.25 * (elapsed - own)) << "the naps must outweigh a quarter of the steps for the bound to tell";
  }
  omp_set_num_threads(omp_get_num_procs());
}

// Two grain materials (so that neighbouring contacts follow different laws) and a spread of
// radii, settling at the paper's step with the default tolerance: every branch of the sweep
// (no tension, sliding, both laws) is taken.
World mixed_bed(Scheme scheme = Scheme::implicit_dashpots) {
  Walls walls = box(0.04, 0.06);
  Grains g;
  Random rng(7);
  add_random_grains(g, walls, {0, 0, 0.04, 0.06}, 1500, {kRadius, 0.2}, kDensity, 0, rng);
  for (std::size_t i = 1; i < g.size(); i += 2) g.material[i] = 2;
  ContactLawTable laws(3);
  laws.set(0, 0, grain_grain());
  laws.set(0, 1, grain_wall());
  laws.set(2, 2, {15000.0, 4000.0, 6.0, 3.0, 0.4});
  laws.set(0, 2, {18000.0, 4500.0, 6.5, 3.2, 0.7});
  laws.set(2, 1, grain_wall());
  laws.set(1, 1, ContactLaw{});
  // The explicit scheme needs a step within its damping limit.
  WorldSettings s = settings(scheme == Scheme::explicit_euler ? 1e-5 : 1e-4, {0.0, -9.81});
  s.integrator = IntegratorSettings{};
  s.integrator.scheme = scheme;
  return World(std::move(g), std::move(walls), laws, s);
}

// A world on the kernels of `isa`.
World mixed_bed_on(VectorIsa isa, Scheme scheme = Scheme::implicit_dashpots) {
  World w = mixed_bed(scheme);
  w.set_integrator(with_kernels(w.settings().integrator, isa));
  return w;
}

TEST(Determinism, VectorSweepKernelGivesTheScalarLoopsBits) {
  if (vector_isas().empty()) GTEST_SKIP() << "this processor has no AVX2: only the scalar loop runs here";
  for (VectorIsa isa : vector_isas()) {
    SCOPED_TRACE(name_of(isa));
    World vector = mixed_bed_on(isa), scalar = mixed_bed_on(VectorIsa::scalar);
    std::size_t sliding = 0;
    for (int block = 0; block < 6; ++block) {
      vector.run(100);
      scalar.run(100);
      for (std::uint8_t s : vector.pairs().sliding) sliding += s;
    }
    EXPECT_GT(sliding, 0u);  // the Coulomb branch was taken
    EXPECT_GT(vector.solver_stats().sweeps, 2 * vector.solver_stats().steps);
    const Grains &a = vector.grains(), &b = scalar.grains();
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(0, std::memcmp(a.pos.data(), b.pos.data(), a.size() * sizeof(Position)));
    EXPECT_EQ(0, std::memcmp(a.vel.data(), b.vel.data(), a.size() * sizeof(Velocity)));
    EXPECT_EQ(vector.solver_stats().sweeps, scalar.solver_stats().sweeps);
    EXPECT_TRUE(same_ledger(vector.ledger(), scalar.ledger()));
  }
}

TEST(Determinism, ExplicitVectorKernelGivesTheScalarLoopsBits) {
  if (vector_isas().empty()) GTEST_SKIP() << "this processor has no AVX2: only the scalar loop runs here";
  for (VectorIsa isa : vector_isas()) {
    SCOPED_TRACE(name_of(isa));
    World vector = mixed_bed_on(isa, Scheme::explicit_euler);
    World scalar = mixed_bed_on(VectorIsa::scalar, Scheme::explicit_euler);
    std::size_t sliding = 0, touching = 0;
    for (int block = 0; block < 6; ++block) {
      vector.run(2500);
      scalar.run(2500);
      for (std::uint8_t s : vector.pairs().sliding) sliding += s;
      for (std::uint8_t a : vector.pairs().active) touching += a;
    }
    EXPECT_GT(sliding, 0u);  // the Coulomb branch was taken
    EXPECT_GT(touching, 6000u);
    const Grains &a = vector.grains(), &b = scalar.grains();
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(0, std::memcmp(a.pos.data(), b.pos.data(), a.size() * sizeof(Position)));
    EXPECT_EQ(0, std::memcmp(a.vel.data(), b.vel.data(), a.size() * sizeof(Velocity)));
    EXPECT_TRUE(same_ledger(vector.ledger(), scalar.ledger()));
  }
}

// World::run folds each step's finishing pass into the next step's contact pass (the explicit
// pass, or the implicit scheme's spring pass, with or without the extrapolated warm start);
// stepping one complete step at a time must give the same bits, ledger and stretches included,
// with the vector kernels and with the scalar loops.
struct FoldCase {
  Scheme scheme;
  bool warm_start, extrapolate;
  int steps;  // a block of steps: the explicit scheme's step is ten times shorter
};
TEST(Determinism, FoldedFinishGivesTheBitsOfCompleteSteps) {
  const FoldCase cases[] = {{Scheme::explicit_euler, false, false, 2500},
                            {Scheme::implicit_dashpots, true, true, 500},
                            {Scheme::implicit_dashpots, true, false, 500},
                            {Scheme::implicit_dashpots, false, false, 500}};
  for (const FoldCase& c : cases) {
    for (bool vector : {true, false}) {
      SCOPED_TRACE(std::string(c.scheme == Scheme::explicit_euler ? "explicit" : "implicit") + " warm start " +
                   std::to_string(c.warm_start) + " extrapolated " + std::to_string(c.extrapolate) + " vector " +
                   std::to_string(vector));
      World folded = mixed_bed(c.scheme), stepped = mixed_bed(c.scheme);
      for (World* w : {&folded, &stepped}) {
        IntegratorSettings s = w->settings().integrator;
        s.vector_kernel = vector;
        if (c.scheme == Scheme::implicit_dashpots) s.warm_start = c.warm_start, s.extrapolate_warm_start = c.extrapolate;
        w->set_integrator(s);
      }
      std::uint64_t rebuilds_between = 0;
      for (int block = 0; block < 4; ++block) {
        const std::uint64_t before = folded.neighbor_list().rebuilds();
        folded.run(std::uint64_t(c.steps));
        for (int k = 0; k < c.steps; ++k) stepped.step();
        rebuilds_between += folded.neighbor_list().rebuilds() - before;
        EXPECT_TRUE(folded.step_complete());
      }
      EXPECT_GT(rebuilds_between, 0u);  // a rebuild completed a pending step on the way
      const Grains &a = folded.grains(), &b = stepped.grains();
      EXPECT_EQ(0, std::memcmp(a.pos.data(), b.pos.data(), a.size() * sizeof(Position)));
      EXPECT_EQ(0, std::memcmp(a.vel.data(), b.vel.data(), a.size() * sizeof(Velocity)));
      EXPECT_TRUE(same_ledger(folded.ledger(), stepped.ledger()));
      ASSERT_EQ(folded.pairs().size(), stepped.pairs().size());
      EXPECT_EQ(folded.pairs().xi, stepped.pairs().xi);
      EXPECT_EQ(folded.pairs().dash_n, stepped.pairs().dash_n);
      EXPECT_GT(folded.ledger().dissipated(), 0.0);
    }
  }
}

// The drift pass measures how far the grains have moved from the neighbour list's reference
// positions, so that no thread scans the other's grains before a step. A world whose grains are
// handed out before every step (World::grains(), which makes the next step scan every grain)
// must rebuild on the same steps and end with the same bits.
TEST(Neighbours, DriftMeasuredMovesRebuildOnTheStepsOfAFullScan) {
  World measured = mixed_bed(Scheme::explicit_euler), scanned = mixed_bed(Scheme::explicit_euler);
  for (int k = 0; k < 3000; ++k) {
    measured.step();
    static_cast<void>(scanned.grains());
    scanned.step();
    ASSERT_EQ(measured.neighbor_list().rebuilds(), scanned.neighbor_list().rebuilds()) << "step " << k;
  }
  EXPECT_GT(measured.neighbor_list().rebuilds(), 3u);
  const Grains &a = std::as_const(measured).grains(), &b = std::as_const(scanned).grains();
  EXPECT_EQ(0, std::memcmp(a.pos.data(), b.pos.data(), a.size() * sizeof(Position)));
}

// A grain moved by hand past the skin is seen at the next step: handing out the grains makes
// that step check every position.
TEST(Neighbours, GrainMovedByHandIsSeenAtTheNextStep) {
  World w = mixed_bed(Scheme::explicit_euler);
  w.step();
  w.step();
  const std::uint64_t before = w.neighbor_list().rebuilds();
  w.grains().pos[0].x += 2.0 * w.neighbor_list().settings().skin;
  w.step();
  EXPECT_EQ(w.neighbor_list().rebuilds(), before + 1);
}

}  // namespace
}  // namespace shearbox::test
