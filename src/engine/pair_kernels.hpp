#pragma once
// The hot loops of a step over a run of one colour's grain pairs: the implicit scheme's spring
// pass (contact geometry at x_n, springs and warm-started dashpot forces as impulses) and its
// Gauss-Seidel sweep of the dashpots; the explicit scheme's one pass; and the finishing pass of
// both, which the spring pass and the explicit pass also do first, folded in, when the last step
// left it to them. No grain appears twice
// in a colour, so the pairs of a run are independent and may be handled eight or four at a time;
// the vector kernels (AVX-512 eight at a time, AVX2 four, the widest the processor has; see
// KernelSet) repeat the scalar arithmetic of contact_solve.hpp operation for operation and give
// the same bits.
#include <cstddef>
#include <cstdint>

#include "engine/contact_law.hpp"
#include "engine/contacts.hpp"
#include "engine/energy.hpp"
#include "engine/grains.hpp"
#include "engine/vector_isa.hpp"

namespace shearbox {

// The velocity changes the explicit pass or the spring pass would add to each pair's two grains,
// kept pair by pair (pair k is entry k - origin) so that each thread may add those of its own
// grains later, in the pairs' order: the same additions in the same order as adding them at
// once, hence the same bits.
// Each change is computed from -0.0, the value z for which z + x is exactly x for every x, and the
// change subtracted from j is kept negated (v - a is v + (-a), exactly).
struct ImpulseLog {
  double *ix, *iy, *iw, *jx, *jy, *jw;  // m/s, m/s, rad/s for grain i, then for grain j
  std::size_t origin;
};

// From this many candidates on, the vector kernels prefetch the arrays they stream: a list of
// 2^18 candidates (about 90 000 grains) streams some 45 MB a pass, beyond the last-level cache,
// from memory. Below it the prefetches only cost (6 % at 3 000 grains, docs/performance.md item 31).
inline constexpr std::size_t kPrefetchPairs = std::size_t(1) << 18;

// Raw views of the arrays the kernels read and write.
struct PairView {
  const std::uint32_t* i;
  const std::uint32_t* j;
  double *nx, *ny, *arm_i, *arm_j;
  double *spring_n, *spring_t, *gain_n, *gain_t;
  double* dash_n;
  double* dash_t;
  double* xi;
  const std::uint32_t* law;  // each pair's law, set when the list is built
  std::uint8_t* active;
  std::uint8_t* sliding;
  const Position* pos;
  Velocity* vel;
  const Velocity* vel_start;  // velocities at the step's start, before gravity (explicit scheme)
  // The implicit scheme's fused spring pass: the starting velocities of the step it finishes (its
  // end velocities are vel_start), and, when set, where each pair's dashpot forces are kept for
  // the next step's warm start (extrapolate: this step starts from the extrapolated guess).
  const Velocity* vel_before = nullptr;
  float* before_n = nullptr;
  float* before_t = nullptr;
  bool extrapolate = false;
  // The explicit scheme keeps each contact's relative velocity at the step's start (the
  // finishing pass needs it) in the arrays where the implicit scheme keeps its gains.
  double* start_approach;
  double* start_slide;
  const double* radius;
  const InverseMass* inverse;
  const ContactLaw* laws;
  double dt;
  bool warm_start;          // keep the last step's dashpot forces as the first guess
  // Set: the explicit passes and the spring passes write each touching pair's velocity changes
  // here instead of adding them to vel (the grains' velocities are then not written).
  const ImpulseLog* log = nullptr;
  bool prefetch = false;  // the list has kPrefetchPairs candidates or more
  // The sweeps' record of what changed (IntegratorSettings::skip_unchanged): set, each visit adds
  // its impulse's size to both grains' Velocity::moved and keeps their sum in seen, and a block of
  // kSkipBlock pairs whose grains' moved have grown by less than skip_below since is left out
  // (skip_below <= 0: none is).
  double* seen = nullptr;
  double skip_below = 0.0;

