// The kernels of pair_kernels.hpp, eight pairs at a time with AVX-512. Every line repeats an
// operation of the scalar loops (pair_kernels.cpp, contact_solve.hpp) in the same order, with no
// fused multiply-add (the project builds with -ffp-contract=off), so each lane computes exactly
// the scalar result. The functions carry their own target attribute: the rest of the program
// stays portable, and avx512_available() decides at run time whether they may be called.
#include <immintrin.h>

// GCC 12's own AVX-512 headers trip its -W(maybe-)uninitialized (their _mm512_undefined_* inputs).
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

SHEARBOX_AVX512 inline __m512d neg(__m512d x) { return _mm512_xor_pd(x, _mm512_set1_pd(-0.0)); }
SHEARBOX_AVX512 inline __m512d abs(__m512d x) { return _mm512_andnot_pd(_mm512_set1_pd(-0.0), x); }
// std::max(a, b) is (a < b) ? b : a, which is not what vmaxpd returns for equal zeros or NaN.
SHEARBOX_AVX512 inline __m512d std_max(__m512d a, __m512d b) {
  return _mm512_mask_blend_pd(_mm512_cmp_pd_mask(a, b, _CMP_LT_OQ), a, b);
}
SHEARBOX_AVX512 inline __m512d gather(__mmask8 m, __m256i index, const double* base) {
  return _mm512_mask_i32gather_pd(_mm512_setzero_pd(), m, index, base, 8);
}
SHEARBOX_AVX512 inline __m256i load_u32(const std::uint32_t* p) {
  return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
}
// Flags are stored one byte (0 or 1) a contact; eight of them are one 64-bit word, which BMI2's
// bit deposit and extract turn into a mask and back.
constexpr std::uint64_t kLowBits = 0x0101010101010101ull;
SHEARBOX_AVX512 inline std::uint64_t load_bytes(const std::uint8_t* bytes8) {
  std::uint64_t bytes;
  std::memcpy(&bytes, bytes8, 8);
  return bytes;
}
SHEARBOX_AVX512 inline void store_bytes(std::uint8_t* bytes8, std::uint64_t bytes) { std::memcpy(bytes8, &bytes, 8); }
SHEARBOX_AVX512 inline std::uint64_t mask_bytes(__mmask8 m) { return _pdep_u64(m, kLowBits); }
SHEARBOX_AVX512 inline __mmask8 load_mask(const std::uint8_t* bytes8) {
  return static_cast<__mmask8>(_pext_u64(load_bytes(bytes8), kLowBits));
}

// Gathers are slow on some processors and scatters slower, so the grains' records are read with
// plain loads (a position or an inverse mass as a pair of doubles, a velocity whole) and
// de-interleaved in registers, and written back with plain stores.
SHEARBOX_AVX512 inline __m512d pack4(const double* a, const double* b, const double* c, const double* d) {
  const __m256d ab = _mm256_insertf128_pd(_mm256_zextpd128_pd256(_mm_loadu_pd(a)), _mm_loadu_pd(b), 1);
  const __m256d cd = _mm256_insertf128_pd(_mm256_zextpd128_pd256(_mm_loadu_pd(c)), _mm_loadu_pd(d), 1);
  return _mm512_insertf64x4(_mm512_zextpd256_pd512(ab), cd, 1);
}

// The first two doubles of eight records `Stride` doubles long, at base + g[k] * Stride.
struct Pairs8 {
  __m512d x, y;
};
template <int Stride>
SHEARBOX_AVX512 inline Pairs8 load_pairs(const double* base, const std::uint32_t* g) {
  auto at = [&](int k) { return base + std::size_t(g[k]) * Stride; };
  const __m512d lo = pack4(at(0), at(1), at(2), at(3)), hi = pack4(at(4), at(5), at(6), at(7));
  const __m512i even = _mm512_set_epi64(14, 12, 10, 8, 6, 4, 2, 0), odd = _mm512_set_epi64(15, 13, 11, 9, 7, 5, 3, 1);
  return {_mm512_permutex2var_pd(lo, even, hi), _mm512_permutex2var_pd(lo, odd, hi)};
}

