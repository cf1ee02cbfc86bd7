// The kernels of pair_kernels.hpp, four pairs at a time with AVX2, for processors without
// AVX-512. Every line repeats an operation of the scalar loops (pair_kernels.cpp,
// contact_solve.hpp) in the same order, with no fused multiply-add (the project builds with
// -ffp-contract=off), so each lane computes exactly the scalar result; the AVX-512 kernels
// (pair_kernels_avx512.cpp) do the same eight at a time, and this file follows their layout.
//
// AVX2 has no mask registers: a mask is a vector whose lanes are all ones or all zeros, and a
// masked store is a blend with the values in memory and a full store. That is safe because a
// kernel only ever writes whole blocks of four inside the run [begin, end) it was given, which
// no other thread touches during the pass.
#include <immintrin.h>

// GCC 12's own AVX2 headers trip its -W(maybe-)uninitialized (the gathers' undefined inputs).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif

#include <cstdint>
#include <cstring>

#include "engine/contact_solve.hpp"
#include "engine/pair_kernels.hpp"
#include "engine/pair_prefetch.hpp"

namespace shearbox {

static_assert(sizeof(Velocity) == 4 * sizeof(double), "velocities are read as 4 doubles a grain");
static_assert(sizeof(Position) == 2 * sizeof(double) && sizeof(InverseMass) == 2 * sizeof(double),
              "positions and inverse masses are read as 2 doubles a grain");
static_assert(sizeof(ContactLaw) == 5 * sizeof(double), "laws are gathered as 5 doubles a law");

namespace {

// Forced inline: GCC otherwise calls the bigger helpers (pair_geometry(), finish4()) and passes
// their vectors through memory (in.shear2d explicit: 11.1 s that way, 9.2 s inlined).
#define KERNEL SHEARBOX_AVX2 __attribute__((always_inline)) inline

using V4 = __m256d;

KERNEL V4 add(V4 a, V4 b) { return _mm256_add_pd(a, b); }
KERNEL V4 sub(V4 a, V4 b) { return _mm256_sub_pd(a, b); }
KERNEL V4 mul(V4 a, V4 b) { return _mm256_mul_pd(a, b); }
KERNEL V4 div(V4 a, V4 b) { return _mm256_div_pd(a, b); }
KERNEL V4 set1(double x) { return _mm256_set1_pd(x); }
KERNEL V4 load(const double* p) { return _mm256_loadu_pd(p); }
KERNEL void store(double* p, V4 x) { _mm256_storeu_pd(p, x); }
KERNEL V4 neg(V4 x) { return _mm256_xor_pd(x, set1(-0.0)); }
KERNEL V4 abs(V4 x) { return _mm256_andnot_pd(set1(-0.0), x); }

// A mask: all ones in the lanes it holds.
using M4 = __m256d;
KERNEL int bits(M4 m) { return _mm256_movemask_pd(m); }
KERNEL M4 both(M4 a, M4 b) { return _mm256_and_pd(a, b); }
KERNEL M4 but_not(M4 a, M4 b) { return _mm256_andnot_pd(b, a); }  // a and not b
KERNEL M4 none_of(M4 a) { return _mm256_xor_pd(a, _mm256_castsi256_pd(_mm256_set1_epi64x(-1))); }
template <int Predicate>
KERNEL M4 compare(V4 a, V4 b) {
  return _mm256_cmp_pd(a, b, Predicate);
}
// m ? b : a lane by lane (the AVX-512 kernels' _mm512_mask_blend_pd(m, a, b)).
KERNEL V4 blend(M4 m, V4 a, V4 b) { return _mm256_blendv_pd(a, b, m); }
// The lanes of m written, the others left as they are: a plain store when m holds all four (most
// blocks: the pairs touching lead each colour), else a blend with memory.
KERNEL void store_masked(double* p, M4 m, V4 x) {
  if (bits(m) == 0b1111)
    store(p, x);
  else
    store(p, blend(m, load(p), x));
}
// a + x in the lanes of m (the AVX-512 kernels' _mm512_mask_add_pd).
KERNEL V4 add_masked(M4 m, V4 a, V4 x) { return blend(m, a, add(a, x)); }
// std::max(a, b) is (a < b) ? b : a, which is not what vmaxpd returns for equal zeros or NaN.
KERNEL V4 std_max(V4 a, V4 b) { return blend(compare<_CMP_LT_OQ>(a, b), a, b); }
// std::copysign(magnitude, sign_of) for a non-negative magnitude.
KERNEL V4 copysign(V4 magnitude, V4 sign_of) {
  const V4 sign = set1(-0.0);
  return _mm256_or_pd(_mm256_andnot_pd(sign, magnitude), _mm256_and_pd(sign_of, sign));
}

// Flags are stored one byte (0 or 1) a contact; four of them are one 32-bit word, which BMI2's
// bit deposit and extract turn into mask bits and back.
constexpr std::uint32_t kLowBits = 0x01010101u;
KERNEL std::uint32_t load_bytes(const std::uint8_t* bytes4) {
  std::uint32_t bytes;
  std::memcpy(&bytes, bytes4, 4);
  return bytes;
}
KERNEL void store_bytes(std::uint8_t* bytes4, std::uint32_t bytes) { std::memcpy(bytes4, &bytes, 4); }
KERNEL std::uint32_t mask_bytes(M4 m) { return _pdep_u32(std::uint32_t(bits(m)), kLowBits); }
KERNEL M4 mask_of_bits(std::uint32_t b) {
  const __m256i lane = _mm256_set_epi64x(8, 4, 2, 1);
  return _mm256_castsi256_pd(_mm256_cmpeq_epi64(_mm256_and_si256(_mm256_set1_epi64x(b), lane), lane));
}
KERNEL M4 load_mask(const std::uint8_t* bytes4) { return mask_of_bits(_pext_u32(load_bytes(bytes4), kLowBits)); }

KERNEL __m128i load_u32(const std::uint32_t* p) {
  return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
}

// The first two doubles of four records `Stride` doubles long, at base + g[k] * Stride, read as
// pairs of doubles and de-interleaved (gathers are slow on the processors this file is for).
struct Pairs4 {
  V4 x, y;
};
template <int Stride>
KERNEL Pairs4 load_pairs(const double* base, const std::uint32_t* g) {
  auto at = [&](int k) { return _mm_loadu_pd(base + std::size_t(g[k]) * Stride); };
  const V4 even = _mm256_insertf128_pd(_mm256_castpd128_pd256(at(0)), at(2), 1);  // x0 y0 x2 y2
  const V4 odd = _mm256_insertf128_pd(_mm256_castpd128_pd256(at(1)), at(3), 1);   // x1 y1 x3 y3
  return {_mm256_unpacklo_pd(even, odd), _mm256_unpackhi_pd(even, odd)};
}
// Four doubles at base + g[k] * stride, by scalar loads.
KERNEL V4 load_scattered(const double* base, const std::uint32_t* g, std::size_t stride) {
  auto two = [&](int k) {
    return _mm_loadh_pd(_mm_load_sd(base + std::size_t(g[k]) * stride), base + std::size_t(g[k + 1]) * stride);
  };
  return _mm256_insertf128_pd(_mm256_castpd128_pd256(two(0)), two(2), 1);
}

// The velocities of four grains as vectors, each grain's record (Velocity: vx, vy, w, moved) read
// and written whole, one 32-byte access a grain, and transposed in registers (4 x 4): half the
// loads and stores of reading it as a pair of doubles and a double.
struct Velocities4 {
  V4 x, y, w, moved;
};
KERNEL Velocities4 load_velocities(const Velocity* vel, const std::uint32_t* g) {
  const V4 r0 = _mm256_loadu_pd(&vel[g[0]].vx), r1 = _mm256_loadu_pd(&vel[g[1]].vx);
  const V4 r2 = _mm256_loadu_pd(&vel[g[2]].vx), r3 = _mm256_loadu_pd(&vel[g[3]].vx);
  // x0 x1 w0 w1, y0 y1 m0 m1, and the same of grains 2 and 3.
  const V4 xw01 = _mm256_unpacklo_pd(r0, r1), ym01 = _mm256_unpackhi_pd(r0, r1);
  const V4 xw23 = _mm256_unpacklo_pd(r2, r3), ym23 = _mm256_unpackhi_pd(r2, r3);
  return {_mm256_permute2f128_pd(xw01, xw23, 0x20), _mm256_permute2f128_pd(ym01, ym23, 0x20),
          _mm256_permute2f128_pd(xw01, xw23, 0x31), _mm256_permute2f128_pd(ym01, ym23, 0x31)};
}
// The records of the lanes of m written back whole (the others: not written), as
// load_velocities() reads them.
KERNEL void store_velocities(Velocity* vel, const std::uint32_t* g, M4 m, const Velocities4& v) {
  const V4 xw01 = _mm256_permute2f128_pd(v.x, v.w, 0x20), xw23 = _mm256_permute2f128_pd(v.x, v.w, 0x31);
  const V4 ym01 = _mm256_permute2f128_pd(v.y, v.moved, 0x20), ym23 = _mm256_permute2f128_pd(v.y, v.moved, 0x31);
  const int lanes = bits(m);
  if (lanes & 1) _mm256_storeu_pd(&vel[g[0]].vx, _mm256_unpacklo_pd(xw01, ym01));
  if (lanes & 2) _mm256_storeu_pd(&vel[g[1]].vx, _mm256_unpackhi_pd(xw01, ym01));
  if (lanes & 4) _mm256_storeu_pd(&vel[g[2]].vx, _mm256_unpacklo_pd(xw23, ym23));
  if (lanes & 8) _mm256_storeu_pd(&vel[g[3]].vx, _mm256_unpackhi_pd(xw23, ym23));
}

// The laws of four pairs: broadcast when they share one (the usual case), gathered otherwise.
struct Laws4 {
  V4 kn, ks, eta_n, eta_s, mu;
};
KERNEL Laws4 laws_of(const PairView& p, std::size_t k) {
  const __m128i l = load_u32(p.law + k);
  const int first = _mm_cvtsi128_si32(l);
  if (_mm_movemask_epi8(_mm_cmpeq_epi32(l, _mm_set1_epi32(first))) == 0xffff) {
    const ContactLaw& c = p.laws[first];
    return {set1(c.kn), set1(c.ks), set1(c.eta_n), set1(c.eta_s), set1(c.mu)};
  }
  const __m128i l5 = _mm_add_epi32(_mm_slli_epi32(l, 2), l);  // 5 doubles a law
  const double* base = &p.laws->kn;
  return {_mm256_i32gather_pd(base, l5, 8), _mm256_i32gather_pd(base + 1, l5, 8), _mm256_i32gather_pd(base + 2, l5, 8),
          _mm256_i32gather_pd(base + 3, l5, 8), _mm256_i32gather_pd(base + 4, l5, 8)};
}

// The inverse masses and inertias of both sides of four pairs.
struct Inertia4 {
  V4 im, ii, jm, ji;
};
KERNEL Inertia4 load_inertia(const PairView& p, std::size_t n) {
  const Pairs4 i = load_pairs<2>(&p.inverse->mass, p.i + n), j = load_pairs<2>(&p.inverse->mass, p.j + n);
  return {i.x, i.y, j.x, j.y};
}

// apply_impulse(): dt * (-fn n + ft t) to i and its opposite to j.
KERNEL void add_impulse(Velocities4& i, Velocities4& j, V4 dt, V4 nx, V4 ny, V4 arm_i, V4 arm_j,
                                      const Inertia4& q, V4 fn, V4 ft) {
  const V4 px = mul(dt, sub(mul(neg(fn), nx), mul(ft, ny)));
  const V4 py = mul(dt, add(mul(neg(fn), ny), mul(ft, nx)));
  i.x = add(i.x, mul(px, q.im));
  i.y = add(i.y, mul(py, q.im));
  i.w = add(i.w, mul(mul(mul(dt, arm_i), ft), q.ii));
  j.x = sub(j.x, mul(px, q.jm));
  j.y = sub(j.y, mul(py, q.jm));
  j.w = add(j.w, mul(mul(mul(dt, arm_j), ft), q.ji));
}

// The impulses dt * (fn, ft) of the touching pairs (mask m) among the four from k, given their
// frame (nx, ny, arms) and inertias: added to the grains, or with p.log set written there, computed
// from -0.0 (see ImpulseLog).
KERNEL void apply_or_log4(const PairView& p, std::size_t k, M4 m, V4 nx, V4 ny, V4 arm_i, V4 arm_j, const Inertia4& q,
                          V4 fn, V4 ft) {
  const V4 dt = set1(p.dt);
  if (!p.log) {
    Velocities4 a = load_velocities(p.vel, p.i + k), b = load_velocities(p.vel, p.j + k);
    add_impulse(a, b, dt, nx, ny, arm_i, arm_j, q, fn, ft);
    store_velocities(p.vel, p.i + k, m, a);
    store_velocities(p.vel, p.j + k, m, b);
    return;
  }
  const V4 z = set1(-0.0);
  Velocities4 a{z, z, z, z}, b{z, z, z, z};
  add_impulse(a, b, dt, nx, ny, arm_i, arm_j, q, fn, ft);
  const ImpulseLog& log = *p.log;
  const std::size_t e = k - log.origin;  // all four lanes: those apart are never read
  store(log.ix + e, a.x), store(log.iy + e, a.y), store(log.iw + e, a.w);
  store(log.jx + e, b.x), store(log.jy + e, b.y), store(log.jw + e, b.w);
}

// pair_geometry() of pair_kernels.cpp for four pairs, given their laws and stretches: marks them
// active or apart, and for those touching (mask m) stores their frame and springs.
struct Geometry4 {
  M4 m;
  V4 nx, ny, arm_i, arm_j, spring_n, spring_t;
  Inertia4 q;
};
KERNEL Geometry4 pair_geometry(const PairView& p, std::size_t k, const Laws4& law, V4 xi) {
  const V4 zero = _mm256_setzero_pd(), one = set1(1.0), half = set1(0.5);
  Geometry4 g{};
  const Pairs4 pi = load_pairs<2>(&p.pos->x, p.i + k), pj = load_pairs<2>(&p.pos->x, p.j + k);
  const V4 dx = sub(pj.x, pi.x), dy = sub(pj.y, pi.y);
  const V4 d = _mm256_sqrt_pd(add(mul(dx, dx), mul(dy, dy)));
  const V4 ri = load_scattered(p.radius, p.i + k, 1), rj = load_scattered(p.radius, p.j + k, 1);
  const V4 delta = sub(add(ri, rj), d);
  g.m = compare<_CMP_NLE_UQ>(delta, zero);  // not (delta <= 0): touching
  const M4 apart = none_of(g.m);
  const std::uint32_t touching = mask_bytes(g.m);
  store_bytes(p.active + k, touching);
  store_bytes(p.sliding + k, load_bytes(p.sliding + k) & touching);  // apart: no slider
  if (bits(apart)) {  // a blend with memory costs three instructions even where no lane is written
    store_masked(p.dash_n + k, apart, zero);
    store_masked(p.dash_t + k, apart, zero);
  }
  if (bits(g.m) == 0) return g;
  const M4 separated = compare<_CMP_GT_OQ>(d, zero);
  g.nx = blend(separated, one, div(dx, d));
  g.ny = blend(separated, zero, div(dy, d));
  g.arm_i = sub(ri, mul(half, delta));
  g.arm_j = sub(rj, mul(half, delta));
  g.q = load_inertia(p, k);
  g.spring_n = mul(law.kn, delta);
  g.spring_t = mul(neg(law.ks), xi);
  store_masked(p.nx + k, g.m, g.nx);
  store_masked(p.ny + k, g.m, g.ny);
  store_masked(p.arm_i + k, g.m, g.arm_i);
  store_masked(p.arm_j + k, g.m, g.arm_j);
  store_masked(p.spring_n + k, g.m, g.spring_n);
  store_masked(p.spring_t + k, g.m, g.spring_t);
  return g;
}

// relative(): the approach and slide velocities of four pairs.
struct Relative4 {
  V4 approach, slide;
};
KERNEL Relative4 relative4(const Velocities4& a, const Velocities4& b, V4 nx, V4 ny, V4 arm_i, V4 arm_j) {
  const V4 dvx = sub(a.x, b.x), dvy = sub(a.y, b.y);
  return {add(mul(dvx, nx), mul(dvy, ny)), add(add(add(mul(neg(dvx), ny), mul(dvy, nx)), mul(a.w, arm_i)), mul(b.w, arm_j))};
}

// spring_pairs_scalar() for the four pairs from k, given their laws and stretches.
KERNEL void springs4(const PairView& p, std::size_t k, const Laws4& law, V4 xi) {
  const V4 dt = set1(p.dt), zero = _mm256_setzero_pd(), one = set1(1.0);
  const Geometry4 g = pair_geometry(p, k, law, xi);
  const M4 m = g.m;
  if (bits(m) == 0) return;
  const Inertia4& q = g.q;
  const V4 w_n = add(q.im, q.jm);
  const V4 w_t = add(add(w_n, mul(mul(g.arm_i, g.arm_i), q.ii)), mul(mul(g.arm_j, g.arm_j), q.ji));
  // implicit_gains()
  store_masked(p.gain_n + k, m, div(one, add(one, mul(mul(dt, law.eta_n), w_n))));
  store_masked(p.gain_t + k, m, div(one, add(one, mul(mul(dt, law.eta_s), w_t))));
  V4 dn = zero, dt0 = zero;
  if (p.warm_start) {
    dn = load(p.dash_n + k);
    dt0 = load(p.dash_t + k);
  } else {
    store_masked(p.dash_n + k, m, zero);
    store_masked(p.dash_t + k, m, zero);
  }
  apply_or_log4(p, k, m, g.nx, g.ny, g.arm_i, g.arm_j, q, add(g.spring_n, dn), add(g.spring_t, dt0));
}

// explicit_pair() of pair_kernels.cpp for the four pairs from k, given their laws, stretches and
// starting velocities (both sides).
KERNEL void explicit4(const PairView& p, std::size_t k, const Laws4& law,
                                                                   V4 xi, const Velocities4& start_i,
                                                                   const Velocities4& start_j) {
  const V4 zero = _mm256_setzero_pd();
  const Geometry4 g = pair_geometry(p, k, law, xi);
  const M4 m = g.m;
  if (bits(m) == 0) return;
  // explicit_dashpots() at the step's starting velocities
  const Relative4 u = relative4(start_i, start_j, g.nx, g.ny, g.arm_i, g.arm_j);
  store_masked(p.start_approach + k, m, u.approach);
  store_masked(p.start_slide + k, m, u.slide);
  V4 dash_n = mul(law.eta_n, u.approach);
  const M4 pulls = compare<_CMP_LT_OQ>(add(g.spring_n, dash_n), zero);
  dash_n = blend(pulls, dash_n, neg(g.spring_n));
  const V4 fn = add(g.spring_n, dash_n);
  V4 ft = sub(g.spring_t, mul(law.eta_s, u.slide));
  const V4 cap = mul(law.mu, fn);
  const M4 slides = compare<_CMP_GT_OQ>(abs(ft), cap);
  ft = blend(slides, ft, copysign(cap, ft));
  const V4 dash_t = sub(ft, g.spring_t);
  store_masked(p.dash_n + k, m, dash_n);
  store_masked(p.dash_t + k, m, dash_t);
  store_bytes(p.sliding + k, mask_bytes(both(slides, m)));  // the lanes apart are 0 already
  apply_or_log4(p, k, m, g.nx, g.ny, g.arm_i, g.arm_j, g.q, add(g.spring_n, dash_n), add(g.spring_t, dash_t));
}

// Four of FinishSums' eight lanes, as vectors: a run's blocks of four alternate between the low
// half (lanes 0-3) and the high half (4-7), so that contact k adds to lane (k - origin) % 8 as in
// the scalar loop.
struct Sums4 {
  V4 normal, tangential, slip, opening;
};
struct LaneSums {
  Sums4 low, high;
};
// (Lambdas would not carry the target attribute: these are functions.)
KERNEL Sums4 load_half(const FinishSums& s, int at) {
  return {load(s.normal + at), load(s.tangential + at), load(s.slip + at), load(s.opening + at)};
}
KERNEL void store_half(FinishSums& s, int at, const Sums4& h) {
  store(s.normal + at, h.normal), store(s.tangential + at, h.tangential);
  store(s.slip + at, h.slip), store(s.opening + at, h.opening);
}
KERNEL LaneSums load_sums(const FinishSums& s) { return {load_half(s, 0), load_half(s, 4)}; }
KERNEL void store_sums(FinishSums& s, const LaneSums& v) {
  store_half(s, 0, v.low);
  store_half(s, 4, v.high);
}

// finish_pair() of pair_kernels.cpp for the four pairs from k, given their laws and end
// velocities (both sides); returns their new stretches.
KERNEL V4 finish4(const PairView& p, std::size_t k, const Laws4& law, Sums4& sums,
                                const Velocities4& end_i, const Velocities4& end_j, const Velocity* start_vel) {
  const V4 dt = set1(p.dt), zero = _mm256_setzero_pd(), half = set1(0.5);
  const M4 m = load_mask(p.active + k), sliding = load_mask(p.sliding + k);
  const V4 xi_old = load(p.xi + k);
  // Apart: the stretch's energy is lost.
  const M4 opened = but_not(compare<_CMP_NEQ_UQ>(xi_old, zero), m);
  const V4 kept = blend(opened, xi_old, zero);  // a lane apart keeps its stretch, or 0 once opened
  if (bits(opened))  // seldom: a contact opens once in its life
    sums.opening = add_masked(opened, sums.opening, mul(mul(mul(half, law.ks), xi_old), xi_old));
  if (bits(m) == 0) {
    if (bits(opened)) store(p.xi + k, kept);
    return kept;
  }
  const V4 nx = load(p.nx + k), ny = load(p.ny + k);
  const V4 arm_i = load(p.arm_i + k), arm_j = load(p.arm_j + k);
  const Relative4 u_new = relative4(end_i, end_j, nx, ny, arm_i, arm_j);
  const Relative4 u_old =
      start_vel ? relative4(load_velocities(start_vel, p.i + k), load_velocities(start_vel, p.j + k), nx, ny, arm_i, arm_j)
                : Relative4{load(p.start_approach + k), load(p.start_slide + k)};
  const V4 approach = mul(half, add(u_new.approach, u_old.approach));
  const V4 slide = mul(half, add(u_new.slide, u_old.slide));
  const V4 dash_n = load(p.dash_n + k), dash_t = load(p.dash_t + k);
  const V4 ft = add(load(p.spring_t + k), dash_t);
  sums.normal = add_masked(m, sums.normal, mul(mul(dt, dash_n), approach));
  V4 xi = add(xi_old, mul(dt, u_new.slide));
  const M4 slides = both(m, sliding), holds = but_not(m, sliding);
  if (bits(slides)) {
    const M4 springy = compare<_CMP_GT_OQ>(law.ks, zero);
    const V4 reset = add(div(neg(add(ft, mul(law.eta_s, u_new.slide))), law.ks), mul(dt, u_new.slide));
    xi = blend(slides, xi, blend(springy, zero, reset));
    const V4 loss = sub(mul(mul(neg(dt), ft), slide), mul(mul(half, law.ks), sub(mul(xi, xi), mul(xi_old, xi_old))));
    sums.slip = add_masked(slides, sums.slip, loss);
  }
  sums.tangential = add_masked(holds, sums.tangential, mul(mul(neg(dt), dash_t), slide));
  // All four lanes: those apart get what they hold already, or 0 where they opened.
  const V4 xi_new = blend(m, kept, xi);
  store(p.xi + k, xi_new);
  return xi_new;
}

// The fused pass for the four pairs from k: the last step's end velocities are this step's
// starting ones, read once for both halves.
KERNEL void fused4(const PairView& p, std::size_t k, Sums4& sums) {
  const Laws4 law = laws_of(p, k);
  const Velocities4 a = load_velocities(p.vel_start, p.i + k), b = load_velocities(p.vel_start, p.j + k);
  const V4 xi = finish4(p, k, law, sums, a, b, nullptr);
  explicit4(p, k, law, xi, a, b);
}

// keep_dashpots() of pair_kernels.cpp for one of the two forces of the four pairs from k
// (extrapolated_guess() lane by lane).
KERNEL void keep_dashpots4(double* dash, float* before, bool extrapolate) {
  const V4 d = load(dash);
  if (extrapolate) {
    const V4 change = sub(d, _mm256_cvtps_pd(_mm_loadu_ps(before)));
    store(dash, add_masked(compare<_CMP_LT_OQ>(abs(change), mul(set1(0.5), abs(d))), d, change));
  }
  _mm_storeu_ps(before, _mm256_cvtpd_ps(d));
}

// The implicit scheme's fused spring pass for the four pairs from k: the last step's finish (its
// end velocities are this step's starting ones), the dashpot forces kept, this step's springs.
KERNEL void fused_springs4(const PairView& p, std::size_t k, Sums4& sums) {
  const Laws4 law = laws_of(p, k);
  const V4 xi = finish4(p, k, law, sums, load_velocities(p.vel_start, p.i + k), load_velocities(p.vel_start, p.j + k),
                        p.vel_before);
  if (p.before_n) {
    keep_dashpots4(p.dash_n + k, p.before_n + k, p.extrapolate);
    keep_dashpots4(p.dash_t + k, p.before_t + k, p.extrapolate);
  }
  springs4(p, k, law, xi);
}

KERNEL void spring_block(const PairView& p, std::size_t k) { springs4(p, k, laws_of(p, k), load(p.xi + k)); }

KERNEL void explicit_block(const PairView& p, std::size_t k) {
  explicit4(p, k, laws_of(p, k), load(p.xi + k), load_velocities(p.vel_start, p.i + k),
            load_velocities(p.vel_start, p.j + k));
}

KERNEL void finish_block(const PairView& p, std::size_t k, Sums4& sums, const Velocity* end_vel,
                                       const Velocity* start_vel) {
  finish4(p, k, laws_of(p, k), sums, load_velocities(end_vel, p.i + k), load_velocities(end_vel, p.j + k), start_vel);
}

// One visit of the four pairs from n (solve_contact()); folds their velocity changes into largest.
// block_unchanged() for the four pairs from n: whether the active ones may be left out.
KERNEL bool unchanged4(const PairView& p, std::size_t n) {
  const M4 m = load_mask(p.active + n);
  const V4 moved_i = load_scattered(&p.vel->moved, p.i + n, 4), moved_j = load_scattered(&p.vel->moved, p.j + n, 4);
  const V4 since = sub(add(moved_i, moved_j), load(p.seen + n));
  return (bits(both(m, compare<_CMP_LT_OQ>(since, set1(p.skip_below)))) == bits(m));
}

KERNEL void sweep4(const PairView& p, std::size_t n, V4& largest) {
  const V4 dt = set1(p.dt), zero = _mm256_setzero_pd();
  const M4 m = load_mask(p.active + n);
  if (bits(m) == 0) return;
  Velocities4 a = load_velocities(p.vel, p.i + n), b = load_velocities(p.vel, p.j + n);
  const Inertia4 q = load_inertia(p, n);
  const Laws4 law = laws_of(p, n);
  const V4 nx = load(p.nx + n), ny = load(p.ny + n);
  const V4 arm_i = load(p.arm_i + n), arm_j = load(p.arm_j + n);
  const V4 spring_n = load(p.spring_n + n), spring_t = load(p.spring_t + n);
  const V4 gain_n = load(p.gain_n + n), gain_t = load(p.gain_t + n);
  // As the spring pass found them (the same bits), not kept a step.
  const V4 w_n = add(q.im, q.jm);
  const V4 w_t = add(add(w_n, mul(mul(arm_i, arm_i), q.ii)), mul(mul(arm_j, arm_j), q.ji));
  const V4 dn0 = load(p.dash_n + n), dt0 = load(p.dash_t + n);
  const Relative4 u = relative4(a, b, nx, ny, arm_i, arm_j);
  // solve_contact()
  V4 dash_n = add(dn0, mul(sub(mul(law.eta_n, u.approach), dn0), gain_n));
  const M4 pulls = compare<_CMP_LT_OQ>(add(spring_n, dash_n), zero);
  dash_n = blend(pulls, dash_n, neg(spring_n));
  const V4 fn = add(spring_n, dash_n);
  V4 dash_t = add(dt0, mul(sub(mul(neg(law.eta_s), u.slide), dt0), gain_t));
  const V4 ft = add(spring_t, dash_t);
  const V4 cap = mul(law.mu, fn);
  const M4 slides = compare<_CMP_GT_OQ>(abs(ft), cap);
  dash_t = blend(slides, dash_t, sub(copysign(cap, ft), spring_t));
  const V4 d_n = sub(dash_n, dn0), d_t = sub(dash_t, dt0);
  store_masked(p.dash_n + n, m, dash_n);
  store_masked(p.dash_t + n, m, dash_t);
  store_bytes(p.sliding + n, (load_bytes(p.sliding + n) & mask_bytes(none_of(m))) | mask_bytes(both(slides, m)));
  add_impulse(a, b, dt, nx, ny, arm_i, arm_j, q, d_n, d_t);
  if (p.seen) {  // record_visit()
    const V4 px = mul(dt, sub(mul(neg(d_n), nx), mul(d_t, ny)));
    const V4 py = mul(dt, add(mul(neg(d_n), ny), mul(d_t, nx)));
    const V4 size = add(add(abs(px), abs(py)), mul(set1(2.0), abs(mul(dt, d_t))));
    a.moved = add(a.moved, mul(q.im, size));
    b.moved = add(b.moved, mul(q.jm, size));
    store_masked(p.seen + n, m, add(a.moved, b.moved));
  }
  store_velocities(p.vel, p.i + n, m, a);
  store_velocities(p.vel, p.j + n, m, b);
  const V4 change = mul(dt, std_max(mul(abs(d_n), w_n), mul(abs(d_t), w_t)));
  largest = blend(m, largest, std_max(largest, change));
}

#undef KERNEL

}  // namespace

// Each pass takes blocks of eight (two of four, for the prefetch and the energy lanes), then one
// block of four, and leaves the rest to the scalar loop.
SHEARBOX_AVX2 void spring_pairs_avx2(const PairView& p, std::size_t begin, std::size_t end) {
  std::size_t k = begin;
  for (; k + 8 <= end; k += 8) {
    if (p.prefetch) prefetch_geometry_pass(p, k, p.gain_n, p.gain_t);
    spring_block(p, k);
    spring_block(p, k + 4);
  }
  if (k + 4 <= end) spring_block(p, k), k += 4;
  spring_pairs_scalar(p, k, end);
}

SHEARBOX_AVX2 void spring_pairs_fused_avx2(const PairView& p, std::size_t begin, std::size_t end, FinishSums& sums) {
  LaneSums lanes = load_sums(sums);
  std::size_t k = begin;
  for (; k + 8 <= end; k += 8) {
    if (p.prefetch) prefetch_geometry_pass(p, k, p.gain_n, p.gain_t);
    fused_springs4(p, k, lanes.low);
    fused_springs4(p, k + 4, lanes.high);
  }
  if (k + 4 <= end) fused_springs4(p, k, lanes.low), k += 4;
  store_sums(sums, lanes);
  spring_pairs_fused_scalar(p, k, end, begin, sums);
}

SHEARBOX_AVX2 void explicit_pairs_avx2(const PairView& p, std::size_t begin, std::size_t end) {
  std::size_t k = begin;
  for (; k + 8 <= end; k += 8) {
    if (p.prefetch) prefetch_geometry_pass(p, k, p.start_approach, p.start_slide);
    explicit_block(p, k);
    explicit_block(p, k + 4);
  }
  if (k + 4 <= end) explicit_block(p, k), k += 4;
  explicit_pairs_scalar(p, k, end);
}

SHEARBOX_AVX2 void explicit_pairs_fused_avx2(const PairView& p, std::size_t begin, std::size_t end, FinishSums& sums) {
  LaneSums lanes = load_sums(sums);
  std::size_t k = begin;
  for (; k + 8 <= end; k += 8) {
    if (p.prefetch) prefetch_geometry_pass(p, k, p.start_approach, p.start_slide);
    fused4(p, k, lanes.low);
    fused4(p, k + 4, lanes.high);
  }
  if (k + 4 <= end) fused4(p, k, lanes.low), k += 4;
  store_sums(sums, lanes);
  explicit_pairs_fused_scalar(p, k, end, begin, sums);
}

// A block left out (PairView::seen) is eight pairs, two of four here; the last, shorter block is
// decided as a whole, before any of its pairs is visited.
SHEARBOX_AVX2 double sweep_pairs_avx2(const PairView& p, std::size_t begin, std::size_t end) {
  static_assert(kSkipBlock == 8, "a block left out is two vectors of pairs");
  const bool skipping = p.seen && p.skip_below > 0.0;
  V4 largest = _mm256_setzero_pd();
  std::size_t n = begin;
  for (; n + 8 <= end; n += 8) {
    if (p.prefetch) prefetch_sweep(p, n);
    if (skipping && unchanged4(p, n) && unchanged4(p, n + 4)) continue;
    sweep4(p, n, largest);
    sweep4(p, n + 4, largest);
  }
  PairView rest = p;
  if (skipping && n < end) {
    if (block_unchanged(p, n, end)) n = end;
    rest.skip_below = 0.0;  // decided
  }
  if (n + 4 <= end) sweep4(rest, n, largest), n += 4;
  alignas(32) double lanes[4];
  store(lanes, largest);
  double result = sweep_pairs_scalar(rest, n, end);
  for (double x : lanes) result = std::max(result, x);
  return result;
}

SHEARBOX_AVX2 void finish_pairs_avx2(const PairView& p, std::size_t begin, std::size_t end, FinishSums& sums,
                                     const Velocity* end_vel, const Velocity* start_vel) {
  LaneSums lanes = load_sums(sums);
  std::size_t k = begin;
  for (; k + 8 <= end; k += 8) {
    if (p.prefetch) prefetch_finish(p, k);
    finish_block(p, k, lanes.low, end_vel, start_vel);
    finish_block(p, k + 4, lanes.high, end_vel, start_vel);
  }
  if (k + 4 <= end) finish_block(p, k, lanes.low, end_vel, start_vel), k += 4;
  store_sums(sums, lanes);
  finish_pairs_scalar(p, k, end, begin, sums, end_vel, start_vel);
}

}  // namespace shearbox
