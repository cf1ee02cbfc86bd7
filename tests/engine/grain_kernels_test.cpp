// The passes over the grains (engine/grain_kernels.hpp): the AVX2 and AVX-512 versions give the
// scalar loops' bits on ranges that do not fill whole vectors, and both see a non-finite grain and the
// largest move from the reference positions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "engine/kernel_set.hpp"
#include "vector_isas.hpp"

namespace shearbox::test {
namespace {

struct Bed {
  std::vector<Position> pos, ref;
  Velocities vel, vel_old;
  std::vector<double> angle;
};

Bed random_bed(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Bed b;
  for (std::size_t i = 0; i < n; ++i) {
    b.pos.push_back({0.05 * u(rng), 0.05 * u(rng)});
    b.ref.push_back({b.pos.back().x + 1e-5 * u(rng), b.pos.back().y + 1e-5 * u(rng)});
    b.vel.push_back({0.1 * u(rng), 0.1 * u(rng), 50.0 * u(rng)});
    b.angle.push_back(u(rng));
  }
  b.vel_old.resize(n);
  return b;
}

template <class T, class Allocator>
bool same_bytes(const std::vector<T, Allocator>& a, const std::vector<T, Allocator>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

// Each vector kind on ranges that fill no vector, one, or many with a tail, from an aligned start
// and from one past it.
void expect_scalar_bits(const KernelSet& vector) {
  for (std::size_t n : {1u, 3u, 4u, 7u, 8u, 13u, 1000u, 1003u}) {
    for (std::size_t begin : {std::size_t{0}, std::size_t{1}}) {
      if (begin >= n) continue;
      Bed s = random_bed(n, unsigned(n)), v = s;
      const double dt = 2.5e-5;
      const Vec2 g{0.3, -9.81};
      start_grains_scalar(s.vel.data(), s.vel_old.data(), begin, n, dt, g);
      vector.start_grains(v.vel.data(), v.vel_old.data(), begin, n, dt, g);
      EXPECT_TRUE(same_bytes(s.vel, v.vel)) << n;
      EXPECT_TRUE(same_bytes(s.vel_old, v.vel_old)) << n;
      const DriftResult a = drift_grains_scalar(s.pos.data(), s.angle.data(), s.vel.data(), s.ref.data(), begin, n, dt);
      const DriftResult b = vector.drift_grains(v.pos.data(), v.angle.data(), v.vel.data(), v.ref.data(), begin, n, dt);
      EXPECT_TRUE(same_bytes(s.pos, v.pos)) << n;
      EXPECT_TRUE(same_bytes(s.angle, v.angle)) << n;
      EXPECT_TRUE(a.finite && b.finite);
      EXPECT_EQ(a.move2, b.move2) << n;
      EXPECT_GT(a.move2, 0.0);
    }
  }
  // Spins of -0 in every lane of a whole vector stay -0.
  Bed s = random_bed(8, 1);
  for (Velocity& v : s.vel) v.w = -0.0;
  vector.start_grains(s.vel.data(), s.vel_old.data(), 0, 8, 1e-4, {0.0, -9.81});
  for (const Velocity& v : s.vel) EXPECT_TRUE(std::signbit(v.w) && v.w == 0.0);
}

TEST(GrainKernels, VectorPassesGiveTheScalarBits) {
  if (vector_isas().empty()) GTEST_SKIP() << "this processor has no AVX2: only the scalar loops run here";
  for (VectorIsa isa : vector_isas()) {
    SCOPED_TRACE(name_of(isa));
    expect_scalar_bits(kernel_set(isa));
  }
}

// The largest move is the closed form of the one grain that moved far; a NaN spin or an
// infinite velocity anywhere, in a vector's lanes or in the tail, makes the drift not finite.
TEST(GrainKernels, DriftFindsTheLargestMoveAndAnyNonFiniteGrain) {
  using Drift = DriftResult (*)(Position*, double*, const Velocity*, const Position*, std::size_t, std::size_t, double);
  std::vector<Drift> drifts{drift_grains_scalar};
  for (VectorIsa isa : vector_isas()) drifts.push_back(kernel_set(isa).drift_grains);
  for (Drift drift : drifts) {
    for (std::size_t bad : {0u, 5u, 17u, 20u}) {
      Bed b = random_bed(21, 3);
      b.ref = b.pos;
      for (Velocity& v : b.vel) v = {0.0, 0.0, 1.0};
      b.vel[9] = {3.0, 4.0, 0.0};  // moves 5 dt
      const double dt = 1e-3;
      DriftResult r = drift(b.pos.data(), b.angle.data(), b.vel.data(), b.ref.data(), 0, b.pos.size(), dt);
      EXPECT_TRUE(r.finite);
      EXPECT_NEAR(std::sqrt(r.move2), 5.0 * dt, 1e-15);
      Bed c = random_bed(21, 3);
      if (bad % 2) {
        c.vel[bad].w = std::numeric_limits<double>::quiet_NaN();
      } else {
        c.vel[bad].vx = std::numeric_limits<double>::infinity();
      }
      r = drift(c.pos.data(), c.angle.data(), c.vel.data(), c.ref.data(), 0, c.pos.size(), dt);
      EXPECT_FALSE(r.finite) << "grain " << bad;
    }
  }
}

}  // namespace
}  // namespace shearbox::test