// The velocities of eight grains as vectors, each grain's record (Velocity: vx, vy, w, moved) read
// and written whole, one 32-byte access a grain, and transposed in registers: half the loads and
// stores of reading it as a pair of doubles and a double.
struct Velocities8 {
  __m512d x, y, w, moved;
};
// Eight records as they are stored, two to a vector: a = (g0, g2), b = (g1, g3), c = (g4, g6),
// d = (g5, g7), so that unpacking a with b and c with d, then taking 128-bit lanes, puts each field
// in grain order.
struct Records8 {
  __m512d a, b, c, d;
};
SHEARBOX_AVX512 inline __m512d two_records(const Velocity* vel, std::uint32_t low, std::uint32_t high) {
  return _mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_loadu_pd(&vel[low].vx)), _mm256_loadu_pd(&vel[high].vx), 1);
}
SHEARBOX_AVX512 inline Records8 load_records(const Velocity* vel, const std::uint32_t* g) {
  return {two_records(vel, g[0], g[2]), two_records(vel, g[1], g[3]), two_records(vel, g[4], g[6]),
          two_records(vel, g[5], g[7])};
}
// Each grain's `moved` alone (the sweeps' test whether a block can be left out).
SHEARBOX_AVX512 inline __m512d moved_of(const Records8& r) {
  return _mm512_shuffle_f64x2(_mm512_unpackhi_pd(r.a, r.b), _mm512_unpackhi_pd(r.c, r.d), _MM_SHUFFLE(3, 1, 3, 1));
}
SHEARBOX_AVX512 inline Velocities8 velocities_of(const Records8& r) {
  // Lanes of 128 bits: xw = (x0 x1)(w0 w1)(x2 x3)(w2 w3) from a, b; ym likewise with y and moved.
  const __m512d xw_low = _mm512_unpacklo_pd(r.a, r.b), xw_high = _mm512_unpacklo_pd(r.c, r.d);
  const __m512d ym_low = _mm512_unpackhi_pd(r.a, r.b), ym_high = _mm512_unpackhi_pd(r.c, r.d);
  return {_mm512_shuffle_f64x2(xw_low, xw_high, _MM_SHUFFLE(2, 0, 2, 0)),
          _mm512_shuffle_f64x2(ym_low, ym_high, _MM_SHUFFLE(2, 0, 2, 0)),
          _mm512_shuffle_f64x2(xw_low, xw_high, _MM_SHUFFLE(3, 1, 3, 1)),
          _mm512_shuffle_f64x2(ym_low, ym_high, _MM_SHUFFLE(3, 1, 3, 1))};
}
SHEARBOX_AVX512 inline Velocities8 load_velocities(const Velocity* vel, const std::uint32_t* g) {
  return velocities_of(load_records(vel, g));
}
// The records of the lanes of m written back whole (the others: not written), as
// load_velocities() reads them.
SHEARBOX_AVX512 inline void store_velocities(Velocity* vel, const std::uint32_t* g, __mmask8 m, const Velocities8& v) {
  const __m512i low = _mm512_set_epi64(11, 10, 3, 2, 9, 8, 1, 0), high = _mm512_set_epi64(15, 14, 7, 6, 13, 12, 5, 4);
  const __m512d xw_low = _mm512_permutex2var_pd(v.x, low, v.w), xw_high = _mm512_permutex2var_pd(v.x, high, v.w);
  const __m512d ym_low = _mm512_permutex2var_pd(v.y, low, v.moved), ym_high = _mm512_permutex2var_pd(v.y, high, v.moved);
  const Records8 r{_mm512_unpacklo_pd(xw_low, ym_low), _mm512_unpackhi_pd(xw_low, ym_low),
                   _mm512_unpacklo_pd(xw_high, ym_high), _mm512_unpackhi_pd(xw_high, ym_high)};
  // (No lambda: GCC does not give a lambda its function's target attribute.)
  if (m & 0x01u) _mm256_storeu_pd(&vel[g[0]].vx, _mm512_castpd512_pd256(r.a));
  if (m & 0x02u) _mm256_storeu_pd(&vel[g[1]].vx, _mm512_castpd512_pd256(r.b));
  if (m & 0x04u) _mm256_storeu_pd(&vel[g[2]].vx, _mm512_extractf64x4_pd(r.a, 1));
  if (m & 0x08u) _mm256_storeu_pd(&vel[g[3]].vx, _mm512_extractf64x4_pd(r.b, 1));
  if (m & 0x10u) _mm256_storeu_pd(&vel[g[4]].vx, _mm512_castpd512_pd256(r.c));
  if (m & 0x20u) _mm256_storeu_pd(&vel[g[5]].vx, _mm512_castpd512_pd256(r.d));
  if (m & 0x40u) _mm256_storeu_pd(&vel[g[6]].vx, _mm512_extractf64x4_pd(r.c, 1));
  if (m & 0x80u) _mm256_storeu_pd(&vel[g[7]].vx, _mm512_extractf64x4_pd(r.d, 1));
}

// The laws of eight pairs: broadcast when they share one (the usual case), gathered otherwise.
struct Laws8 {
  __m512d kn, ks, eta_n, eta_s, mu;
};
SHEARBOX_AVX512 inline Laws8 load_laws(const ContactLaw* laws, __m256i l, __mmask8 m) {
  const int first = _mm256_extract_epi32(l, 0);
  if (_mm256_movemask_epi8(_mm256_cmpeq_epi32(l, _mm256_set1_epi32(first))) == -1) {
    const ContactLaw& c = laws[first];
    return {_mm512_set1_pd(c.kn), _mm512_set1_pd(c.ks), _mm512_set1_pd(c.eta_n), _mm512_set1_pd(c.eta_s),
            _mm512_set1_pd(c.mu)};
  }
  const __m256i l5 = _mm256_add_epi32(_mm256_slli_epi32(l, 2), l);  // 5 doubles a law
  const double* base = &laws->kn;
  return {gather(m, l5, base), gather(m, l5, base + 1), gather(m, l5, base + 2), gather(m, l5, base + 3),
          gather(m, l5, base + 4)};
}

