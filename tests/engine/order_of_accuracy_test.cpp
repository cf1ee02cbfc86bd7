// Both schemes are first order in the step (docs/integrator.md): a grain let go touching the floor
// under gravity follows the damped step response of its spring-dashpot contact, and the worst
// error of its overlap over three periods halves when the step halves. The impact tests check the
// law at one fine step; this checks how the error falls, so a term of the wrong order (a dashpot
// taken at the wrong time level, a force applied twice or not at all in a step) shows even where
// it is small.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "paper_constants.hpp"

namespace shearbox::test {
namespace {

constexpr double kGravity = 9.81;  // m/s^2

// The paper's grain-wall law on one disk of the paper's size (zeta = 0.707, never opening: the
// step response of a contact starting at rest overshoots its equilibrium by 4 % and always presses).
struct Settling {
  ContactLaw law = grain_wall();
  double w0 = std::sqrt(law.kn / kMass);          // rad/s
  double beta = law.eta_n / (2.0 * kMass);        // 1/s
  double w = std::sqrt(w0 * w0 - beta * beta);    // rad/s
  double period = 2.0 * std::numbers::pi / w;     // s
  double equilibrium = kGravity / (w0 * w0);      // m: mg/kn, 0.41 um

  // delta'' + 2 beta delta' + w0^2 delta = g from delta = delta' = 0.
  double exact_overlap(double t) const {
    return equilibrium * (1.0 - std::exp(-beta * t) * (std::cos(w * t) + beta / w * std::sin(w * t)));
  }

  // The largest |overlap - exact| over three periods at the step dt, over the equilibrium overlap.
  double worst_error(Scheme scheme, double dt) const {
    Grains grains;
    grains.add({0.0, kRadius}, {0.0, 0.0, 0.0}, kRadius, kDensity, 0);
    Walls walls{Wall{.name = "floor", .a = {-1.0, 0.0}, .b = {1.0, 0.0}, .material = 1}};
    WorldSettings s = settings(dt, {0.0, -kGravity});
    s.integrator.scheme = scheme;
    World world(std::move(grains), std::move(walls), paper_laws(grain_grain(), law), s);
    double worst = 0.0;
    for (int k = 1; k * dt <= 3.0 * period; ++k) {
      world.step();
      const double overlap = kRadius - world.grains().pos[0].y;
      worst = std::max(worst, std::abs(overlap - exact_overlap(k * dt)));
    }
    return worst / equilibrium;
  }
};

class OrderOfAccuracy : public ::testing::TestWithParam<Scheme> {};

TEST_P(OrderOfAccuracy, ErrorHalvesWithTheStep) {
  const Settling bed;
  // Measured (session 28), implicit / explicit: 1.48e-2 / 3.28e-2 at 100 steps a period, then
  // ratios 2.32, 2.17, 2.09 / 2.02, 2.01, 2.00 for each halving up to 800. A first-order error
  // gives 2 in the limit; the implicit scheme's approaches it from above. The band [1.8, 2.5]
  // fails for a scheme of second order (4) and for an error that does not fall with the step (1).
  double coarse = bed.worst_error(GetParam(), bed.period / 100);
  for (int steps : {200, 400, 800}) {
    const double fine = bed.worst_error(GetParam(), bed.period / steps);
    EXPECT_GT(coarse / fine, 1.8) << steps << " steps a period";
    EXPECT_LT(coarse / fine, 2.5) << steps << " steps a period";
    coarse = fine;
  }
  // And the error itself: 0.14 % and 0.40 % of the equilibrium overlap at 800 steps a period.
  EXPECT_LT(coarse, 0.006);
}

INSTANTIATE_TEST_SUITE_P(Schemes, OrderOfAccuracy,
                         ::testing::Values(Scheme::implicit_dashpots, Scheme::explicit_euler),
                         [](const ::testing::TestParamInfo<Scheme>& p) {
                           return std::string(p.param == Scheme::implicit_dashpots ? "implicit" : "explicit");
                         });

}  // namespace
}  // namespace shearbox::test
