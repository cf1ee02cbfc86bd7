// The sweeps that leave out the pairs whose grains did not change (IntegratorSettings::
// skip_unchanged): from the same state, a sheared bed's step solved with them and with every pair
// visited in every sweep gives the same velocities to within the solver's tolerance, and not the
// same bits (so blocks were left out). Which blocks are left out, and that the kernels agree on
// it, is pair_kernels_test.cpp's.
#include <gtest/gtest.h>

#include <string>

#include "sheared_bed.hpp"

namespace shearbox::test {
namespace {

World every_pair_copy(const World& w) {
  return copy_with(w, [](IntegratorSettings& s) { s.skip_unchanged = false; });
}

// Both stop when no visit would change a velocity by more than the tolerance (a pair left out
// because its grains changed by less since its visit, as a visit's change is bounded by that), so
// their velocities may differ by a few times the tolerance, not more.
TEST(SkipUnchanged, SolvesTheStepThatVisitingEveryPairSolves) {
  World w = sheared_bed();
  ASSERT_TRUE(w.settings().integrator.skip_unchanged);  // the default
  double largest = 0.0;
  for (int k = 0; k < 20; ++k) {
    World every = every_pair_copy(w);
    w.step();
    every.step();
    largest = std::max(largest, largest_velocity_difference(w, every));
  }
  RecordProperty("largest_difference_m_per_s", testing::PrintToString(largest));
  EXPECT_GT(largest, 0.0) << "no block was left out";
  EXPECT_LT(largest, 10.0 * kShearedTolerance);
}

// Against the step solved far past the tolerance (1e-12 m/s, every pair visited), leaving pairs
// out costs no more accuracy than stopping at the tolerance does.
TEST(SkipUnchanged, NoFurtherFromTheConvergedStepThanVisitingEveryPair) {
  World w = sheared_bed();
  double skipping = 0.0, every = 0.0;
  for (int k = 0; k < 20; ++k) {
    World all = every_pair_copy(w);
    World exact = copy_with(w, [](IntegratorSettings& s) {
      s.skip_unchanged = false;
      s.tolerance = 1e-12;
      s.max_sweeps = 10000;
    });
    w.step();
    all.step();
    exact.step();
    skipping = std::max(skipping, largest_velocity_difference(w, exact));
    every = std::max(every, largest_velocity_difference(all, exact));
  }
  RecordProperty("skipping_m_per_s", testing::PrintToString(skipping));
  RecordProperty("every_pair_m_per_s", testing::PrintToString(every));
  EXPECT_GT(every, 0.0);
  EXPECT_LT(skipping, 2.0 * every + kShearedTolerance);
}

}  // namespace
}  // namespace shearbox::test