// The inverse masses and inertias of both sides of eight pairs (stored side by side per grain).
struct Inertia8 {
  __m512d im, ii, jm, ji;
};
SHEARBOX_AVX512 inline Inertia8 load_inertia(const PairView& p, std::size_t n) {
  const Pairs8 i = load_pairs<2>(&p.inverse->mass, p.i + n), j = load_pairs<2>(&p.inverse->mass, p.j + n);
  return {i.x, i.y, j.x, j.y};
}

// apply_impulse(): dt * (-fn n + ft t) to i and its opposite to j.
SHEARBOX_AVX512 inline void add_impulse(Velocities8& i, Velocities8& j, __m512d dt, __m512d nx, __m512d ny,
                                        __m512d arm_i, __m512d arm_j, const Inertia8& q, __m512d fn, __m512d ft) {
  const __m512d px = _mm512_mul_pd(dt, _mm512_sub_pd(_mm512_mul_pd(neg(fn), nx), _mm512_mul_pd(ft, ny)));
  const __m512d py = _mm512_mul_pd(dt, _mm512_add_pd(_mm512_mul_pd(neg(fn), ny), _mm512_mul_pd(ft, nx)));
  i.x = _mm512_add_pd(i.x, _mm512_mul_pd(px, q.im));
  i.y = _mm512_add_pd(i.y, _mm512_mul_pd(py, q.im));
  i.w = _mm512_add_pd(i.w, _mm512_mul_pd(_mm512_mul_pd(_mm512_mul_pd(dt, arm_i), ft), q.ii));
  j.x = _mm512_sub_pd(j.x, _mm512_mul_pd(px, q.jm));
  j.y = _mm512_sub_pd(j.y, _mm512_mul_pd(py, q.jm));
  j.w = _mm512_add_pd(j.w, _mm512_mul_pd(_mm512_mul_pd(_mm512_mul_pd(dt, arm_j), ft), q.ji));
}

// The impulses dt * (fn, ft) of the touching pairs (mask m) among the eight from k, given their
// frame (nx, ny, arms) and inertias: added to the grains, or with p.log set written there, computed
// from -0.0 (see ImpulseLog). Forced inline: with its two ways out the compiler stops inlining the
// passes that call it, and they are slower for it.
SHEARBOX_AVX512 __attribute__((always_inline)) inline void apply_or_log8(const PairView& p, std::size_t k, __mmask8 m,
                                                                         __m512d nx, __m512d ny, __m512d arm_i,
                                                                         __m512d arm_j, const Inertia8& q, __m512d fn,
                                                                         __m512d ft) {
  const __m512d dt = _mm512_set1_pd(p.dt);
  if (!p.log) {
    Velocities8 a = load_velocities(p.vel, p.i + k), b = load_velocities(p.vel, p.j + k);
    add_impulse(a, b, dt, nx, ny, arm_i, arm_j, q, fn, ft);
    store_velocities(p.vel, p.i + k, m, a);
    store_velocities(p.vel, p.j + k, m, b);
    return;
  }
  const __m512d z = _mm512_set1_pd(-0.0);
  Velocities8 a{z, z, z, z}, b{z, z, z, z};
  add_impulse(a, b, dt, nx, ny, arm_i, arm_j, q, fn, ft);
  const ImpulseLog& log = *p.log;
  const std::size_t e = k - log.origin;  // all eight lanes: those apart are never read
  _mm512_storeu_pd(log.ix + e, a.x), _mm512_storeu_pd(log.iy + e, a.y), _mm512_storeu_pd(log.iw + e, a.w);
  _mm512_storeu_pd(log.jx + e, b.x), _mm512_storeu_pd(log.jy + e, b.y), _mm512_storeu_pd(log.jw + e, b.w);
}

}  // namespace

