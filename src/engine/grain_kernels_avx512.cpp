// grain_kernels.hpp's passes eight grains at a time. A velocity is four doubles (vx, vy, w and the
// sweeps' record of its changes), a position two: eight grains are four and two vectors,
// de-interleaved with permutes.
#include <immintrin.h>

#include <algorithm>

#include "engine/grain_kernels.hpp"
#include "engine/vector_isa.hpp"

namespace shearbox {

static_assert(sizeof(Velocity) == 4 * sizeof(double) && sizeof(Position) == 2 * sizeof(double),
              "grains are read as 4 and 2 doubles");

SHEARBOX_AVX512 void start_grains_avx512(Velocity* vel, Velocity* vel_old, std::size_t begin, std::size_t end,
                                         double dt, Vec2 g) {
  // Two velocities are one vector, vx vy w moved vx vy w moved: its lanes of vx and vy take the
  // gravity step (the spins' are left as they are, not added a zero: -0 + 0 is +0) and the
  // step's records of changes start at 0.
  const double gx = dt * g.x, gy = dt * g.y;
  const __m512d step = _mm512_set_pd(0, 0, gy, gx, 0, 0, gy, gx);  // lanes 7..0
  const __mmask8 xy = 0b00110011, kept = 0b01110111;
  std::size_t i = begin;
  for (; i + 8 <= end; i += 8) {
    double* v = &vel[i].vx;
    double* old = &vel_old[i].vx;
    for (int k = 0; k < 4; ++k) {
      const __m512d a = _mm512_loadu_pd(v + 8 * k);
      _mm512_storeu_pd(old + 8 * k, a);
      _mm512_storeu_pd(v + 8 * k, _mm512_maskz_mov_pd(kept, _mm512_mask_add_pd(a, xy, a, step)));
    }
  }
  start_grains_scalar(vel, vel_old, i, end, dt, g);
}

SHEARBOX_AVX512 DriftResult drift_grains_avx512(Position* pos, double* angle, const Velocity* vel,
                                                const Position* ref, std::size_t begin, std::size_t end, double dt) {
  const __m512d step = _mm512_set1_pd(dt);
  // From the four velocity vectors: (vx, vy) of grains 0-3 and 4-7, laid out as the positions,
  // and the eight spins.
  const __m512i xy_of = _mm512_set_epi64(13, 12, 9, 8, 5, 4, 1, 0), w_of = _mm512_set_epi64(14, 10, 6, 2, 14, 10, 6, 2);
  const __m512i even = _mm512_set_epi64(14, 12, 10, 8, 6, 4, 2, 0), odd = _mm512_set_epi64(15, 13, 11, 9, 7, 5, 3, 1);
  __m512d any = _mm512_setzero_pd(), largest = _mm512_setzero_pd();
  std::size_t i = begin;
  for (; i + 8 <= end; i += 8) {
    const double* v = &vel[i].vx;
    const __m512d a = _mm512_loadu_pd(v), b = _mm512_loadu_pd(v + 8), c = _mm512_loadu_pd(v + 16),
                  d = _mm512_loadu_pd(v + 24);
    const __m512d v_lo = _mm512_permutex2var_pd(a, xy_of, b), v_hi = _mm512_permutex2var_pd(c, xy_of, d);
    // The spins of grains 0-3 in lanes 0-3 and of 4-7 in lanes 4-7.
    const __m512d w = _mm512_mask_blend_pd(0xf0, _mm512_permutex2var_pd(a, w_of, b), _mm512_permutex2var_pd(c, w_of, d));
    double* p = &pos[i].x;
    const __m512d p_lo = _mm512_add_pd(_mm512_loadu_pd(p), _mm512_mul_pd(step, v_lo));
    const __m512d p_hi = _mm512_add_pd(_mm512_loadu_pd(p + 8), _mm512_mul_pd(step, v_hi));
    const __m512d turn = _mm512_add_pd(_mm512_loadu_pd(angle + i), _mm512_mul_pd(step, w));
    _mm512_storeu_pd(p, p_lo);
    _mm512_storeu_pd(p + 8, p_hi);
    _mm512_storeu_pd(angle + i, turn);
    // Every term is 0 when finite; a NaN anywhere makes the sum NaN, whatever the order.
    any = _mm512_add_pd(any, _mm512_add_pd(_mm512_add_pd(_mm512_sub_pd(p_lo, p_lo), _mm512_sub_pd(p_hi, p_hi)),
                                           _mm512_sub_pd(turn, turn)));
    const double* r = &ref[i].x;
    const __m512d d_lo = _mm512_sub_pd(p_lo, _mm512_loadu_pd(r)), d_hi = _mm512_sub_pd(p_hi, _mm512_loadu_pd(r + 8));
    const __m512d s_lo = _mm512_mul_pd(d_lo, d_lo), s_hi = _mm512_mul_pd(d_hi, d_hi);
    const __m512d d2 = _mm512_add_pd(_mm512_permutex2var_pd(s_lo, even, s_hi), _mm512_permutex2var_pd(s_lo, odd, s_hi));
    // std::max(largest, d2) lane by lane: (largest < d2) ? d2 : largest.
    largest = _mm512_mask_blend_pd(_mm512_cmp_pd_mask(largest, d2, _CMP_LT_OQ), largest, d2);
  }
  const DriftResult tail = drift_grains_scalar(pos, angle, vel, ref, i, end, dt);
  alignas(64) double lanes[8], sums[8];
  _mm512_store_pd(lanes, largest);
  _mm512_store_pd(sums, any);
  DriftResult out{tail.finite, tail.move2};
  for (int k = 0; k < 8; ++k) {
    out.move2 = std::max(out.move2, lanes[k]);
    out.finite = out.finite && sums[k] == 0.0;
  }
  return out;
}

}  // namespace shearbox
