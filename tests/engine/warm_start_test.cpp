// The implicit scheme's extrapolated warm start (IntegratorSettings::extrapolate_warm_start): from
// the same state, a sheared bed's step needs fewer sweeps when they start from the extrapolated
// dashpot forces, and the step they solve is the one the plain warm start solves, to within the
// solver's tolerance. (Two runs that differ only in their warm start soon follow different paths
// through a granular bed, and the sweeps a path needs vary more from path to path than with the
// guess; so each step is solved both ways from the one state.)
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "sheared_bed.hpp"

namespace shearbox::test {
namespace {

// A copy of `w` whose next step starts from the last step's dashpot forces, not extrapolated.
World plain_copy(const World& w) {
  return copy_with(w, [](IntegratorSettings& s) { s.extrapolate_warm_start = false; });
}

TEST(ExtrapolatedWarmStart, FewerSweepsFromTheSameStates) {
  World w = sheared_bed();
  ASSERT_TRUE(w.settings().integrator.extrapolate_warm_start);  // the default
  std::uint64_t extrapolated = 0, plain = 0;
  const int steps = 500;
  for (int k = 0; k < steps; ++k) {
    World p = plain_copy(w);
    const std::uint64_t w0 = w.solver_stats().sweeps, p0 = p.solver_stats().sweeps;
    w.step();
    p.step();
    extrapolated += w.solver_stats().sweeps - w0;
    plain += p.solver_stats().sweeps - p0;
  }
  RecordProperty("sweeps_a_step_extrapolated", std::to_string(double(extrapolated) / steps));
  RecordProperty("sweeps_a_step_plain", std::to_string(double(plain) / steps));
  // Measured: 0.77 of the plain start's sweeps on this bed (2.57 against 3.35 a step).
  EXPECT_LT(double(extrapolated), 0.95 * double(plain)) << extrapolated << " sweeps against " << plain;
}

// Both ways stop when a sweep changes no velocity by more than the tolerance, and the sweeps
// converge geometrically: their velocities may differ by a few times the tolerance, not more
// (measured: 7.0e-8 m/s, 0.07 of it).
TEST(ExtrapolatedWarmStart, SolvesTheStepThePlainWarmStartSolves) {
  World w = sheared_bed();
  World p = plain_copy(w);
  w.step();
  p.step();
  const double largest = largest_velocity_difference(w, p);
  EXPECT_GT(largest, 0.0) << "the extrapolated guess changed nothing";
  EXPECT_LT(largest, 10.0 * kShearedTolerance);
}

}  // namespace
}  // namespace shearbox::test
