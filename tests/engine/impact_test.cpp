// Normal impacts, grain-grain (equal and unequal masses) and grain-wall, against the no-tension
// dashpot solution, for several damping ratios, at a step of 1/100 of the contact duration.
#include <gtest/gtest.h>

#include "paper_constants.hpp"

namespace shearbox::test {
namespace {

// Steps per contact duration: the law, not the discretisation, is under test.
constexpr double kStepsPerContact = 400.0;

struct Measured {
  double restitution;
  double duration;
  double kinetic_start = 0.0, kinetic_end = 0.0;  // J/m, before the contact and after it opened
  EnergyLedger ledger{};                          // over the whole impact
};

// Two grains approach head-on at relative speed v0 (no gravity); returns their restitution and
// how long the force was non-zero.
WorldSettings scheme_settings(double dt, Scheme scheme) {
  WorldSettings s = settings(dt);
  s.integrator.scheme = scheme;
  return s;
}

Measured pair_impact(double r1, double r2, ContactLaw law, double dt, Scheme scheme = Scheme::implicit_dashpots) {
  Grains g;
  const double v0 = 0.1;
  g.add({0.0, 0.0}, {0.5 * v0, 0.0, 0.0}, r1, kDensity, 0);
  g.add({r1 + r2 + 1e-6, 0.0}, {-0.5 * v0, 0.0, 0.0}, r2, kDensity, 0);
  World world(std::move(g), {}, paper_laws(law), scheme_settings(dt, scheme));
  const double kinetic_start = world.kinetic_energy();
  double contact_time = 0.0;
  for (int s = 0; s < 200000; ++s) {
    world.step();
    bool touching = false;
    for (std::size_t k = 0; k < world.pairs().size(); ++k) touching |= world.pairs().fn(k) > 0.0 && world.pairs().active[k];
    if (touching) contact_time += dt;
    const auto& v = world.grains().vel;
    if (!touching && contact_time > 0.0 && v[1].vx - v[0].vx > 0.0) break;
  }
  const auto& v = world.grains().vel;
  const double restitution = (v[1].vx - v[0].vx) / v0;
  // The force ends before the overlap does (the no-tension clamp: the dashpot holds the spring's
  // force while the grains part, and dissipates what the spring still holds): the ledger's part
  // of the impact ends with the overlap.
  for (int s = 0; s < 200000 && world.pairs().size() > 0 && world.pairs().active[0]; ++s) world.step();
  world.step(true);  // a complete step: the ledger no longer lags the last one (World::step)
  return {restitution, contact_time, kinetic_start, world.kinetic_energy(), world.ledger()};
}

Measured wall_impact(ContactLaw law, double dt, Scheme scheme = Scheme::implicit_dashpots) {
  Grains g;
  const double v0 = 0.1;
  g.add({0.0, kRadius + 1e-6}, {0.0, -v0, 0.0}, kRadius, kDensity, 0);
  Walls walls{Wall{.name = "floor", .a = {-1.0, 0.0}, .b = {1.0, 0.0}, .material = 1}};
  World world(std::move(g), std::move(walls), paper_laws(grain_grain(), law), scheme_settings(dt, scheme));
  double contact_time = 0.0;
  for (int s = 0; s < 200000; ++s) {
    world.step();
    const bool touching = world.wall_contacts().size() > 0 && world.wall_contacts().active[0] &&
                          world.wall_contacts().fn(0) > 0.0;
    if (touching) contact_time += dt;
    if (!touching && contact_time > 0.0 && world.grains().vel[0].vy > 0.0) break;
  }
  return {world.grains().vel[0].vy / v0, contact_time};
}

class PairImpact : public ::testing::TestWithParam<double> {};

TEST_P(PairImpact, EqualMassesMatchTheNoTensionSolution) {
  const double zeta = GetParam();
  const double m_eff = kMass / 2.0;
  ContactLaw law = grain_grain();
  law.eta_n = zeta * critical_damping(law.kn, m_eff);
  const Impact exact = no_tension_impact(law.kn, law.eta_n, m_eff);
  const Measured m = pair_impact(kRadius, kRadius, law, exact.duration / kStepsPerContact);
  // First-order scheme (about 2 % error at 100 steps) at 400 steps a contact: 1 % on e (absolute 0.002 near e -> 0), 1 % on time.
  EXPECT_NEAR(m.restitution, exact.restitution, std::max(0.01 * exact.restitution, 0.002)) << "zeta " << zeta;
  EXPECT_NEAR(m.duration, exact.duration, 0.01 * exact.duration) << "zeta " << zeta;
}

INSTANTIATE_TEST_SUITE_P(DampingRatios, PairImpact, ::testing::Values(0.0, 0.1, 0.3, 0.707, 1.0, 1.5));

TEST(PairImpact, UnequalMassesUseTheReducedMass) {
  const double r2 = 0.8e-3;  // m2 = 2.56 m1
  const double m1 = kMass, m2 = kDensity * std::numbers::pi * r2 * r2;
  const double m_eff = m1 * m2 / (m1 + m2);
  ContactLaw law = grain_grain();  // eta = 7.10: zeta = 7.10 / (2 sqrt(m_eff k))
  const Impact exact = no_tension_impact(law.kn, law.eta_n, m_eff);
  const Measured m = pair_impact(kRadius, r2, law, exact.duration / kStepsPerContact);
  EXPECT_NEAR(m.restitution, exact.restitution, 0.01 * exact.restitution);
  EXPECT_NEAR(m.duration, exact.duration, 0.01 * exact.duration);
}

TEST(PairImpact, Table1GrainGrainIsCriticallyDamped) {
  const Impact exact = no_tension_impact(20000.0, 7.10, kMass / 2.0);
  EXPECT_NEAR(exact.restitution, 0.135, 0.002);
  const Measured m = pair_impact(kRadius, kRadius, grain_grain(), exact.duration / kStepsPerContact);
  EXPECT_NEAR(m.restitution, exact.restitution, 0.01 * exact.restitution);
}

TEST(WallImpact, Table1GrainWallMatchesTheNoTensionSolution) {
  const ContactLaw law = grain_wall();
  const Impact exact = no_tension_impact(law.kn, law.eta_n, kMass);  // zeta = 0.707
  EXPECT_NEAR(exact.restitution, 0.208, 0.002);
  const Measured m = wall_impact(law, exact.duration / kStepsPerContact);
  EXPECT_NEAR(m.restitution, exact.restitution, 0.01 * exact.restitution);
  EXPECT_NEAR(m.duration, exact.duration, 0.01 * exact.duration);
}

// The ledger books what an impact loses: after a head-on impact of relative speed v0 the pair
// has lost (1 - e^2) m_eff v0^2 / 2, e the no-tension restitution, all of it in the normal
// dashpots (no tangential motion, no slip, no wall), and the budget closes on the kinetic energy
// the grains lost (no spring is stretched once the contact has opened).
TEST(PairImpact, LedgerBooksTheLossOfTheNoTensionSolution) {
  const double m_eff = kMass / 2.0, v0 = 0.1;
  for (Scheme scheme : {Scheme::implicit_dashpots, Scheme::explicit_euler})
    for (double zeta : {0.1, 0.3, 0.707, 1.0}) {
      ContactLaw law = grain_grain();
      law.eta_n = zeta * critical_damping(law.kn, m_eff);
      const Impact exact = no_tension_impact(law.kn, law.eta_n, m_eff);
      const Measured m = pair_impact(kRadius, kRadius, law, exact.duration / kStepsPerContact, scheme);
      const double start = 0.5 * m_eff * v0 * v0, lost = start * (1.0 - exact.restitution * exact.restitution);
      SCOPED_TRACE(testing::Message() << "zeta " << zeta << (scheme == Scheme::explicit_euler ? " explicit" : " implicit"));
      EXPECT_NEAR(m.kinetic_start, start, 1e-12 * start);
      // At 400 steps a contact the first-order scheme's e is within 0.1 % (the tests above allow
      // 1 %), which moves 1 - e^2 by 2 e^2 / (1 - e^2) of that: 0.07 % at most here; 0.5 %.
      EXPECT_NEAR(m.ledger.dissipated_normal, lost, 0.005 * lost);
      EXPECT_EQ(m.ledger.dissipated_tangential, 0.0);
      EXPECT_EQ(m.ledger.dissipated_slip, 0.0);
      EXPECT_EQ(m.ledger.lost_at_opening, 0.0);
      EXPECT_EQ(m.ledger.wall_work, 0.0);
      // The discrete budget: kinetic energy lost = dissipated, to the integrator's own error
      // (below 1e-5 of the energy at 400 steps a contact; during the contact it reaches 1e-3,
      // the spring's work at the step's start against the energy of its end).
      EXPECT_NEAR(m.kinetic_start - m.kinetic_end, m.ledger.dissipated(), 1e-4 * start);
    }
}

// The explicit scheme (dashpots at the step's starting velocities, all of a contact's force as one
// impulse) converges to the same law: Table 1 grain-grain and grain-wall impacts, 1 % as above.
TEST(ExplicitScheme, Table1ImpactsMatchTheNoTensionSolution) {
  const Impact pair = no_tension_impact(20000.0, 7.10, kMass / 2.0);
  const Measured p = pair_impact(kRadius, kRadius, grain_grain(), pair.duration / kStepsPerContact, Scheme::explicit_euler);
  EXPECT_NEAR(p.restitution, pair.restitution, 0.01 * pair.restitution);
  EXPECT_NEAR(p.duration, pair.duration, 0.01 * pair.duration);
  const ContactLaw law = grain_wall();
  const Impact wall = no_tension_impact(law.kn, law.eta_n, kMass);
  const Measured w = wall_impact(law, wall.duration / kStepsPerContact, Scheme::explicit_euler);
  EXPECT_NEAR(w.restitution, wall.restitution, 0.01 * wall.restitution);
  EXPECT_NEAR(w.duration, wall.duration, 0.01 * wall.duration);
}

}  // namespace
}  // namespace shearbox::test
