// The contact law against closed-form solutions: Table 1's damping constants from the mass
// convention, and normal impacts against the no-tension dashpot solution.
#include <gtest/gtest.h>

#include "engine/contact_law.hpp"
#include "paper_constants.hpp"

namespace shearbox::test {
namespace {

TEST(Table1, DampingConstantsFollowFromTheUnitDepthMass) {
  // eta = sqrt(2 m k): critical damping of the pair (m_eff = m/2) with the 1 m deep disk's mass.
  EXPECT_NEAR(std::sqrt(2.0 * kMass * 20000.0), 7.10, 7.10 * 1e-3);
  EXPECT_NEAR(std::sqrt(2.0 * kMass * 5000.0), 3.55, 3.55 * 1e-3);
  EXPECT_NEAR(std::sqrt(2.0 * kMass * 30000.0), 8.70, 8.70 * 1e-3);
  EXPECT_NEAR(std::sqrt(2.0 * kMass * 7500.0), 4.35, 4.35 * 1e-3);
  EXPECT_NEAR(critical_damping(20000.0, kMass / 2.0), 7.10, 7.10 * 1e-3);
}

TEST(NoTensionImpact, ClosedFormMatchesSchwagerPoeschel) {
  // zeta = 1 gives e = exp(-2) = 0.135; zeta = 1/sqrt(2) gives exp(-pi/2) = 0.208.
  const double m = 1.0, k = 1.0;
  EXPECT_NEAR(no_tension_impact(k, 2.0 * std::sqrt(m * k), m).restitution, 0.1353, 1e-4);
  EXPECT_NEAR(no_tension_impact(k, std::sqrt(2.0) * std::sqrt(m * k), m).restitution, 0.2079, 1e-4);
  // Continuity across the critical point.
  EXPECT_NEAR(no_tension_impact(k, 2.0 * (1 - 1e-6), m).restitution,
              no_tension_impact(k, 2.0 * (1 + 1e-6), m).restitution, 1e-5);
}

}  // namespace
}  // namespace shearbox::test
