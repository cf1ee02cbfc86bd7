// The visiting order the solver relies on (engine/contacts.hpp, Colouring): every candidate in
// exactly one colour, no grain twice in a colour (pairs and wall contacts together), the colours
// of each region touching only that region's grains, and the pairs stored colour by colour.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <utility>
#include <vector>

#include "paper_constants.hpp"
#include "scene/generators.hpp"

namespace shearbox::test {
namespace {

World settled_bed() {
  Walls walls{Wall{.name = "floor", .a = {0, 0}, .b = {0.03, 0}, .material = 1},
              Wall{.name = "left", .a = {0, 0}, .b = {0, 0.05}, .material = 1},
              Wall{.name = "right", .a = {0.03, 0}, .b = {0.03, 0.05}, .material = 1}};
  Grains g;
  Random rng(11);
  add_random_grains(g, walls, {0, 0, 0.03, 0.05}, 900, {kRadius, 0.1}, kDensity, 0, rng);
  WorldSettings s = settings(1e-4, {0.0, -9.81});
  s.integrator = IntegratorSettings{};
  World w(std::move(g), std::move(walls), paper_laws(), s);
  w.run(800);  // several rebuilds, with reorderings of the grains
  return w;
}

// The two threads write their regions' wall contacts at every step: no cache line may hold some
// of each (World::line_up_wall_regions). Region 1's start a line in every array, and the slots
// before them hold no contact.
TEST(Colouring, RegionsWallContactsOnCacheLinesApart) {
  const World w = settled_bed();
  const ContactSet& walls = w.wall_contacts();
  const std::size_t at = w.region_walls(1).first;
  ASSERT_GT(at, 0u);  // both regions touch the side walls
  ASSERT_LT(at, walls.size());
  walls.for_each_array([&](const auto& v) {
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(v.data() + at) % kCacheLine, 0u);
  });
  std::size_t slots = 0;
  for (std::size_t k = at; k-- > 0 && walls.second[k] == kUnusedSlot; ++slots) {
    EXPECT_FALSE(walls.active[k]);
    EXPECT_EQ(walls.xi[k], 0.0);
    EXPECT_EQ(walls.first[k], w.colouring().split - 1);  // still sorted by grain
  }
  EXPECT_LT(slots, kCacheLine);
  EXPECT_EQ(std::count(walls.second.begin(), walls.second.end(), kUnusedSlot), std::ptrdiff_t(slots));
}

// A hex lattice of touching disks, `rows` deep and `cols` wide, on a floor, under gravity.
double hex_bed_width(std::size_t cols) { return 2.0 * kRadius * double(cols) + kRadius; }
World hex_bed(std::size_t rows, std::size_t cols) {
  Grains g;
  for (std::size_t j = 0; j < rows; ++j)
    for (std::size_t i = 0; i < cols; ++i)
      g.add({kRadius + 2.0 * kRadius * double(i) + (j % 2 ? kRadius : 0.0), kRadius + std::sqrt(3.0) * kRadius * double(j)},
            {}, kRadius, kDensity, 0);
  const double width = hex_bed_width(cols);
  Walls walls{Wall{.name = "floor", .a = {-0.01, 0}, .b = {width + 0.01, 0}, .material = 1}};
  return World(std::move(g), std::move(walls), paper_laws(), settings(1e-4, {0.0, -9.81}));
}

TEST(Colouring, EveryCandidateOnceNoGrainTwiceInAColourRegionsApart) {
  const World w = settled_bed();
  ASSERT_GT(w.neighbor_list().rebuilds(), 3u);
  const Colouring& c = w.colouring();
  const ContactSet& pairs = w.pairs();
  const ContactSet& walls = w.wall_contacts();
  const std::size_t n = w.grains().size(), half = c.split;
  ASSERT_GT(c.colours(), 2u);
  // The pair ranges tile the stored pairs; the wall order is a permutation of the wall contacts
  // but for the unused slots (World::line_up_wall_regions).
  EXPECT_EQ(c.pair_offsets.front(), 0u);
  EXPECT_EQ(c.pair_offsets.back(), pairs.size());
  EXPECT_TRUE(std::is_sorted(c.pair_offsets.begin(), c.pair_offsets.end()));
  std::vector<std::uint32_t> order(c.wall_order.begin(), c.wall_order.end()), used;
  for (std::uint32_t k = 0; k < walls.size(); ++k)
    if (walls.second[k] != kUnusedSlot) used.push_back(k);
  std::sort(order.begin(), order.end());
  EXPECT_EQ(order, used);
  EXPECT_EQ(c.wall_offsets.back(), used.size());
  // The split balances the contact work, so it is not far from the middle of a settled bed.
  EXPECT_GT(half, n / 4);
  EXPECT_LT(half, 3 * n / 4);
  // Groups cover the colours in order: region 0, region 1, the pairs joining them.
  EXPECT_EQ(c.group_begin[0], 0u);
  EXPECT_EQ(c.group_begin[Colouring::kGroups], c.colours());
  std::size_t joining = 0;
  for (unsigned group = 0; group < Colouring::kGroups; ++group) {
    for (std::uint32_t colour = c.group_begin[group]; colour < c.group_begin[group + 1]; ++colour) {
      std::vector<int> seen(n, 0);
      for (std::uint32_t k = c.pair_offsets[colour]; k < c.pair_offsets[colour + 1]; ++k) {
        const std::uint32_t i = pairs.first[k], j = pairs.second[k];
        ASSERT_LT(i, j);
        ++seen[i], ++seen[j];
        if (group < 2) {
          EXPECT_EQ(i >= half, group == 1) << "pair " << k << " of colour " << colour;
          EXPECT_EQ(j >= half, group == 1) << "pair " << k << " of colour " << colour;
        } else {
          EXPECT_TRUE(i < half && j >= half) << "joining pair " << k;
          ++joining;
        }
      }
      for (std::uint32_t m = c.wall_offsets[colour]; m < c.wall_offsets[colour + 1]; ++m) {
        const std::uint32_t i = walls.first[c.wall_order[m]];
        ++seen[i];
        EXPECT_LT(group, 2u);
        EXPECT_EQ(i >= half, group == 1);
      }
      for (std::size_t i = 0; i < n; ++i) ASSERT_LE(seen[i], 1) << "grain " << i << " twice in colour " << colour;
    }
  }
  // After the spatial reordering the two halves of the indices are two halves of the bed: few
  // pairs join them.
  EXPECT_GT(joining, 0u);
  EXPECT_LT(joining, pairs.size() / 10);
}

// A bed wider than a tile (128 cells, 141 mm here) is coloured tile by tile, so that a colour's
// grains lie within a tile or two, not across the bed: a colour of the 600 mm wide hex bed spans
// at most two tiles' width, and the colours are visited from one end of the bed to the other.
TEST(Colouring, WideBedIsColouredTileByTile) {
  constexpr std::size_t kRows = 20, kCols = 600;
  const double width = hex_bed_width(kCols);
  World w = hex_bed(kRows, kCols);
  w.step();  // the first build reorders the grains into tile order
  const Colouring& c = w.colouring();
  const ContactSet& pairs = w.pairs();
  const double tile = 128.0 * (2.0 * kRadius + w.neighbor_list().skin());  // cells of the largest reach
  double previous_centre = -1.0;
  std::size_t backwards = 0;
  for (std::uint32_t colour = 0; colour < c.colours(); ++colour) {
    double lo = width, hi = 0.0;
    for (std::uint32_t k = c.pair_offsets[colour]; k < c.pair_offsets[colour + 1]; ++k)
      for (std::uint32_t i : {pairs.first[k], pairs.second[k]}) {
        lo = std::min(lo, w.grains().pos[i].x);
        hi = std::max(hi, w.grains().pos[i].x);
      }
    if (hi < lo) continue;
    EXPECT_LT(hi - lo, 2.0 * tile) << "colour " << colour;
    // Region 1 starts again from its own first tile; the joining colours sit at the split.
    backwards += (lo + hi) / 2.0 < previous_centre - tile;
    previous_centre = (lo + hi) / 2.0;
  }
  EXPECT_GT(c.colours(), 40u);  // four tiles and more, each with its own colours
  EXPECT_LE(backwards, 2u);
}

// The tiles the implicit sweeps take one at a time (Colouring::tile_starts): in each region, runs
// of colours that cover its colours in order, each within two tiles and a half of the 1.2 m wide bed
// (a tile, the thin part of a neighbour joined to it, and the pairs reaching into the one before), and
// none thin (at least a quarter of the pairs of the fullest: a thin tile is joined to its neighbour).
TEST(Colouring, EachRegionsTilesCoverItsColoursAndNoneIsThin) {
  constexpr std::size_t kRows = 20, kCols = 1200;
  World w = hex_bed(kRows, kCols);
  w.step();
  const Colouring& c = w.colouring();
  const ContactSet& pairs = w.pairs();
  const double tile = 128.0 * (2.0 * kRadius + w.neighbor_list().skin());
  for (std::size_t r = 0; r < 2; ++r) {
    const std::vector<std::uint32_t>& starts = c.tile_starts[r];
    ASSERT_GE(starts.size(), 4u) << "region " << r << " in fewer than three tiles";
    EXPECT_EQ(starts.front(), c.group_begin[r]);
    EXPECT_EQ(starts.back(), c.group_begin[r + 1]);
    std::uint32_t fullest = 0, thinnest = ~0u;
    for (std::size_t b = 0; b + 1 < starts.size(); ++b) {
      ASSERT_LT(starts[b], starts[b + 1]) << "region " << r << ", tile " << b;
      const std::uint32_t held = c.pair_offsets[starts[b + 1]] - c.pair_offsets[starts[b]];
      fullest = std::max(fullest, held);
      thinnest = std::min(thinnest, held);
      double lo = 1e9, hi = -1e9;
      for (std::uint32_t k = c.pair_offsets[starts[b]]; k < c.pair_offsets[starts[b + 1]]; ++k)
        for (std::uint32_t i : {pairs.first[k], pairs.second[k]}) {
          lo = std::min(lo, w.grains().pos[i].x);
          hi = std::max(hi, w.grains().pos[i].x);
        }
      EXPECT_LT(hi - lo, 2.5 * tile) << "region " << r << ", tile " << b;
    }
    EXPECT_GE(4 * thinnest, fullest) << "region " << r;
  }
}

// A list long enough for the rebuild's parallel parts (the two regions coloured at once, the
// per-step arrays zeroed half on each thread, the history applied in a parallel loop) comes out
// the same as on one thread, to the bit.
TEST(Colouring, ALongListIsBuiltTheSameOnOneThreadAndTwo) {
  constexpr std::size_t kRows = 40, kCols = 600;
  World w = hex_bed(kRows, kCols);
  w.run(20);  // the contacts gather history: stretches and dashpot forces
  ASSERT_GT(w.pairs().size(), 2 * kParallelThreshold);
  struct Built {
    Grains grains;
    ContactSet pairs, walls;
    Colouring colouring;
  };
  auto rebuilt_on = [&](int threads) {
    omp_set_num_threads(threads);
    Built b{w.grains(), w.pairs(), w.wall_contacts(), {}};
    NeighborList list(w.settings().neighbor);
    list.rebuild(b.grains, w.walls(), b.pairs, b.walls, b.colouring, 0, false, widest_vector_isa());
    omp_set_num_threads(omp_get_num_procs());
    return b;
  };
  const Built one = rebuilt_on(1), two = rebuilt_on(2);
  EXPECT_EQ(one.pairs.first, two.pairs.first);
  EXPECT_EQ(one.pairs.second, two.pairs.second);
  EXPECT_EQ(one.pairs.xi, two.pairs.xi);
  EXPECT_EQ(one.pairs.dash_n, two.pairs.dash_n);
  EXPECT_EQ(one.pairs.dash_t, two.pairs.dash_t);
  // The per-step arrays: sized on one thread; zero on two (law zeroed by the first, gain_t by the second).
  EXPECT_EQ(one.pairs.nx.size(), one.pairs.size());
  EXPECT_EQ(two.pairs.law, LineAlignedVector<std::uint32_t>(two.pairs.size(), 0));
  EXPECT_EQ(two.pairs.gain_t, LineAlignedVector<double>(two.pairs.size(), 0.0));
  EXPECT_EQ(one.walls.first, two.walls.first);
  EXPECT_EQ(one.colouring.pair_offsets, two.colouring.pair_offsets);
  EXPECT_EQ(one.colouring.wall_order, two.colouring.wall_order);
  EXPECT_EQ(one.colouring.wall_offsets, two.colouring.wall_offsets);
  EXPECT_TRUE(std::equal(std::begin(one.colouring.group_begin), std::end(one.colouring.group_begin),
                         std::begin(two.colouring.group_begin)));
  EXPECT_GT(one.colouring.group_begin[2], one.colouring.group_begin[1]);  // region 1 has colours of its own
  // The history came through: some pairs carry a stretch.
  EXPECT_TRUE(std::any_of(one.pairs.xi.begin(), one.pairs.xi.end(), [](double x) { return x != 0.0; }));
}

// The split is the first grain at which region 0 holds half the work: a candidate counts 1, and
// 3 if it was touching. Grain i lists i + 1 candidates: works 1, 2, ..., 10 (55 in all), of which
// the first 7 grains hold 28.
TEST(Colouring, SplitHalvesTheContactWork) {
  ContactSet pairs, walls;
  for (std::uint32_t i = 0; i < 10; ++i)
    for (std::uint32_t m = 0; m <= i; ++m) pairs.first.push_back(i), pairs.second.push_back(10 + m);
  LineAlignedVector<std::uint8_t> apart(pairs.first.size(), 0), none;
  EXPECT_EQ(balanced_split(20, pairs, apart, walls, none), 7u);
  // The last grain's ten candidates touching: works 1, ..., 9 and 30 (75); 38 needs 9 grains.
  LineAlignedVector<std::uint8_t> last = apart;
  for (std::size_t k = pairs.first.size() - 10; k < pairs.first.size(); ++k) last[k] = 1;
  EXPECT_EQ(balanced_split(20, pairs, last, walls, none), 9u);
  // A wall candidate counts on its grain like a pair: 12 touching wall contacts on grain 0 (36)
  // and the pairs apart (55): grain 0 holds 37, and with the next three (9 more) 46, half of 91.
  for (int m = 0; m < 12; ++m) walls.first.push_back(0), walls.second.push_back(0);
  EXPECT_EQ(balanced_split(20, pairs, apart, walls, LineAlignedVector<std::uint8_t>(12, 1)), 4u);
  // No candidates at all: the middle.
  EXPECT_EQ(balanced_split(20, ContactSet{}, none, ContactSet{}, none), 10u);
}

// Within a colour the pairs that were touching when the list was built come first (the kernels
// skip eight pairs at once where none touches); the colouring and every velocity are unchanged by
// that order, since no grain is twice in a colour.
TEST(Colouring, PairsTouchingAtTheRebuildLeadTheirColour) {
  const World w = settled_bed();
  // The bed's state, rebuilt once more by hand: which pairs of grain ids touch before.
  Grains g = w.grains();
  ContactSet pairs = w.pairs(), walls = w.wall_contacts();
  std::set<std::pair<std::uint32_t, std::uint32_t>> touching;
  for (std::size_t k = 0; k < pairs.size(); ++k)
    if (pairs.active[k]) touching.insert(std::minmax(g.id[pairs.first[k]], g.id[pairs.second[k]]));
  ASSERT_GT(touching.size(), 500u);
  Colouring c;
  NeighborList list(w.settings().neighbor);
  list.rebuild(g, w.walls(), pairs, walls, c, 0, false, widest_vector_isa());
  std::size_t led = 0, mixed_colours = 0;
  for (std::uint32_t colour = 0; colour < c.colours(); ++colour) {
    bool others = false, touching_seen = false;
    for (std::uint32_t k = c.pair_offsets[colour]; k < c.pair_offsets[colour + 1]; ++k) {
      const bool was = touching.count(std::minmax(g.id[pairs.first[k]], g.id[pairs.second[k]])) > 0;
      ASSERT_FALSE(was && others) << "a touching pair after one apart in colour " << colour;
      others = others || !was;
      touching_seen = touching_seen || was;
      led += was;
    }
    mixed_colours += touching_seen && others;
  }
  EXPECT_EQ(led, touching.size());  // every touching pair is still a candidate
  EXPECT_GT(mixed_colours, 0u);
}

}  // namespace
}  // namespace shearbox::test
