// A neighbour rebuild's memory: the old lists' per-step arrays are given back before the search's
// grid and the new lists are made (NeighborList::search), so that at no moment of the rebuild does
// the bed hold more than it does before or after it. Counted on the blocks of 2 MiB or more
// (huge_pages.hpp), which at 300 000 grains are nearly all of the bed's memory; the counts are the
// allocator's own, so the test does not depend on the machine.
#include <gtest/gtest.h>

#include <algorithm>

#include "engine/huge_pages.hpp"
#include "touching_lattice.hpp"

namespace shearbox::test {
namespace {

TEST(RebuildPeak, NoMoreThanTheBedHoldsBeforeOrAfter) {
  World w = touching_lattice(300000, Scheme::explicit_euler, 2.5e-5);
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