  static PairView of(ContactSet& pairs, Grains& grains, const ContactLawTable& laws, double dt, bool warm_start,
                     const Velocity* vel_start = nullptr);
};

// The spring pass over [begin, end): every candidate's geometry (a candidate apart gets no
// force and loses its dashpot forces), then each contact's springs and first-guess dashpot
// forces applied as impulses (with p.log set, written to the log).
void spring_pairs_scalar(const PairView& p, std::size_t begin, std::size_t end);
void spring_pairs_avx512(const PairView& p, std::size_t begin, std::size_t end);
void spring_pairs_avx2(const PairView& p, std::size_t begin, std::size_t end);

// The explicit scheme's one pass over [begin, end): geometry, springs and the dashpots at the
// step's starting velocities (vel_start), capped as the contact law says, applied as one impulse.
// Keeps the starting relative velocities (start_approach, start_slide) for the finishing pass.
// With p.log set, the impulses go to the log instead of the grains.
void explicit_pairs_scalar(const PairView& p, std::size_t begin, std::size_t end);
void explicit_pairs_avx512(const PairView& p, std::size_t begin, std::size_t end);
void explicit_pairs_avx2(const PairView& p, std::size_t begin, std::size_t end);

// One visit of every active pair in [begin, end); returns the largest velocity change, m/s. With
// p.seen set, the pairs go in blocks of kSkipBlock from begin (the last one shorter), and a block
// is left out when block_unchanged() says so: the unit is the same for every kernel, so that all
// give the same bits.
constexpr std::size_t kSkipBlock = 8;
double sweep_pairs_scalar(const PairView& p, std::size_t begin, std::size_t end);
double sweep_pairs_avx512(const PairView& p, std::size_t begin, std::size_t end);
double sweep_pairs_avx2(const PairView& p, std::size_t begin, std::size_t end);
bool block_unchanged(const PairView& p, std::size_t begin, std::size_t end);

// The energy terms of the finishing pass, lane by lane: contact k of a run that starts at
// `origin` adds to lane (k - origin) % 8, and the lanes are added in order at the end. So the
// vector kernels, which take eight contacts at a time (or two blocks of four), and the scalar loop
// give the same bits.
// A cache line to itself: two threads add to the sums of their own groups at once.
struct alignas(64) FinishSums {
  double normal[8] = {}, tangential[8] = {}, slip[8] = {}, opening[8] = {};
  EnergyLedger total() const;
};

// The finishing pass over the pairs [begin, end) (World::finish_contact() for a wall contact):
// each contact's new tangential stretch from the step's end velocities `end_vel` and its energy
// terms with the relative velocities averaged over the step, so that dKE = dt F.v_mean; the
// starting ones come from `start_vel`, or when that is null from what the explicit pass kept. A
// candidate that stopped touching loses the spring energy its stretch held. The sums add to
// `sums` (a run starts at lane 0).
void finish_pairs_scalar(const PairView& p, std::size_t begin, std::size_t end, std::size_t origin, FinishSums& sums,
                         const Velocity* end_vel, const Velocity* start_vel);
void finish_pairs_avx512(const PairView& p, std::size_t begin, std::size_t end, FinishSums& sums,
                         const Velocity* end_vel, const Velocity* start_vel);
void finish_pairs_avx2(const PairView& p, std::size_t begin, std::size_t end, FinishSums& sums,
                       const Velocity* end_vel, const Velocity* start_vel);

// The explicit scheme with the last step's finishing pass folded in: for each contact of
// [begin, end), first the finish of the last step (its end velocities are this step's starting
// ones, vel_start), then this step's pass. The same bits as finish_pairs_* then explicit_pairs_*,
// with one visit of each contact instead of two.
void explicit_pairs_fused_scalar(const PairView& p, std::size_t begin, std::size_t end, std::size_t origin,
                                 FinishSums& sums);
void explicit_pairs_fused_avx512(const PairView& p, std::size_t begin, std::size_t end, FinishSums& sums);
void explicit_pairs_fused_avx2(const PairView& p, std::size_t begin, std::size_t end, FinishSums& sums);

// The implicit scheme's spring pass with the last step's finishing pass folded in: for each pair
// of [begin, end), first the finish of the last step (end velocities vel_start, starting ones
// vel_before), then, with before_n set, its dashpot forces kept and (extrapolate) replaced by the
// extrapolated guess (World::extrapolate_dashpots()), then this step's spring pass. The same bits
// as finish_pairs_*, the extrapolation and spring_pairs_* one after the other, in one visit.
void spring_pairs_fused_scalar(const PairView& p, std::size_t begin, std::size_t end, std::size_t origin,
                               FinishSums& sums);
void spring_pairs_fused_avx512(const PairView& p, std::size_t begin, std::size_t end, FinishSums& sums);
void spring_pairs_fused_avx2(const PairView& p, std::size_t begin, std::size_t end, FinishSums& sums);

}  // namespace shearbox
