// The sweep of pair_sweep.hpp, eight pairs at a time with AVX-512. Every line repeats an
// operation of solve_contact (contact_solve.hpp) in the same order, with no fused multiply-add
// (the project builds with -ffp-contract=off), so each lane computes exactly the scalar result.
// The function carries its own target attribute: the rest of the program stays portable, and
// avx512_available() decides at run time whether this kernel may be called.
#include <immintrin.h>

// GCC 12's own AVX-512 headers trip its -Wmaybe-uninitialized (their _mm512_undefined_* inputs).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include <cstring>

#include "engine/contact_solve.hpp"
#include "engine/pair_sweep.hpp"

namespace shearbox {

static_assert(sizeof(Velocity) == 3 * sizeof(double), "the gathers index velocities as 3 doubles a grain");
static_assert(sizeof(ContactLaw) == 5 * sizeof(double), "the gathers index laws as 5 doubles a law");

bool avx512_available() {
  static const bool available = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                                __builtin_cpu_supports("avx2");
  return available;
}

namespace {

#define SHEARBOX_AVX512 __attribute__((target("avx512f,avx512dq,avx2")))

SHEARBOX_AVX512 inline __m512d neg(__m512d x) { return _mm512_xor_pd(x, _mm512_set1_pd(-0.0)); }
SHEARBOX_AVX512 inline __m512d abs(__m512d x) { return _mm512_andnot_pd(_mm512_set1_pd(-0.0), x); }
// std::max(a, b) is (a < b) ? b : a, which is not what vmaxpd returns for equal zeros or NaN.
SHEARBOX_AVX512 inline __m512d std_max(__m512d a, __m512d b) {
  return _mm512_mask_blend_pd(_mm512_cmp_pd_mask(a, b, _CMP_LT_OQ), a, b);
}
SHEARBOX_AVX512 inline __m512d gather(__mmask8 m, __m256i index, const double* base) {
  return _mm512_mask_i32gather_pd(_mm512_setzero_pd(), m, index, base, 8);
}

// The velocities of eight grains as three vectors (vx, vy, w). A velocity is 3 doubles: vx and
// vy are loaded as one pair and de-interleaved, w gathered (gathers are slow on some processors,
// and so are scatters, which is why the stores below are plain ones).
struct Velocities8 {
  __m512d x, y, w;
};

SHEARBOX_AVX512 inline __m512d pack4(const double* a, const double* b, const double* c, const double* d) {
  const __m256d ab = _mm256_insertf128_pd(_mm256_zextpd128_pd256(_mm_loadu_pd(a)), _mm_loadu_pd(b), 1);
  const __m256d cd = _mm256_insertf128_pd(_mm256_zextpd128_pd256(_mm_loadu_pd(c)), _mm_loadu_pd(d), 1);
  return _mm512_insertf64x4(_mm512_zextpd256_pd512(ab), cd, 1);
}

SHEARBOX_AVX512 inline Velocities8 load_velocities(const Velocity* vel, const std::uint32_t* g, __m256i index3) {
  const __m512d lo = pack4(&vel[g[0]].vx, &vel[g[1]].vx, &vel[g[2]].vx, &vel[g[3]].vx);
  const __m512d hi = pack4(&vel[g[4]].vx, &vel[g[5]].vx, &vel[g[6]].vx, &vel[g[7]].vx);
  const __m512i even = _mm512_set_epi64(14, 12, 10, 8, 6, 4, 2, 0), odd = _mm512_set_epi64(15, 13, 11, 9, 7, 5, 3, 1);
  return {_mm512_permutex2var_pd(lo, even, hi), _mm512_permutex2var_pd(lo, odd, hi),
          _mm512_i32gather_pd(index3, &vel->w, 8)};
}

SHEARBOX_AVX512 inline void store_velocities(Velocity* vel, const std::uint32_t* g, __mmask8 m, const Velocities8& v) {
  const __m512i first = _mm512_set_epi64(11, 3, 10, 2, 9, 1, 8, 0), second = _mm512_set_epi64(15, 7, 14, 6, 13, 5, 12, 4);
  const __m512d lo = _mm512_permutex2var_pd(v.x, first, v.y), hi = _mm512_permutex2var_pd(v.x, second, v.y);
  alignas(64) double xy[16], w[8];
  _mm512_store_pd(xy, lo);
  _mm512_store_pd(xy + 8, hi);
  _mm512_store_pd(w, v.w);
  for (unsigned k = 0; k < 8; ++k) {
    if (!(m >> k & 1u)) continue;
    Velocity& out = vel[g[k]];
    _mm_storeu_pd(&out.vx, _mm_load_pd(xy + 2 * k));
    out.w = w[k];
  }
}

// The laws' eta_n, eta_s and mu: broadcast when the eight pairs share a law (the usual case).
struct Laws8 {
  __m512d eta_n, eta_s, mu;
};
SHEARBOX_AVX512 inline Laws8 load_laws(const ContactLaw* laws, const std::uint32_t* law, __mmask8 m) {
  const __m256i l = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(law));
  const __m256i first = _mm256_set1_epi32(static_cast<int>(law[0]));
  if (_mm256_movemask_epi8(_mm256_cmpeq_epi32(l, first)) == -1) {
    const ContactLaw& c = laws[law[0]];
    return {_mm512_set1_pd(c.eta_n), _mm512_set1_pd(c.eta_s), _mm512_set1_pd(c.mu)};
  }
  const __m256i l5 = _mm256_add_epi32(_mm256_slli_epi32(l, 2), l);  // 5 doubles a law
  const double* base = &laws->kn;
  return {gather(m, l5, base + 2), gather(m, l5, base + 3), gather(m, l5, base + 4)};
}

}  // namespace