namespace {

// pair_geometry() of pair_kernels.cpp for eight pairs, given their laws and stretches: marks them
// active or apart, and for those touching (mask m) stores their frame and springs. Forced inline,
// as finish8() and explicit8() are: where GCC calls it instead, its vectors go through memory (a
// copy of the fused loop that called it made in.shear2d explicit 16 % slower).
struct Geometry8 {
  __mmask8 m;
  __m512d nx, ny, arm_i, arm_j, spring_n, spring_t;
  Inertia8 q;
};
SHEARBOX_AVX512 __attribute__((always_inline)) inline Geometry8 pair_geometry(const PairView& p, std::size_t k,
                                                                             const Laws8& law, __m512d xi) {
  const __m512d zero = _mm512_setzero_pd(), one = _mm512_set1_pd(1.0), half = _mm512_set1_pd(0.5);
  Geometry8 g{};
  const __m256i gi = load_u32(p.i + k), gj = load_u32(p.j + k);
  const Pairs8 pi = load_pairs<2>(&p.pos->x, p.i + k), pj = load_pairs<2>(&p.pos->x, p.j + k);
  const __m512d dx = _mm512_sub_pd(pj.x, pi.x), dy = _mm512_sub_pd(pj.y, pi.y);
  const __m512d d = _mm512_sqrt_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)));
  const __m512d ri = gather(0xff, gi, p.radius), rj = gather(0xff, gj, p.radius);
  const __m512d delta = _mm512_sub_pd(_mm512_add_pd(ri, rj), d);
  g.m = _mm512_cmp_pd_mask(delta, zero, _CMP_NLE_UQ);  // not (delta <= 0): touching
  const __mmask8 apart = static_cast<__mmask8>(~g.m);
  const std::uint64_t touching = mask_bytes(g.m);
  store_bytes(p.active + k, touching);
  store_bytes(p.sliding + k, load_bytes(p.sliding + k) & touching);  // apart: no slider
  _mm512_mask_storeu_pd(p.dash_n + k, apart, zero);
  _mm512_mask_storeu_pd(p.dash_t + k, apart, zero);
  if (g.m == 0) return g;

  const __mmask8 separated = _mm512_cmp_pd_mask(d, zero, _CMP_GT_OQ);
  g.nx = _mm512_mask_blend_pd(separated, one, _mm512_div_pd(dx, d));
  g.ny = _mm512_mask_blend_pd(separated, zero, _mm512_div_pd(dy, d));
  g.arm_i = _mm512_sub_pd(ri, _mm512_mul_pd(half, delta));
  g.arm_j = _mm512_sub_pd(rj, _mm512_mul_pd(half, delta));
  g.q = load_inertia(p, k);
  g.spring_n = _mm512_mul_pd(law.kn, delta);
  g.spring_t = _mm512_mul_pd(neg(law.ks), xi);
  _mm512_mask_storeu_pd(p.nx + k, g.m, g.nx);
  _mm512_mask_storeu_pd(p.ny + k, g.m, g.ny);
  _mm512_mask_storeu_pd(p.arm_i + k, g.m, g.arm_i);
  _mm512_mask_storeu_pd(p.arm_j + k, g.m, g.arm_j);
  _mm512_mask_storeu_pd(p.spring_n + k, g.m, g.spring_n);
  _mm512_mask_storeu_pd(p.spring_t + k, g.m, g.spring_t);
  return g;
}

// relative(): the approach and slide velocities of eight pairs.
struct Relative8 {
  __m512d approach, slide;
};
SHEARBOX_AVX512 inline Relative8 relative8(const Velocities8& a, const Velocities8& b, __m512d nx, __m512d ny,
                                           __m512d arm_i, __m512d arm_j) {
  const __m512d dvx = _mm512_sub_pd(a.x, b.x), dvy = _mm512_sub_pd(a.y, b.y);
  return {_mm512_add_pd(_mm512_mul_pd(dvx, nx), _mm512_mul_pd(dvy, ny)),
          _mm512_add_pd(
              _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(neg(dvx), ny), _mm512_mul_pd(dvy, nx)), _mm512_mul_pd(a.w, arm_i)),
              _mm512_mul_pd(b.w, arm_j))};
}

// std::copysign(magnitude, sign_of) for a non-negative magnitude.
SHEARBOX_AVX512 inline __m512d copysign(__m512d magnitude, __m512d sign_of) {
  const __m512d sign = _mm512_set1_pd(-0.0);
  return _mm512_or_pd(_mm512_andnot_pd(sign, magnitude), _mm512_and_pd(sign_of, sign));
}

// The laws of the eight pairs from k.
SHEARBOX_AVX512 inline Laws8 laws_of(const PairView& p, std::size_t k) { return load_laws(p.laws, load_u32(p.law + k), 0xff); }

