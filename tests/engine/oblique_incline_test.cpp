// Friction against closed forms: an oblique impact that slides throughout, and a disk on an
// incline that rolls without slip or slides. Steps of at most 1/100 of the contact duration.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "paper_constants.hpp"

namespace shearbox::test {
namespace {

TEST(ObliqueImpact, SlidingThroughoutChangesVelocityAndSpinByTheFrictionImpulse) {
  // The contact slides throughout when the contact point's tangential speed exceeds what the
  // whole friction impulse can take away: for a disk (I = m r^2 / 2) that is
  // |u_t| > 3 mu (1 + e) v_n. Here u_t = 1 m/s, v_n = 0.1 m/s, mu = 0.5: 3 mu (1+e) v_n = 0.18 m/s.
  const double vn = 0.1, vt = 1.0;
  const ContactLaw law = grain_wall();
  const Impact exact = no_tension_impact(law.kn, law.eta_n, kMass);
  Grains g;
  g.add({0.0, kRadius + 1e-7}, {vt, -vn, 0.0}, kRadius, kDensity, 0);
  Walls walls{Wall{.name = "floor", .a = {-1.0, 0.0}, .b = {1.0, 0.0}, .material = 1}};
  World world(std::move(g), std::move(walls), paper_laws(grain_grain(), law), settings(exact.duration / 400.0));
  bool slid_always = true, touched = false;
  for (int s = 0; s < 100000; ++s) {
    world.step();
    const bool active = world.wall_contacts().size() && world.wall_contacts().active[0] && world.wall_contacts().fn(0) > 0.0;
    if (active) {
      touched = true;
      slid_always &= world.wall_contacts().sliding[0] != 0;
    }
    if (touched && !active && world.grains().vel[0].vy > 0.0) break;
  }
  const Velocity v = world.grains().vel[0];
  const double e = v.vy / vn;
  EXPECT_NEAR(e, exact.restitution, 0.01 * exact.restitution);
  EXPECT_TRUE(slid_always);
  const double dvt = vt - v.vx;  // friction slows the contact point
  EXPECT_NEAR(dvt, law.mu * (1.0 + e) * vn, 0.01 * law.mu * (1.0 + e) * vn);
  // Spin: the friction impulse at the contact point spins it by r*dp/I = 2 dv_t / r (rolls forward:
  // clockwise, negative).
  EXPECT_NEAR(-v.w, 2.0 * dvt / kRadius, 0.01 * 2.0 * dvt / kRadius);
}

// A disk released on a plane tilted by theta; returns its mean acceleration along the plane
// from t = 0.05 s to 0.15 s (after the first contact has settled).
double incline_acceleration(double theta, double mu) {
  const double g0 = 9.81;
  ContactLaw law = grain_wall();
  law.mu = mu;
  Grains g;
  g.add({0.0, kRadius - 1e-7}, {}, kRadius, kDensity, 0);
  Walls walls{Wall{.name = "plane", .a = {-0.1, 0.0}, .b = {5.0, 0.0}, .material = 1}};
  World world(std::move(g), std::move(walls), paper_laws(grain_grain(), law),
              settings(1e-5, {g0 * std::sin(theta), -g0 * std::cos(theta)}));
  world.run(5000);
  const double v1 = world.grains().vel[0].vx;
  world.run(10000);
  return (world.grains().vel[0].vx - v1) / 0.1;
}

TEST(Incline, RollsWithoutSlipWhenTanThetaIsBelowThreeMu) {
  const double theta = 20.0 * std::numbers::pi / 180.0;  // tan = 0.36 < 3 * 0.5
  EXPECT_NEAR(incline_acceleration(theta, 0.5), 2.0 / 3.0 * 9.81 * std::sin(theta), 0.01 * 9.81 * std::sin(theta));
}

TEST(Incline, SlidesWhenTanThetaExceedsThreeMu) {
  const double theta = 30.0 * std::numbers::pi / 180.0, mu = 0.1;  // tan = 0.58 > 0.3
  const double expected = 9.81 * (std::sin(theta) - mu * std::cos(theta));
  EXPECT_NEAR(incline_acceleration(theta, mu), expected, 0.01 * expected);
}

// Either side of the threshold mu* = tan(theta) / 3 (a disk: I = m r^2 / 2), 10 % from it, where
// the two accelerations differ by 5 %: a friction law or an inertia off by a factor (mu against
// tan(theta), or I = m r^2) would put one case on the wrong side.
TEST(Incline, RollsJustAboveAndSlidesJustBelowTheThreshold) {
  const double theta = 30.0 * std::numbers::pi / 180.0, threshold = std::tan(theta) / 3.0, g0 = 9.81;
  const double rolling = 2.0 / 3.0 * g0 * std::sin(theta);
  const double sliding = g0 * (std::sin(theta) - 0.9 * threshold * std::cos(theta));
  ASSERT_GT(sliding - rolling, 0.04 * rolling);
  EXPECT_NEAR(incline_acceleration(theta, 1.1 * threshold), rolling, 0.01 * rolling);
  EXPECT_NEAR(incline_acceleration(theta, 0.9 * threshold), sliding, 0.01 * sliding);
}

}  // namespace
}  // namespace shearbox::test
