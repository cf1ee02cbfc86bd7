// A neighbour rebuild's memory: the old lists' per-step arrays are given back before the search's
// grid and the new lists are made (NeighborList::search), so that at no moment of the rebuild does
// the bed hold more than it does before or after it. Counted on the blocks of 2 MiB or more
// (huge_pages.hpp), which at 300 000 grains are nearly all of the bed's memory; the counts are the
// allocator's own, so the test does not depend on the machine.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/huge_pages.hpp"
#include "engine/world.hpp"
#include "paper_constants.hpp"

namespace shearbox::test {
namespace {

// N disks of the paper in a hex lattice of touching disks, 60 rows deep, on the floor between two
// walls: about three candidates a grain.
World touching_lattice(std::size_t n) {
  const std::size_t rows = 60, cols = (n + rows - 1) / rows;
  const double width = 2.0 * kRadius * double(cols) + kRadius;
  Grains g;
  for (std::size_t j = 0; j < rows; ++j)
    for (std::size_t i = 0; i < cols && g.size() < n; ++i)
      g.add({kRadius * (1.0 + 2.0 * double(i) + double(j % 2)), kRadius * (1.0 + std::sqrt(3.0) * double(j))}, {},
            kRadius, kDensity, 0);
  Walls walls{Wall{.name = "left", .a = {0, 0}, .b = {0, 0.12}, .material = 1},
              Wall{.name = "right", .a = {width, 0}, .b = {width, 0.12}, .material = 1},
              Wall{.name = "floor", .a = {-0.01, 0}, .b = {width + 0.01, 0}, .material = 1}};
  WorldSettings s = settings(2.5e-5, {0.0, -9.81});
  s.integrator.scheme = Scheme::explicit_euler;
  return World(std::move(g), std::move(walls), paper_laws(), s);
}

TEST(RebuildPeak, NoMoreThanTheBedHoldsBeforeOrAfter) {
  World w = touching_lattice(300000);
  w.run(2);  // the first list built and stepped on
  ASSERT_GT(w.pairs().size(), 800000u);
  const std::size_t before = huge_page_bytes().in_use;
  ASSERT_GT(before, std::size_t(100) << 20);  // the lists and the grains' arrays are counted
  reset_most_huge_page_bytes();
  const std::uint64_t rebuilds = w.neighbor_list().rebuilds();
  w.invalidate_neighbors();
  w.run(1);
  ASSERT_EQ(w.neighbor_list().rebuilds(), rebuilds + 1);
  const HugePageBytes after = huge_page_bytes();
  // The search's grid alone (three doubles a grain, 7.2 MB) is 5 % of the bed: held beside the
  // old lists, it would pass this bound.
  EXPECT_LE(double(after.most), 1.02 * double(std::max(before, after.in_use)))
      << "before " << before << " B, after " << after.in_use << " B, at most " << after.most << " B";
}

}  // namespace
}  // namespace shearbox::test