// spring_pairs_scalar() for the eight pairs from k, given their laws and stretches.
SHEARBOX_AVX512 __attribute__((always_inline)) inline void springs8(const PairView& p, std::size_t k, const Laws8& law,
                                                                    __m512d xi) {
  const __m512d dt = _mm512_set1_pd(p.dt), zero = _mm512_setzero_pd(), one = _mm512_set1_pd(1.0);
  const Geometry8 g = pair_geometry(p, k, law, xi);
  const __mmask8 m = g.m;
  if (m == 0) return;
  const Inertia8& q = g.q;
  const __m512d w_n = _mm512_add_pd(q.im, q.jm);
  const __m512d w_t = _mm512_add_pd(_mm512_add_pd(w_n, _mm512_mul_pd(_mm512_mul_pd(g.arm_i, g.arm_i), q.ii)),
                                    _mm512_mul_pd(_mm512_mul_pd(g.arm_j, g.arm_j), q.ji));
  // implicit_gains()
  const __m512d gain_n = _mm512_div_pd(one, _mm512_add_pd(one, _mm512_mul_pd(_mm512_mul_pd(dt, law.eta_n), w_n)));
  const __m512d gain_t = _mm512_div_pd(one, _mm512_add_pd(one, _mm512_mul_pd(_mm512_mul_pd(dt, law.eta_s), w_t)));
  _mm512_mask_storeu_pd(p.gain_n + k, m, gain_n);
  _mm512_mask_storeu_pd(p.gain_t + k, m, gain_t);
  __m512d dn = zero, dt0 = zero;
  if (p.warm_start) {
    dn = _mm512_loadu_pd(p.dash_n + k);
    dt0 = _mm512_loadu_pd(p.dash_t + k);
  } else {
    _mm512_mask_storeu_pd(p.dash_n + k, m, zero);
    _mm512_mask_storeu_pd(p.dash_t + k, m, zero);
  }
  apply_or_log8(p, k, m, g.nx, g.ny, g.arm_i, g.arm_j, q, _mm512_add_pd(g.spring_n, dn), _mm512_add_pd(g.spring_t, dt0));
}

}  // namespace

SHEARBOX_AVX512 void spring_pairs_avx512(const PairView& p, std::size_t begin, std::size_t end) {
  std::size_t k = begin;
  for (; k + 8 <= end; k += 8) {
    if (p.prefetch) prefetch_geometry_pass(p, k, p.gain_n, p.gain_t);
    springs8(p, k, laws_of(p, k), _mm512_loadu_pd(p.xi + k));
  }
  spring_pairs_scalar(p, k, end);
}

