// The neighbour list's adaptive skin (engine/neighbor.hpp): in a fast gas the list widens until
// it lasts about the steps aimed at, never misses a contact, never grows past the smallest grain's
// radius, and comes back to the least skin once the grains stop; a checkpoint keeps it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <set>
#include <utility>

#include "engine/world_state.hpp"
#include "paper_constants.hpp"
#include "scene/generators.hpp"

namespace shearbox::test {
namespace {

constexpr double kSide = 0.02;  // m, the closed box of the gas

// 200 elastic frictionless disks at up to 0.5 m/s in a closed box: every grain moves, and fast.
World fast_gas(NeighborSettings neighbor, double gravity_y = 0.0) {
  const ContactLaw elastic{20000.0, 0.0, 0.0, 0.0, 0.0};
  Walls walls{Wall{.name = "floor", .a = {0, 0}, .b = {kSide, 0}, .material = 1},
              Wall{.name = "roof", .a = {0, kSide}, .b = {kSide, kSide}, .material = 1},
              Wall{.name = "left", .a = {0, 0}, .b = {0, kSide}, .material = 1},
              Wall{.name = "right", .a = {kSide, 0}, .b = {kSide, kSide}, .material = 1}};
  Grains g;
  Random rng(7);
  add_random_grains(g, walls, {0, 0, kSide, kSide}, 200, {kRadius, 0.2}, kDensity, 0, rng);
  for (Velocity& v : g.vel) v = {rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), 0.0};
  WorldSettings s = settings(2e-6, {0.0, gravity_y});
  s.neighbor = neighbor;
  return World(std::move(g), std::move(walls), paper_laws(elastic, {30000.0, 0.0, 0.0, 0.0, 0.0}), s);
}

// Every pair of grains that overlaps at the step's start (a brute-force search over all pairs,
// by the grains' stable identities) must be a touching candidate of that step.
std::set<std::pair<std::uint32_t, std::uint32_t>> overlapping(const Grains& g) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> found;
  for (std::size_t i = 0; i < g.size(); ++i)
    for (std::size_t j = i + 1; j < g.size(); ++j) {
      const double dx = g.pos[j].x - g.pos[i].x, dy = g.pos[j].y - g.pos[i].y, reach = g.radius[i] + g.radius[j];
      if (dx * dx + dy * dy < reach * reach) found.insert(std::minmax(g.id[i], g.id[j]));
    }
  return found;
}
std::set<std::pair<std::uint32_t, std::uint32_t>> touching(const World& w) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> found;
  const Grains& g = w.grains();
  for (std::size_t k = 0; k < w.pairs().size(); ++k)
    if (w.pairs().active[k]) found.insert(std::minmax(g.id[w.pairs().first[k]], g.id[w.pairs().second[k]]));
  return found;
}

struct GasRun {
  std::uint64_t rebuilds = 0;
  double widest = 0.0;   // m, the widest skin used
  std::uint64_t contacts = 0;  // overlapping pairs over all steps' starts
  std::uint64_t missed = 0;    // of them, not touching candidates of their step
};
GasRun run_gas(World& w, int steps) {
  GasRun r;
  for (int k = 0; k < steps; ++k) {
    const auto before = overlapping(w.grains());
    w.step();
    const auto listed = touching(w);
    r.contacts += before.size();
    for (const auto& p : before) r.missed += listed.count(p) == 0;
    r.widest = std::max(r.widest, w.neighbor_list().skin());
  }
  r.rebuilds = w.neighbor_list().rebuilds();
  return r;
}

TEST(AdaptiveSkin, FastGasListsLastAboutTheStepsAimedAtAndMissNoContact) {
  constexpr int kSteps = 4000;
  NeighborSettings fixed;
  fixed.skin_max = fixed.skin;
  World fixed_world = fast_gas(fixed);
  const GasRun f = run_gas(fixed_world, kSteps);
  EXPECT_EQ(f.widest, fixed.skin);
  EXPECT_GT(f.contacts, 1000u);
  EXPECT_EQ(f.missed, 0u);
  NeighborSettings adaptive;
  adaptive.rebuild_interval = 100;
  World adaptive_world = fast_gas(adaptive);
  const GasRun a = run_gas(adaptive_world, kSteps);
  // At the least skin a list lasts a third or less of the aim (a grain at 0.7 m/s covers half of
  // 0.1 mm in 36 steps); the adaptive lists last about the aim, within a factor of two.
  const double fixed_interval = double(kSteps) / double(f.rebuilds), adaptive_interval = double(kSteps) / double(a.rebuilds);
  EXPECT_LT(fixed_interval, 40.0);
  EXPECT_GT(adaptive_interval, 50.0);
  EXPECT_LT(adaptive_interval, 200.0);
  EXPECT_GT(a.widest, 2.0 * adaptive.skin);
  EXPECT_EQ(adaptive_world.neighbor_list().widest_skin(), a.widest);
  EXPECT_LE(a.widest, adaptive.skin_max);
  EXPECT_GT(a.contacts, 1000u);
  EXPECT_EQ(a.missed, 0u);
}

TEST(AdaptiveSkin, NeverWiderThanTheSmallestGrain) {
  NeighborSettings wide;
  wide.skin_max = 1.0;             // m: the smallest radius is the limit
  wide.rebuild_interval = 100000;  // aims at lists that would outlast the run
  World w = fast_gas(wide);
  const double smallest = *std::min_element(w.grains().radius.begin(), w.grains().radius.end());
  const GasRun r = run_gas(w, 1500);
  EXPECT_EQ(r.widest, smallest);
  EXPECT_EQ(r.missed, 0u);
}

// Under gravity the gas falls and comes to rest on the floor (the walls dissipate): the skin,
// wide while it falls, comes back to the least one.
TEST(AdaptiveSkin, BedComeToRestReturnsToTheLeastSkin) {
  NeighborSettings neighbor;
  World w = fast_gas(neighbor, -9.81);
  w.run(2000);
  EXPECT_GT(w.neighbor_list().skin(), neighbor.skin);
  // With Table 1's dashpots, at the paper's step, the grains settle; a bed at rest outlives its lists.
  WorldSettings s = w.settings();
  s.dt = 1e-4;
  World settled(std::as_const(w).grains(), w.walls(), paper_laws(), s);
  settled.run(5000);
  EXPECT_LT(settled.kinetic_energy(), 1e-9);
  EXPECT_EQ(settled.neighbor_list().skin(), neighbor.skin);
}

TEST(AdaptiveSkin, CheckpointKeepsTheSkinAndStepsOnBitIdentically) {
  NeighborSettings neighbor;
  World a = fast_gas(neighbor);
  a.run(1500);
  ASSERT_GT(a.neighbor_list().skin(), neighbor.skin);
  ByteWriter out;
  save_world_state(out, a);
  World b = fast_gas(neighbor);
  ByteReader in(out.data());
  load_world_state(in, b);
  EXPECT_EQ(b.neighbor_list().skin(), a.neighbor_list().skin());
  EXPECT_EQ(b.neighbor_list().widest_skin(), a.neighbor_list().widest_skin());
  a.run(1500);
  b.run(1500);
  EXPECT_EQ(a.neighbor_list().rebuilds(), b.neighbor_list().rebuilds());
  const Grains &ga = a.grains(), &gb = b.grains();
  EXPECT_EQ(0, std::memcmp(ga.pos.data(), gb.pos.data(), ga.size() * sizeof(Position)));
}

}  // namespace
}  // namespace shearbox::test
