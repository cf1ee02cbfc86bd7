// The implicit scheme's sweeps tile by tile (IntegratorSettings::sweep_order) on a bed of two
// tiles or more a region: from the same state of a bed pressing together, a step solved so and one
// solved with whole sweeps give the same velocities to within the solver's tolerance; tile by tile
// takes fewer sweeps; one thread and two give the same bits; a checkpoint keeps the tiles and the
// order's choice (which a resumed run would otherwise make afresh); and the choice (SweepOrder)
// takes the order with fewer visits.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cstring>

#include "engine/sweep_order.hpp"
#include "sheared_bed.hpp"  // copy_with, largest_velocity_difference
#include "touching_lattice.hpp"

namespace shearbox::test {
namespace {

constexpr std::size_t kGrains = 30000;  // 0.5 m wide: two tiles a region
constexpr double kDt = 1e-4;            // the paper's

World bed() { return touching_lattice(kGrains, Scheme::implicit_dashpots, kDt); }

// A copy of w's state, sweeping in `order`.
World copy_of(const World& w, SweepOrderChoice order) {
  return copy_with(w, [order](IntegratorSettings& s) { s.sweep_order = order; }, bed);
}

bool same_bits(const World& a, const World& b) {
  const Grains &g = a.grains(), &h = b.grains();
  return g.size() == h.size() && std::memcmp(g.pos.data(), h.pos.data(), g.size() * sizeof(Position)) == 0 &&
         std::equal(g.vel.begin(), g.vel.end(), h.vel.begin(), [](const Velocity& u, const Velocity& v) {
           return std::memcmp(&u.vx, &v.vx, 3 * sizeof(double)) == 0;
         });
}

// Both stop at the first sweep that changes no velocity by more than the tolerance, so they may
// differ by a few times the tolerance, not more (as leaving out unchanged pairs may:
// skip_unchanged_test.cpp).
TEST(TileSweeps, SolveTheStepThatWholeSweepsSolveInFewerSweeps) {
  World w = bed();
  w.run(20);  // pressing together: every step takes many sweeps
  for (const std::vector<std::uint32_t>& starts : w.colouring().tile_starts) ASSERT_GE(starts.size(), 3u);
  const double tolerance = w.settings().integrator.tolerance;
  double largest = 0.0;
  std::uint64_t tiled_sweeps = 0, whole_sweeps = 0;
  for (int k = 0; k < 3; ++k) {
    World tiled = copy_of(w, SweepOrderChoice::tiles), whole = copy_of(w, SweepOrderChoice::whole);
    const std::uint64_t t0 = tiled.solver_stats().sweeps, w0 = whole.solver_stats().sweeps;
    tiled.step();
    whole.step();
    ASSERT_EQ(tiled.solver_stats().unconverged_steps, 0u);
    ASSERT_EQ(whole.solver_stats().unconverged_steps, 0u);
    tiled_sweeps += tiled.solver_stats().sweeps - t0;
    whole_sweeps += whole.solver_stats().sweeps - w0;
    largest = std::max(largest, largest_velocity_difference(tiled, whole));
    w.step();
  }
  RecordProperty("largest_difference_m_per_s", testing::PrintToString(largest));
  RecordProperty("sweeps_tiled_whole", testing::PrintToString(tiled_sweeps) + " " + testing::PrintToString(whole_sweeps));
  EXPECT_GT(largest, 0.0) << "the tiles were not swept on their own";
  EXPECT_LT(largest, 10.0 * tolerance);
  // Here 12 against 21 (session 23); a million grains pressing together took 2.1 a step against 10.
  EXPECT_LT(10 * tiled_sweeps, 7 * whole_sweeps) << tiled_sweeps << " sweeps tile by tile, " << whole_sweeps << " whole";
}

TEST(TileSweeps, OneThreadOrTwoGiveTheSameBits) {
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  World one = bed();
  one.run(8);
  omp_set_num_threads(2);
  World two = bed();
  two.run(8);
  omp_set_num_threads(threads);
  ASSERT_GE(two.colouring().tile_starts[1].size(), 3u);
  EXPECT_TRUE(same_bits(one, two));
  EXPECT_EQ(one.solver_stats().sweeps, two.solver_stats().sweeps);
}

TEST(TileSweeps, ComeBackFromACheckpointBitForBit) {
  World a = bed();
  ASSERT_EQ(a.settings().integrator.sweep_order, SweepOrderChoice::chosen);  // the default
  a.run(5);  // both orders tried, and the choice made
  World resumed = copy_of(a, SweepOrderChoice::chosen);
  a.run(3);
  resumed.run(3);
  EXPECT_TRUE(same_bits(a, resumed));
}

// SweepOrder alone: both orders tried first, then the one with fewer visits a step (a visit again
// in a tile at kRepeatWeight), and the other once every kTryEvery steps.
TEST(SweepOrder, TakesTheFewerVisitsAndTriesTheOtherNowAndThen) {
  SweepOrder order;
  EXPECT_TRUE(order.tiles());
  order.took(true, 2, 4.0);  // 2 + 0.5 * 4 = 4 visits
  EXPECT_FALSE(order.tiles());
  order.took(false, 10, 0.0);
  EXPECT_TRUE(order.tiles());
  int whole_steps = 0;
  for (int k = 0; k < 10 * SweepOrder::kTryEvery; ++k) {
    const bool tiles = order.tiles();
    whole_steps += !tiles;
    order.took(tiles, tiles ? 2 : 10, tiles ? 4.0 : 0.0);
  }
  EXPECT_GE(whole_steps, 9);
  EXPECT_LE(whole_steps, 11);
  // The bed changes: tiles now cost 2 + 0.5 * 20 = 12 visits against 10: whole sweeps from the
  // first step tiles are measured so.
  order.took(true, 2, 20.0);
  EXPECT_FALSE(order.tiles());
  order.took(false, 10, 0.0);
  EXPECT_FALSE(order.tiles());
}

}  // namespace
}  // namespace shearbox::test