namespace {

// explicit_pair() of pair_kernels.cpp for the eight pairs from k, given their laws, stretches and
// starting velocities (both sides). Forced inline: with its two ways out (grains or log) the
// compiler stops inlining it, and the fused pass is slower for it.
SHEARBOX_AVX512 __attribute__((always_inline)) inline void explicit8(const PairView& p, std::size_t k,
                                                                     const Laws8& law, __m512d xi,
                                                                     const Velocities8& start_i,
                                                                     const Velocities8& start_j) {
  const __m512d zero = _mm512_setzero_pd();
  const Geometry8 g = pair_geometry(p, k, law, xi);
  const __mmask8 m = g.m;
  if (m == 0) return;
  // explicit_dashpots() at the step's starting velocities
  const Relative8 u = relative8(start_i, start_j, g.nx, g.ny, g.arm_i, g.arm_j);
  _mm512_mask_storeu_pd(p.start_approach + k, m, u.approach);
  _mm512_mask_storeu_pd(p.start_slide + k, m, u.slide);
  __m512d dash_n = _mm512_mul_pd(law.eta_n, u.approach);
  const __mmask8 pulls = _mm512_cmp_pd_mask(_mm512_add_pd(g.spring_n, dash_n), zero, _CMP_LT_OQ);
  dash_n = _mm512_mask_blend_pd(pulls, dash_n, neg(g.spring_n));
  const __m512d fn = _mm512_add_pd(g.spring_n, dash_n);
  __m512d ft = _mm512_sub_pd(g.spring_t, _mm512_mul_pd(law.eta_s, u.slide));
  const __m512d cap = _mm512_mul_pd(law.mu, fn);
  const __mmask8 slides = _mm512_cmp_pd_mask(abs(ft), cap, _CMP_GT_OQ);
  ft = _mm512_mask_blend_pd(slides, ft, copysign(cap, ft));
  const __m512d dash_t = _mm512_sub_pd(ft, g.spring_t);
  _mm512_mask_storeu_pd(p.dash_n + k, m, dash_n);
  _mm512_mask_storeu_pd(p.dash_t + k, m, dash_t);
  store_bytes(p.sliding + k, mask_bytes(slides & m));  // the lanes apart are 0 already
  apply_or_log8(p, k, m, g.nx, g.ny, g.arm_i, g.arm_j, g.q, _mm512_add_pd(g.spring_n, dash_n),
                _mm512_add_pd(g.spring_t, dash_t));
}

// The lane sums of finish8(), as vectors.
struct Sums8 {
  __m512d normal, tangential, slip, opening;
};
SHEARBOX_AVX512 inline Sums8 load_sums(const FinishSums& s) {
  return {_mm512_loadu_pd(s.normal), _mm512_loadu_pd(s.tangential), _mm512_loadu_pd(s.slip), _mm512_loadu_pd(s.opening)};
}
SHEARBOX_AVX512 inline void store_sums(FinishSums& s, const Sums8& v) {
  _mm512_storeu_pd(s.normal, v.normal);
  _mm512_storeu_pd(s.tangential, v.tangential);
  _mm512_storeu_pd(s.slip, v.slip);
  _mm512_storeu_pd(s.opening, v.opening);
}

// finish_pair() of pair_kernels.cpp for the eight pairs from k, given their laws and end
// velocities (both sides); returns their new stretches.
SHEARBOX_AVX512 __attribute__((always_inline)) inline __m512d finish8(const PairView& p, std::size_t k,
                                                                       const Laws8& law, Sums8& sums,
                                                                       const Velocities8& end_i,
                                                                       const Velocities8& end_j,
                                                                       const Velocity* start_vel) {
  const __m512d dt = _mm512_set1_pd(p.dt), zero = _mm512_setzero_pd(), half = _mm512_set1_pd(0.5);
  const __mmask8 m = load_mask(p.active + k), sliding = load_mask(p.sliding + k);
  const __m512d xi_old = _mm512_loadu_pd(p.xi + k);
  // Apart: the stretch's energy is lost.
  const __mmask8 opened = static_cast<__mmask8>(~m) & _mm512_cmp_pd_mask(xi_old, zero, _CMP_NEQ_UQ);
  sums.opening = _mm512_mask_add_pd(sums.opening, opened, sums.opening,
                                    _mm512_mul_pd(_mm512_mul_pd(_mm512_mul_pd(half, law.ks), xi_old), xi_old));
  _mm512_mask_storeu_pd(p.xi + k, opened, zero);
  if (m == 0) return _mm512_mask_blend_pd(opened, xi_old, zero);
  const __m512d nx = _mm512_loadu_pd(p.nx + k), ny = _mm512_loadu_pd(p.ny + k);
  const __m512d arm_i = _mm512_loadu_pd(p.arm_i + k), arm_j = _mm512_loadu_pd(p.arm_j + k);
  const Relative8 u_new = relative8(end_i, end_j, nx, ny, arm_i, arm_j);
  const Relative8 u_old =
      start_vel ? relative8(load_velocities(start_vel, p.i + k), load_velocities(start_vel, p.j + k), nx, ny, arm_i, arm_j)
                : Relative8{_mm512_loadu_pd(p.start_approach + k), _mm512_loadu_pd(p.start_slide + k)};
  const __m512d approach = _mm512_mul_pd(half, _mm512_add_pd(u_new.approach, u_old.approach));
  const __m512d slide = _mm512_mul_pd(half, _mm512_add_pd(u_new.slide, u_old.slide));
  const __m512d dash_n = _mm512_loadu_pd(p.dash_n + k), dash_t = _mm512_loadu_pd(p.dash_t + k);
  const __m512d ft = _mm512_add_pd(_mm512_loadu_pd(p.spring_t + k), dash_t);
  sums.normal = _mm512_mask_add_pd(sums.normal, m, sums.normal, _mm512_mul_pd(_mm512_mul_pd(dt, dash_n), approach));
  __m512d xi = _mm512_add_pd(xi_old, _mm512_mul_pd(dt, u_new.slide));
  const __mmask8 slides = m & sliding, holds = m & static_cast<__mmask8>(~sliding);
  if (slides) {
    const __mmask8 springy = _mm512_cmp_pd_mask(law.ks, zero, _CMP_GT_OQ);
    const __m512d reset = _mm512_add_pd(
        _mm512_div_pd(neg(_mm512_add_pd(ft, _mm512_mul_pd(law.eta_s, u_new.slide))), law.ks),
        _mm512_mul_pd(dt, u_new.slide));
    xi = _mm512_mask_blend_pd(slides, xi, _mm512_mask_blend_pd(springy, zero, reset));
    const __m512d loss = _mm512_sub_pd(
        _mm512_mul_pd(_mm512_mul_pd(neg(dt), ft), slide),
        _mm512_mul_pd(_mm512_mul_pd(half, law.ks), _mm512_sub_pd(_mm512_mul_pd(xi, xi), _mm512_mul_pd(xi_old, xi_old))));
    sums.slip = _mm512_mask_add_pd(sums.slip, slides, sums.slip, loss);
  }
  sums.tangential = _mm512_mask_add_pd(sums.tangential, holds, sums.tangential,
                                       _mm512_mul_pd(_mm512_mul_pd(neg(dt), dash_t), slide));
  _mm512_mask_storeu_pd(p.xi + k, m, xi);
  return _mm512_mask_blend_pd(m, _mm512_mask_blend_pd(opened, xi_old, zero), xi);
}

}  // namespace

SHEARBOX_AVX512 void explicit_pairs_avx512(const PairView& p, std::size_t begin, std::size_t end) {
  std::size_t k = begin;
  for (; k + 8 <= end; k += 8) {
    if (p.prefetch) prefetch_geometry_pass(p, k, p.start_approach, p.start_slide);
    explicit8(p, k, laws_of(p, k), _mm512_loadu_pd(p.xi + k), load_velocities(p.vel_start, p.i + k),
              load_velocities(p.vel_start, p.j + k));
  }
  explicit_pairs_scalar(p, k, end);
}

