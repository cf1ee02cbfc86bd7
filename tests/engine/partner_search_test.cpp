// The neighbour search (engine/partner_search.hpp, engine/neighbor.cpp): each instruction set's
// inner loop finds exactly the partners the definition gives (index above the query's, centres
// closer than the two radii plus the skin, run by run in item order), a whole rebuild finds the
// same list with every kind, and the wall candidates are exactly those within reach.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "engine/geometry.hpp"
#include "engine/neighbor.hpp"
#include "engine/partner_search.hpp"
#include "paper_constants.hpp"
#include "scene/generators.hpp"
#include "vector_isas.hpp"

namespace shearbox::test {
namespace {

struct Items {
  std::vector<std::uint32_t> index;
  std::vector<double> x, y, radius;
  GridItems view() const { return {index.data(), x.data(), y.data(), radius.data()}; }
};

// What partners_in_runs must return, from its definition.
std::vector<std::uint32_t> by_definition(const PartnerQuery& q, const Items& items, const std::vector<std::uint32_t>& begin,
                                         const std::vector<std::uint32_t>& end) {
  std::vector<std::uint32_t> out;
  for (std::size_t r = 0; r < begin.size(); ++r)
    for (std::uint32_t s = begin[r]; s < end[r]; ++s) {
      const double dx = items.x[s] - q.x, dy = items.y[s] - q.y, reach = q.radius + items.radius[s] + q.skin;
      if (items.index[s] > q.index && dx * dx + dy * dy < reach * reach) out.push_back(items.index[s]);
    }
  return out;
}

std::vector<std::uint32_t> searched(PartnerSearch search, const PartnerQuery& q, const Items& items,
                                    const std::vector<std::uint32_t>& begin, const std::vector<std::uint32_t>& end) {
  std::size_t length = 0;
  for (std::size_t r = 0; r < begin.size(); ++r) length += end[r] - begin[r];
  std::vector<std::uint32_t> out(length + kPartnerSearchPadding, 0xdeadbeef);
  out.resize(search(q, items.view(), begin.data(), end.data(), begin.size(), out.data()));
  return out;
}

// Runs of every length from 0 to 40 (whole and partial vectors, several of them), items at
// random around the query with indices on both sides of its own, and items exactly at the reach
// (not partners: the test is strict) and at the query's own index.
TEST(PartnerSearch, EveryKindFindsThePartnersOfTheDefinition) {
  Random rng(5);
  constexpr std::size_t kItems = 400;
  Items items;
  for (std::size_t s = 0; s < kItems + kPartnerSearchPadding; ++s) {
    items.index.push_back(static_cast<std::uint32_t>(rng.uniform(0.0, 1000.0)));
    items.x.push_back(rng.uniform(-3e-3, 3e-3));
    items.y.push_back(rng.uniform(-3e-3, 3e-3));
    items.radius.push_back(rng.uniform(0.4e-3, 0.6e-3));
  }
  const PartnerQuery q{500, 0.0, 0.0, 0.5e-3, 0.25e-3};
  // Item 3 at exactly the reach along x (reach = 0.5 + 0.25 + 0.25 mm, all exact in binary
  // fractions of 2^-12 m): d^2 == reach^2, not a partner; item 4 just inside; item 5 the query.
  items.index[3] = 600, items.x[3] = 0.0009765625, items.y[3] = 0.0, items.radius[3] = 0.000244140625;
  const PartnerQuery exact{500, 0.0, 0.0, 0.00048828125, 0.000244140625};
  items.index[4] = 601, items.x[4] = 0.0009765625 * 0.999, items.y[4] = 0.0, items.radius[4] = 0.000244140625;
  items.index[5] = 500;
  std::size_t partners = 0, cases = 0;
  for (std::uint32_t length = 0; length <= 40; ++length)
    for (std::uint32_t at : {0u, 3u, 17u}) {
      // One run, then three runs of that length apart, as the three rows of a grain's cells.
      const std::vector<std::vector<std::uint32_t>> begins{{at}, {at, at + 100, at + 200}};
      for (const std::vector<std::uint32_t>& begin : begins) {
        std::vector<std::uint32_t> end;
        for (std::uint32_t b : begin) end.push_back(b + length);
        for (const PartnerQuery& query : {q, exact}) {
          const std::vector<std::uint32_t> expected = by_definition(query, items, begin, end);
          partners += expected.size();
          ++cases;
          EXPECT_EQ(searched(partners_in_runs_scalar, query, items, begin, end), expected) << "length " << length;
          for (VectorIsa isa : vector_isas())
            EXPECT_EQ(searched(partner_search(isa), query, items, begin, end), expected)
                << name_of(isa) << ", length " << length << ", from " << at;
        }
      }
    }
  EXPECT_GT(partners, cases);  // the runs hold partners, and not only a few
  // The exact-reach item is no partner, the one just inside is.
  const std::vector<std::uint32_t> at_reach = by_definition(exact, items, {3}, {6});
  EXPECT_EQ(at_reach, std::vector<std::uint32_t>{601});
}

// A polydisperse bed with grains of every size ratio up to 2, rebuilt from the same state with
// the scalar search and with each vector kind: the same candidates, the same history carried.
TEST(PartnerSearch, EveryKindBuildsTheSameList) {
  Walls walls{Wall{.name = "floor", .a = {0, 0}, .b = {0.03, 0}, .material = 1},
              Wall{.name = "left", .a = {0, 0}, .b = {0, 0.1}, .material = 1},
              Wall{.name = "right", .a = {0.03, 0}, .b = {0.03, 0.1}, .material = 1}};
  Grains g;
  Random rng(3);
  add_random_grains(g, walls, {0, 0, 0.03, 0.1}, 1200, {kRadius, 0.33}, kDensity, 0, rng);
  WorldSettings s = settings(1e-4, {0.0, -9.81});
  World w(std::move(g), std::move(walls), paper_laws(), s);
  w.run(2500);  // the grains fall together: contacts with history, grains out of their cells' order
  auto rebuilt = [&](VectorIsa isa) {
    Grains grains = w.grains();
    ContactSet pairs = w.pairs(), wall_contacts = w.wall_contacts();
    Colouring colouring;
    NeighborList list(w.settings().neighbor);
    list.rebuild(grains, w.walls(), pairs, wall_contacts, colouring, 0, false, isa);
    return pairs;
  };
  const ContactSet scalar = rebuilt(VectorIsa::scalar);
  ASSERT_GT(scalar.size(), 2000u) << w.grains().size() << " grains";
  for (VectorIsa isa : vector_isas()) {
    const ContactSet vector = rebuilt(isa);
    EXPECT_EQ(vector.first, scalar.first) << name_of(isa);
    EXPECT_EQ(vector.second, scalar.second) << name_of(isa);
    EXPECT_EQ(vector.xi, scalar.xi) << name_of(isa);
  }
}


// The wall candidates must be exactly the (grain, wall) pairs within the grain's radius plus the
// skin of the segment, by a search of every grain against every wall, for walls along the edges,
// across the bed, slanted, and reaching beyond the grains' extent.
TEST(WallSearch, ExactlyTheGrainsWithinReachOfEachWall) {
  Walls walls{Wall{.name = "floor", .a = {-0.05, 0}, .b = {0.08, 0}, .material = 1},
              Wall{.name = "left", .a = {0, -0.01}, .b = {0, 0.2}, .material = 1},
              Wall{.name = "right", .a = {0.03, 0}, .b = {0.03, 0.05}, .material = 1},
              Wall{.name = "slant", .a = {0.0, 0.012}, .b = {0.03, 0.004}, .material = 1},
              Wall{.name = "far", .a = {0.2, 0.2}, .b = {0.3, 0.25}, .material = 1}};
  Grains g;
  Random rng(9);
  add_random_grains(g, walls, {0, 0, 0.03, 0.03}, 700, {kRadius, 0.3}, kDensity, 0, rng);
  // Grains pushed onto the slanted wall and into the corners, so that many are within reach.
  for (std::size_t i = 0; i < g.size(); i += 7) g.pos[i].y = 0.012 - 0.008 * g.pos[i].x / 0.03 + 0.3 * g.radius[i];
  ContactSet pairs, wall_contacts;
  Colouring colouring;
  NeighborSettings settings;
  NeighborList list(settings);
  list.rebuild(g, walls, pairs, wall_contacts, colouring, 0, false, widest_vector_isa());
  std::vector<std::pair<std::uint32_t, std::uint32_t>> expected, found;
  for (std::size_t i = 0; i < g.size(); ++i)
    for (std::size_t w = 0; w < walls.size(); ++w) {
      const double reach = g.radius[i] + list.skin();
      if (closest_on_segment({g.pos[i].x, g.pos[i].y}, walls[w].a, walls[w].b).distance2 < reach * reach)
        expected.emplace_back(g.id[i], static_cast<std::uint32_t>(w));
    }
  for (std::size_t k = 0; k < wall_contacts.size(); ++k)
    found.emplace_back(g.id[wall_contacts.first[k]], wall_contacts.second[k]);
  std::sort(expected.begin(), expected.end());
  std::sort(found.begin(), found.end());
  EXPECT_GT(expected.size(), 60u);
  EXPECT_EQ(found, expected);
  // Listed grain by grain, walls ascending.
  for (std::size_t k = 1; k < wall_contacts.size(); ++k)
    EXPECT_TRUE(std::pair(wall_contacts.first[k - 1], wall_contacts.second[k - 1]) <
                std::pair(wall_contacts.first[k], wall_contacts.second[k]));
}

}  // namespace
}  // namespace shearbox::test
