// The explicit pass and the implicit spring pass with their impulses logged (ImpulseLog,
// engine/pair_kernels.hpp): adding each logged change to its grain afterwards, in the pairs' order,
// gives the bits of adding the impulses at once, for the scalar loop and the AVX2 and AVX-512
// kernels, with the finish (and the spring pass's warm start kept and extrapolated) folded in or not;
// and every vector pass gives the scalar loop's bits. The bed has pairs touching and apart, and velocity components of -0.0 and +0.0 under impulses that are
// exactly zero along them, where the sign of a zero sum depends on how it was added.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "engine/contact_law.hpp"
#include "engine/contacts.hpp"
#include "engine/grains.hpp"
#include "engine/kernel_set.hpp"
#include "vector_isas.hpp"

namespace shearbox::test {
namespace {

constexpr double kRadius = 0.5e-3, kDensity = 1607.0, kDt = 2.5e-5;

// 23 pairs, grain 2p with grain 2p + 1 (no grain twice): two vectors of eight and a tail of seven
// for AVX-512, and for AVX2 two blocks of eight, one of four and a tail of three.
// Pairs along x press straight on, so that the impulse along y is exactly zero; every fourth pair
// is apart; the others meet at an angle.
struct Bed {
  Grains grains;
  ContactSet pairs;
};
Bed make_bed() {
  Bed b;
  constexpr std::size_t kPairs = 23;
  for (std::size_t p = 0; p < kPairs; ++p) {
    const double x = 0.01 * double(p), gap = p % 4 == 3 ? 2.2 * kRadius : 1.9 * kRadius;
    const bool straight = p % 2 == 0;
    const double dy = straight ? 0.0 : 0.3 * kRadius;
    const double zero = p % 3 == 0 ? -0.0 : 0.0;
    b.grains.add({x, 0.0}, {1e-3 * double(p), zero, 0.0}, kRadius, kDensity, 0);
    b.grains.add({x + gap, dy}, {-2e-3, straight ? -zero : 0.01, straight ? 0.0 : 3.0}, kRadius, kDensity, 0);
  }
  b.pairs.reset(kPairs);
  for (std::size_t p = 0; p < kPairs; ++p) {
    b.pairs.first[p] = std::uint32_t(2 * p);
    b.pairs.second[p] = std::uint32_t(2 * p + 1);
  }
  return b;
}

ContactLawTable laws() {
  ContactLawTable t(1);
  t.set(0, 0, {20000, 5000, 7.10, 3.55, 1.0});
  return t;
}

template <class T, class Allocator>
bool same_bytes(const std::vector<T, Allocator>& a, const std::vector<T, Allocator>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

enum class Pass { plain, fused };
enum class Contact { explicit_pass, spring_pass };

// The bed's velocities at the start of the pass before the last, which the fused spring pass
// finishes, and the dashpot forces the last one kept for the warm start.
struct Before {
  Velocities vel;
  std::vector<float> dash_n, dash_t;
};

// One contact pass over every pair of `b`, the impulses added at once or logged and added after.
void contact_pass(Bed& b, const ContactLawTable& t, Contact contact, Pass pass, const KernelSet& kernels, bool logged,
                  Before& before) {
  const Velocities start = b.grains.vel;
  const bool spring = contact == Contact::spring_pass;
  PairView view = PairView::of(b.pairs, b.grains, t, kDt, spring, start.data());
  const std::size_t n = b.pairs.size();
  std::vector<std::vector<double>> log(6, std::vector<double>(n));
  const ImpulseLog record{log[0].data(), log[1].data(), log[2].data(), log[3].data(), log[4].data(), log[5].data(), 0};
  if (logged) view.log = &record;
  FinishSums sums;
  if (spring && pass == Pass::fused) {
    view.vel_before = before.vel.data();
    view.before_n = before.dash_n.data(), view.before_t = before.dash_t.data();
    view.extrapolate = true;
    kernels.spring_pairs_fused(view, 0, n, sums);
  } else if (spring) {
    kernels.spring_pairs(view, 0, n);
  } else if (pass == Pass::fused) {
    kernels.explicit_pairs_fused(view, 0, n, sums);
  } else {
    kernels.explicit_pairs(view, 0, n);
  }
  before.vel = start;
  if (!logged) return;
  ASSERT_TRUE(same_bytes(b.grains.vel, start)) << "a logged pass wrote the grains' velocities";
  for (std::size_t k = 0; k < n; ++k) {
    if (!b.pairs.active[k]) continue;
    Velocity& vi = b.grains.vel[b.pairs.first[k]];
    Velocity& vj = b.grains.vel[b.pairs.second[k]];
    vi.vx += log[0][k], vi.vy += log[1][k], vi.w += log[2][k];
    vj.vx += log[3][k], vj.vy += log[4][k], vj.w += log[5][k];
  }
}

void expect_same_bed(const Bed& a, const Bed& b) {
  EXPECT_TRUE(same_bytes(a.grains.vel, b.grains.vel));
  std::vector<const void*> arrays_b;
  b.pairs.for_each_array([&](const auto& v) { arrays_b.push_back(&v); });
  std::size_t m = 0;
  a.pairs.for_each_array([&](const auto& v) {
    using V = std::decay_t<decltype(v)>;
    EXPECT_TRUE(same_bytes(v, *static_cast<const V*>(arrays_b[m++])));
  });
}

void check(const KernelSet& kernels) {
  const ContactLawTable t = laws();
  for (Contact contact : {Contact::explicit_pass, Contact::spring_pass})
  for (Pass pass : {Pass::plain, Pass::fused}) {
    SCOPED_TRACE(std::string(contact == Contact::spring_pass ? "spring" : "explicit") +
                 (pass == Pass::fused ? " pass, fused" : " pass"));
    Bed at_once = make_bed(), logged = make_bed();
    const std::size_t n = at_once.pairs.size();
    // Kept normal dashpot forces: 0.5 in the odd pairs, -0 in the even ones.
    Before before_at_once{{}, std::vector<float>(n), std::vector<float>(n)};
    for (std::size_t k = 0; k < n; ++k) before_at_once.dash_n[k] = k % 2 ? 0.5f : -0.0f;
    Before before_logged = before_at_once;
    if (pass == Pass::fused) {  // the fused pass finishes what a plain pass left
      contact_pass(at_once, t, contact, Pass::plain, kernels, false, before_at_once);
      contact_pass(logged, t, contact, Pass::plain, kernels, false, before_logged);
      // A warm start of 0.4 in the odd pairs, which the fused spring pass extrapolates (it changed
      // by less than half of itself since 0.5), and 0 in the even ones, which it keeps.
      for (Bed* b : {&at_once, &logged})
        for (std::size_t k = 0; k < n; ++k) b->pairs.dash_n[k] = k % 2 ? 0.4 : 0.0;
    }
    contact_pass(at_once, t, contact, pass, kernels, false, before_at_once);
    contact_pass(logged, t, contact, pass, kernels, true, before_logged);
    expect_same_bed(at_once, logged);
    EXPECT_TRUE(before_at_once.dash_n == before_logged.dash_n && before_at_once.dash_t == before_logged.dash_t);
    std::size_t touching = 0, zeros = 0;
    for (std::size_t k = 0; k < at_once.pairs.size(); ++k) touching += at_once.pairs.active[k];
    for (const Velocity& v : at_once.grains.vel) zeros += v.vy == 0.0;
    EXPECT_GT(touching, 8u);
    EXPECT_LT(touching, at_once.pairs.size());
    EXPECT_GT(zeros, 4u);  // the straight pairs' y components stayed zero
  }
}

TEST(ImpulseLog, LoggedImpulsesAddedAfterGiveTheBitsOfTheScalarPass) { check(kernel_set(VectorIsa::scalar)); }

TEST(ImpulseLog, LoggedImpulsesAddedAfterGiveTheBitsOfTheVectorPass) {
  if (vector_isas().empty()) GTEST_SKIP() << "no AVX2 on this processor";
  for (VectorIsa isa : vector_isas()) {
    SCOPED_TRACE(name_of(isa));
    check(kernel_set(isa));
  }
}

// Both schemes' passes in the order a step runs them, on the bed from pair `begin` on (so that a
// run need not start on a whole vector): the implicit scheme's spring pass and three sweeps, two
// steps of a fused spring pass (the last step's finish, the dashpot forces kept, then
// extrapolated) and a sweep, and its finish; the explicit scheme's plain pass, two fused passes
// and its finish. Returns what the sweeps and the finishing passes summed, and the kept forces.
struct PassResults {
  double largest[5];
  FinishSums implicit_sums, explicit_sums;
  std::vector<float> before_n, before_t;
};
PassResults both_schemes(Bed& implicit_bed, Bed& explicit_bed, const KernelSet& kernels, std::size_t begin) {
  const ContactLawTable t = laws();
  PassResults r{};
  const std::size_t n = implicit_bed.pairs.size();
  Velocities start = implicit_bed.grains.vel;
  PairView v = PairView::of(implicit_bed.pairs, implicit_bed.grains, t, kDt, true);
  kernels.spring_pairs(v, begin, n);
  for (int k = 0; k < 3; ++k) r.largest[k] = kernels.sweep_pairs(v, begin, n);
  r.before_n.assign(n, 0.5f), r.before_t.assign(n, -0.25f);
  for (int step = 1; step < 3; ++step) {
    const Velocities step_start = implicit_bed.grains.vel;
    PairView fused = PairView::of(implicit_bed.pairs, implicit_bed.grains, t, kDt, true, step_start.data());
    fused.vel_before = start.data();
    fused.before_n = r.before_n.data(), fused.before_t = r.before_t.data();
    fused.extrapolate = step == 2;
    kernels.spring_pairs_fused(fused, begin, n, r.implicit_sums);
    r.largest[2 + step] = kernels.sweep_pairs(v, begin, n);
    start = step_start;
  }
  kernels.finish_pairs(v, begin, n, r.implicit_sums, implicit_bed.grains.vel.data(), start.data());
  for (int step = 0; step < 3; ++step) {
    const Velocities step_start = explicit_bed.grains.vel;
    PairView e = PairView::of(explicit_bed.pairs, explicit_bed.grains, t, kDt, false, step_start.data());
    if (step == 0) {
      kernels.explicit_pairs(e, begin, n);
    } else {
      kernels.explicit_pairs_fused(e, begin, n, r.explicit_sums);
    }
  }
  PairView e = PairView::of(explicit_bed.pairs, explicit_bed.grains, t, kDt, false);
  kernels.finish_pairs(e, begin, n, r.explicit_sums, explicit_bed.grains.vel.data(), nullptr);
  return r;
}

TEST(PairKernels, EveryVectorPassGivesTheScalarBits) {
  if (vector_isas().empty()) GTEST_SKIP() << "no AVX2 on this processor";
  for (VectorIsa isa : vector_isas()) {
    for (std::size_t begin : {std::size_t{0}, std::size_t{1}}) {
      SCOPED_TRACE(std::string(name_of(isa)) + " from pair " + std::to_string(begin));
      Bed si = make_bed(), se = make_bed(), vi = make_bed(), ve = make_bed();
      const PassResults s = both_schemes(si, se, kernel_set(VectorIsa::scalar), begin);
      const PassResults v = both_schemes(vi, ve, kernel_set(isa), begin);
      expect_same_bed(si, vi);
      expect_same_bed(se, ve);
      for (int k = 0; k < 5; ++k) EXPECT_EQ(s.largest[k], v.largest[k]);
      EXPECT_GT(s.largest[0], 0.0);
      EXPECT_GT(s.largest[4], 0.0);
      EXPECT_TRUE(same_bytes(s.before_n, v.before_n));
      EXPECT_TRUE(same_bytes(s.before_t, v.before_t));
      EXPECT_EQ(0, std::memcmp(&s.implicit_sums, &v.implicit_sums, sizeof(FinishSums)));
      EXPECT_GT(s.implicit_sums.total().dissipated(), 0.0);
      EXPECT_EQ(0, std::memcmp(&s.explicit_sums, &v.explicit_sums, sizeof(FinishSums)));
      EXPECT_GT(s.explicit_sums.total().dissipated(), 0.0);
      std::size_t touching = 0;
      for (std::uint8_t a : se.pairs.active) touching += a;
      EXPECT_GT(touching, 8u);
    }
  }
}

// The sweeps' record of what changed (PairView::seen): after a recorded sweep each pair of the bed
// is solved, and its grains (no grain is in two pairs) changed only by it. Then something else
// moves one grain of each pair in `moved` (as a wall contact's visit would, adding to its
// Velocity::moved), and a sweep that may leave blocks out visits only the blocks of kSkipBlock
// pairs from `begin` that hold such a pair. Returns the bed's dashpot forces before that sweep.
std::vector<double> sweep_after_moving(Bed& b, const KernelSet& kernels, std::size_t begin,
                                       const std::vector<std::size_t>& moved, std::vector<double>& seen) {
  const ContactLawTable t = laws();
  const std::size_t n = b.pairs.size();
  seen.assign(n, 0.0);
  PairView v = PairView::of(b.pairs, b.grains, t, kDt, true);
  kernels.spring_pairs(v, begin, n);
  v.seen = seen.data();
  kernels.sweep_pairs(v, begin, n);
  for (std::size_t q : moved) {
    Velocity& g = b.grains.vel[b.pairs.first[q]];
    g.vx += 1e-3;
    g.moved += 1e-3;
  }
  std::vector<double> before(b.pairs.dash_n.begin(), b.pairs.dash_n.end());
  v.skip_below = 1e-6;
  kernels.sweep_pairs(v, begin, n);
  return before;
}

TEST(PairKernels, SweepsLeaveOutTheBlocksWhoseGrainsNoOneMoved) {
  std::vector<VectorIsa> isas = vector_isas();
  isas.insert(isas.begin(), VectorIsa::scalar);
  // Pairs 2 and 21: the first block and the last, shorter one; pair 10: a middle block only.
  for (const std::vector<std::size_t>& moved : {std::vector<std::size_t>{2, 21}, std::vector<std::size_t>{10}}) {
    for (std::size_t begin : {std::size_t{0}, std::size_t{1}}) {
      Bed reference = make_bed();
      std::vector<double> reference_seen;
      sweep_after_moving(reference, kernel_set(VectorIsa::scalar), begin, moved, reference_seen);
      for (VectorIsa isa : isas) {
        SCOPED_TRACE(std::string(name_of(isa)) + " from pair " + std::to_string(begin) + ", " +
                     std::to_string(moved.size()) + " pairs moved");
        Bed b = make_bed();
        std::vector<double> seen;
        const std::vector<double> before = sweep_after_moving(b, kernel_set(isa), begin, moved, seen);
        for (std::size_t k = begin; k < b.pairs.size(); ++k) {
          if (!b.pairs.active[k]) continue;
          const std::size_t block = (k - begin) / kSkipBlock;
          const bool visited = std::any_of(moved.begin(), moved.end(),
                                           [&](std::size_t q) { return (q - begin) / kSkipBlock == block; });
          const bool changed = b.pairs.dash_n[k] != before[k];
          if (std::find(moved.begin(), moved.end(), k) != moved.end()) {
            EXPECT_TRUE(changed) << "pair " << k;
          }
          if (!visited) {
            EXPECT_FALSE(changed) << "pair " << k << " was visited";
          }
        }
        expect_same_bed(reference, b);
        EXPECT_TRUE(seen == reference_seen);
      }
    }
  }
}

}  // namespace
}  // namespace shearbox::test