SHEARBOX_AVX512 void explicit_pairs_fused_avx512(const PairView& p, std::size_t begin, std::size_t end, FinishSums& sums) {
  Sums8 lanes = load_sums(sums);
  std::size_t k = begin;
  for (; k + 8 <= end; k += 8) {
    if (p.prefetch) prefetch_geometry_pass(p, k, p.start_approach, p.start_slide);
    // The last step's end velocities are this step's starting ones: read once for both halves.
    const Laws8 law = laws_of(p, k);
    const Velocities8 a = load_velocities(p.vel_start, p.i + k), b = load_velocities(p.vel_start, p.j + k);
    const __m512d xi = finish8(p, k, law, lanes, a, b, nullptr);
    explicit8(p, k, law, xi, a, b);
  }
  store_sums(sums, lanes);
  explicit_pairs_fused_scalar(p, k, end, begin, sums);
}

namespace {

// keep_dashpots() of pair_kernels.cpp for one of the two forces of the eight pairs from k
// (extrapolated_guess() lane by lane).
SHEARBOX_AVX512 inline void keep_dashpots8(double* dash, float* before, bool extrapolate) {
  const __m512d d = _mm512_loadu_pd(dash);
  if (extrapolate) {
    const __m512d sign = _mm512_set1_pd(-0.0);
    const __m512d change = _mm512_sub_pd(d, _mm512_cvtps_pd(_mm256_loadu_ps(before)));
    const __mmask8 smooth = _mm512_cmp_pd_mask(_mm512_andnot_pd(sign, change),
                                               _mm512_mul_pd(_mm512_set1_pd(0.5), _mm512_andnot_pd(sign, d)), _CMP_LT_OQ);
    _mm512_storeu_pd(dash, _mm512_mask_add_pd(d, smooth, d, change));
  }
  _mm256_storeu_ps(before, _mm512_cvtpd_ps(d));
}

}  // namespace

SHEARBOX_AVX512 void spring_pairs_fused_avx512(const PairView& p, std::size_t begin, std::size_t end, FinishSums& sums) {
  Sums8 lanes = load_sums(sums);
  std::size_t k = begin;
  for (; k + 8 <= end; k += 8) {
    if (p.prefetch) prefetch_geometry_pass(p, k, p.gain_n, p.gain_t);
    const Laws8 law = laws_of(p, k);
    const __m512d xi = finish8(p, k, law, lanes, load_velocities(p.vel_start, p.i + k),
                               load_velocities(p.vel_start, p.j + k), p.vel_before);
    if (p.before_n) {
      keep_dashpots8(p.dash_n + k, p.before_n + k, p.extrapolate);
      keep_dashpots8(p.dash_t + k, p.before_t + k, p.extrapolate);
    }
    springs8(p, k, law, xi);
  }
  store_sums(sums, lanes);
  spring_pairs_fused_scalar(p, k, end, begin, sums);
}