SHEARBOX_AVX512 double sweep_pairs_avx512(const PairSweep& p, std::size_t begin, std::size_t end) {
  const __m512d dt = _mm512_set1_pd(p.dt), zero = _mm512_setzero_pd(), sign = _mm512_set1_pd(-0.0);
  __m512d largest = zero;
  std::size_t n = begin;
  for (; n + 8 <= end; n += 8) {
    std::uint64_t bytes;
    std::memcpy(&bytes, p.active + n, 8);
    const __mmask8 m = _mm512_test_epi64_mask(_mm512_maskz_cvtepu8_epi64(0xff, _mm_cvtsi64_si128(static_cast<long long>(bytes))),
                                              _mm512_set1_epi64(0xff));
    if (m == 0) continue;
    const __m256i gi = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p.i + n));
    const __m256i gj = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p.j + n));
    const __m256i vi = _mm256_add_epi32(gi, _mm256_add_epi32(gi, gi));  // 3 doubles a velocity
    const __m256i vj = _mm256_add_epi32(gj, _mm256_add_epi32(gj, gj));
    Velocities8 vi8 = load_velocities(p.vel, p.i + n, vi), vj8 = load_velocities(p.vel, p.j + n, vj);
    __m512d ix = vi8.x, iy = vi8.y, iw = vi8.w, jx = vj8.x, jy = vj8.y, jw = vj8.w;
    const __m512d im = gather(m, gi, p.inv_m), ii = gather(m, gi, p.inv_i);
    const __m512d jm = gather(m, gj, p.inv_m), ji = gather(m, gj, p.inv_i);
    const Laws8 law = load_laws(p.laws, p.law + n, m);
    const __m512d eta_n = law.eta_n, eta_s = law.eta_s, mu = law.mu;

    const __m512d nx = _mm512_loadu_pd(p.nx + n), ny = _mm512_loadu_pd(p.ny + n);
    const __m512d arm_i = _mm512_loadu_pd(p.arm_i + n), arm_j = _mm512_loadu_pd(p.arm_j + n);
    const __m512d spring_n = _mm512_loadu_pd(p.spring_n + n), spring_t = _mm512_loadu_pd(p.spring_t + n);
    const __m512d gain_n = _mm512_loadu_pd(p.gain_n + n), gain_t = _mm512_loadu_pd(p.gain_t + n);
    const __m512d w_n = _mm512_loadu_pd(p.w_n + n), w_t = _mm512_loadu_pd(p.w_t + n);
    const __m512d dn0 = _mm512_loadu_pd(p.dash_n + n), dt0 = _mm512_loadu_pd(p.dash_t + n);

    // relative()
    const __m512d dvx = _mm512_sub_pd(ix, jx), dvy = _mm512_sub_pd(iy, jy);
    const __m512d approach = _mm512_add_pd(_mm512_mul_pd(dvx, nx), _mm512_mul_pd(dvy, ny));
    const __m512d slide = _mm512_add_pd(
        _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(neg(dvx), ny), _mm512_mul_pd(dvy, nx)), _mm512_mul_pd(iw, arm_i)),
        _mm512_mul_pd(jw, arm_j));
    // solve_contact()
    __m512d dash_n = _mm512_add_pd(dn0, _mm512_mul_pd(_mm512_sub_pd(_mm512_mul_pd(eta_n, approach), dn0), gain_n));
    const __mmask8 pulls = _mm512_cmp_pd_mask(_mm512_add_pd(spring_n, dash_n), zero, _CMP_LT_OQ);
    dash_n = _mm512_mask_blend_pd(pulls, dash_n, neg(spring_n));
    const __m512d fn = _mm512_add_pd(spring_n, dash_n);
    __m512d dash_t = _mm512_add_pd(dt0, _mm512_mul_pd(_mm512_sub_pd(_mm512_mul_pd(neg(eta_s), slide), dt0), gain_t));
    const __m512d ft = _mm512_add_pd(spring_t, dash_t);
    const __m512d cap = _mm512_mul_pd(mu, fn);
    const __mmask8 slides = _mm512_cmp_pd_mask(abs(ft), cap, _CMP_GT_OQ);
    const __m512d capped = _mm512_or_pd(_mm512_andnot_pd(sign, cap), _mm512_and_pd(ft, sign));  // copysign
    dash_t = _mm512_mask_blend_pd(slides, dash_t, _mm512_sub_pd(capped, spring_t));
    const __m512d d_n = _mm512_sub_pd(dash_n, dn0), d_t = _mm512_sub_pd(dash_t, dt0);
    _mm512_mask_storeu_pd(p.dash_n + n, m, dash_n);
    _mm512_mask_storeu_pd(p.dash_t + n, m, dash_t);
    for (unsigned k = 0; k < 8; ++k)
      if (m >> k & 1u) p.sliding[n + k] = static_cast<std::uint8_t>(slides >> k & 1u);
    // apply_impulse()
    const __m512d px = _mm512_mul_pd(dt, _mm512_sub_pd(_mm512_mul_pd(neg(d_n), nx), _mm512_mul_pd(d_t, ny)));
    const __m512d py = _mm512_mul_pd(dt, _mm512_add_pd(_mm512_mul_pd(neg(d_n), ny), _mm512_mul_pd(d_t, nx)));
    ix = _mm512_add_pd(ix, _mm512_mul_pd(px, im));
    iy = _mm512_add_pd(iy, _mm512_mul_pd(py, im));
    iw = _mm512_add_pd(iw, _mm512_mul_pd(_mm512_mul_pd(_mm512_mul_pd(dt, arm_i), d_t), ii));
    jx = _mm512_sub_pd(jx, _mm512_mul_pd(px, jm));
    jy = _mm512_sub_pd(jy, _mm512_mul_pd(py, jm));
    jw = _mm512_add_pd(jw, _mm512_mul_pd(_mm512_mul_pd(_mm512_mul_pd(dt, arm_j), d_t), ji));
    store_velocities(p.vel, p.i + n, m, {ix, iy, iw});
    store_velocities(p.vel, p.j + n, m, {jx, jy, jw});
    const __m512d change = _mm512_mul_pd(dt, std_max(_mm512_mul_pd(abs(d_n), w_n), _mm512_mul_pd(abs(d_t), w_t)));
    largest = _mm512_mask_mov_pd(largest, m, std_max(largest, change));
  }
  double lanes[8];
  _mm512_storeu_pd(lanes, largest);
  double result = sweep_pairs_scalar(p, n, end);
  for (double x : lanes) result = std::max(result, x);
  return result;
}

}  // namespace shearbox