SHEARBOX_AVX512 double sweep_pairs_avx512(const PairView& p, std::size_t begin, std::size_t end) {
  static_assert(kSkipBlock == 8, "a block left out is one vector of pairs");
  const __m512d dt = _mm512_set1_pd(p.dt), zero = _mm512_setzero_pd(), two = _mm512_set1_pd(2.0);
  const bool skipping = p.seen && p.skip_below > 0.0;
  const __m512d skip_below = _mm512_set1_pd(p.skip_below);
  __m512d largest = zero;
  std::size_t n = begin;
  for (; n + 8 <= end; n += 8) {
    if (p.prefetch) prefetch_sweep(p, n);
    const __mmask8 m = load_mask(p.active + n);
    if (m == 0) continue;
    const Records8 records_i = load_records(p.vel, p.i + n), records_j = load_records(p.vel, p.j + n);
    if (skipping) {  // block_unchanged()
      const __m512d since = _mm512_sub_pd(_mm512_add_pd(moved_of(records_i), moved_of(records_j)), _mm512_loadu_pd(p.seen + n));
      if ((_mm512_cmp_pd_mask(since, skip_below, _CMP_LT_OQ) & m) == m) continue;
    }
    Velocities8 a = velocities_of(records_i), b = velocities_of(records_j);
    const Inertia8 q = load_inertia(p, n);
    const Laws8 law = load_laws(p.laws, load_u32(p.law + n), m);
    const __m512d nx = _mm512_loadu_pd(p.nx + n), ny = _mm512_loadu_pd(p.ny + n);
    const __m512d arm_i = _mm512_loadu_pd(p.arm_i + n), arm_j = _mm512_loadu_pd(p.arm_j + n);
    const __m512d spring_n = _mm512_loadu_pd(p.spring_n + n), spring_t = _mm512_loadu_pd(p.spring_t + n);
    const __m512d gain_n = _mm512_loadu_pd(p.gain_n + n), gain_t = _mm512_loadu_pd(p.gain_t + n);
    // As the spring pass found them (the same bits), not kept a step.
    const __m512d w_n = _mm512_add_pd(q.im, q.jm);
    const __m512d w_t = _mm512_add_pd(_mm512_add_pd(w_n, _mm512_mul_pd(_mm512_mul_pd(arm_i, arm_i), q.ii)),
                                      _mm512_mul_pd(_mm512_mul_pd(arm_j, arm_j), q.ji));
    const __m512d dn0 = _mm512_loadu_pd(p.dash_n + n), dt0 = _mm512_loadu_pd(p.dash_t + n);

    const Relative8 u = relative8(a, b, nx, ny, arm_i, arm_j);
    const __m512d approach = u.approach, slide = u.slide;
    // solve_contact()
    __m512d dash_n = _mm512_add_pd(dn0, _mm512_mul_pd(_mm512_sub_pd(_mm512_mul_pd(law.eta_n, approach), dn0), gain_n));
    const __mmask8 pulls = _mm512_cmp_pd_mask(_mm512_add_pd(spring_n, dash_n), zero, _CMP_LT_OQ);
    dash_n = _mm512_mask_blend_pd(pulls, dash_n, neg(spring_n));
    const __m512d fn = _mm512_add_pd(spring_n, dash_n);
    __m512d dash_t =
        _mm512_add_pd(dt0, _mm512_mul_pd(_mm512_sub_pd(_mm512_mul_pd(neg(law.eta_s), slide), dt0), gain_t));
    const __m512d ft = _mm512_add_pd(spring_t, dash_t);
    const __m512d cap = _mm512_mul_pd(law.mu, fn);
    const __mmask8 slides = _mm512_cmp_pd_mask(abs(ft), cap, _CMP_GT_OQ);
    dash_t = _mm512_mask_blend_pd(slides, dash_t, _mm512_sub_pd(copysign(cap, ft), spring_t));
    const __m512d d_n = _mm512_sub_pd(dash_n, dn0), d_t = _mm512_sub_pd(dash_t, dt0);
    _mm512_mask_storeu_pd(p.dash_n + n, m, dash_n);
    _mm512_mask_storeu_pd(p.dash_t + n, m, dash_t);
    store_bytes(p.sliding + n, (load_bytes(p.sliding + n) & mask_bytes(static_cast<__mmask8>(~m))) |
                                   mask_bytes(slides & m));
    add_impulse(a, b, dt, nx, ny, arm_i, arm_j, q, d_n, d_t);
    if (p.seen) {  // record_visit()
      const __m512d px = _mm512_mul_pd(dt, _mm512_sub_pd(_mm512_mul_pd(neg(d_n), nx), _mm512_mul_pd(d_t, ny)));
      const __m512d py = _mm512_mul_pd(dt, _mm512_add_pd(_mm512_mul_pd(neg(d_n), ny), _mm512_mul_pd(d_t, nx)));
      const __m512d size =
          _mm512_add_pd(_mm512_add_pd(abs(px), abs(py)), _mm512_mul_pd(two, abs(_mm512_mul_pd(dt, d_t))));
      a.moved = _mm512_add_pd(a.moved, _mm512_mul_pd(q.im, size));
      b.moved = _mm512_add_pd(b.moved, _mm512_mul_pd(q.jm, size));
      _mm512_mask_storeu_pd(p.seen + n, m, _mm512_add_pd(a.moved, b.moved));
    }
    store_velocities(p.vel, p.i + n, m, a);
    store_velocities(p.vel, p.j + n, m, b);
    const __m512d change = _mm512_mul_pd(dt, std_max(_mm512_mul_pd(abs(d_n), w_n), _mm512_mul_pd(abs(d_t), w_t)));
    largest = _mm512_mask_mov_pd(largest, m, std_max(largest, change));
  }
  double lanes[8];
  _mm512_storeu_pd(lanes, largest);
  double result = sweep_pairs_scalar(p, n, end);
  for (double x : lanes) result = std::max(result, x);
  return result;
}

SHEARBOX_AVX512 void finish_pairs_avx512(const PairView& p, std::size_t begin, std::size_t end, FinishSums& sums,
                                         const Velocity* end_vel, const Velocity* start_vel) {
  Sums8 lanes = load_sums(sums);
  std::size_t k = begin;
  for (; k + 8 <= end; k += 8) {
    if (p.prefetch) prefetch_finish(p, k);
    finish8(p, k, laws_of(p, k), lanes, load_velocities(end_vel, p.i + k), load_velocities(end_vel, p.j + k), start_vel);
  }
  store_sums(sums, lanes);
  finish_pairs_scalar(p, k, end, begin, sums, end_vel, start_vel);
}

}  // namespace shearbox
