// grain_kernels.hpp's passes four grains at a time with AVX2, for processors without AVX-512
// (grain_kernels_avx512.cpp takes eight). A velocity is four doubles (vx, vy, w and the sweeps'
// record of its changes), a position two: four grains are four and two vectors.
#include <immintrin.h>

#include <algorithm>

#include "engine/grain_kernels.hpp"
#include "engine/vector_isa.hpp"

namespace shearbox {

static_assert(sizeof(Velocity) == 4 * sizeof(double) && sizeof(Position) == 2 * sizeof(double),
              "grains are read as 4 and 2 doubles");

SHEARBOX_AVX2 void start_grains_avx2(Velocity* vel, Velocity* vel_old, std::size_t begin, std::size_t end, double dt,
                                     Vec2 g) {
  // A velocity is one vector, vx vy w moved: its lanes of vx and vy take the gravity step (the
  // spin's is left as it is, not added a zero: -0 + 0 is +0) and the step's record of changes
  // starts at 0.
  const double gx = dt * g.x, gy = dt * g.y;
  const __m256d step = _mm256_set_pd(0, 0, gy, gx), zero = _mm256_setzero_pd();
  std::size_t i = begin;
  for (; i + 4 <= end; i += 4) {
    double* v = &vel[i].vx;
    double* old = &vel_old[i].vx;
    for (int k = 0; k < 4; ++k) {
      const __m256d a = _mm256_loadu_pd(v + 4 * k);
      _mm256_storeu_pd(old + 4 * k, a);
      _mm256_storeu_pd(v + 4 * k, _mm256_blend_pd(_mm256_blend_pd(a, _mm256_add_pd(a, step), 0b0011), zero, 0b1000));
    }
  }
  start_grains_scalar(vel, vel_old, i, end, dt, g);
}

SHEARBOX_AVX2 DriftResult drift_grains_avx2(Position* pos, double* angle, const Velocity* vel, const Position* ref,
                                            std::size_t begin, std::size_t end, double dt) {
  const __m256d step = _mm256_set1_pd(dt);
  __m256d any = _mm256_setzero_pd(), largest = _mm256_setzero_pd();
  std::size_t i = begin;
  for (; i + 4 <= end; i += 4) {
    const double* v = &vel[i].vx;
    // (vx, vy) of grains 0-1 and 2-3, laid out as the positions, and the four spins.
    const __m256d a = _mm256_loadu_pd(v), b = _mm256_loadu_pd(v + 4), c = _mm256_loadu_pd(v + 8),
                  d = _mm256_loadu_pd(v + 12);
    const __m256d v_lo = _mm256_permute2f128_pd(a, b, 0x20), v_hi = _mm256_permute2f128_pd(c, d, 0x20);
    // (w, moved) of grains 0, 1 and 2, 3, then the spins w0 w2 w1 w3 put in order.
    const __m256d w_ab = _mm256_permute2f128_pd(a, b, 0x31), w_cd = _mm256_permute2f128_pd(c, d, 0x31);
    const __m256d w = _mm256_permute4x64_pd(_mm256_unpacklo_pd(w_ab, w_cd), 0b11011000);
    double* p = &pos[i].x;
    const __m256d p_lo = _mm256_add_pd(_mm256_loadu_pd(p), _mm256_mul_pd(step, v_lo));
    const __m256d p_hi = _mm256_add_pd(_mm256_loadu_pd(p + 4), _mm256_mul_pd(step, v_hi));
    const __m256d turn = _mm256_add_pd(_mm256_loadu_pd(angle + i), _mm256_mul_pd(step, w));
    _mm256_storeu_pd(p, p_lo);
    _mm256_storeu_pd(p + 4, p_hi);
    _mm256_storeu_pd(angle + i, turn);
    // Every term is 0 when finite; a NaN anywhere makes the sum NaN, whatever the order.
    any = _mm256_add_pd(any, _mm256_add_pd(_mm256_add_pd(_mm256_sub_pd(p_lo, p_lo), _mm256_sub_pd(p_hi, p_hi)),
                                           _mm256_sub_pd(turn, turn)));
    const double* r = &ref[i].x;
    const __m256d d_lo = _mm256_sub_pd(p_lo, _mm256_loadu_pd(r)), d_hi = _mm256_sub_pd(p_hi, _mm256_loadu_pd(r + 4));
    // dx*dx + dy*dy of grains 0, 2, 1 and 3 (the order does not matter to a maximum).
    const __m256d d2 = _mm256_hadd_pd(_mm256_mul_pd(d_lo, d_lo), _mm256_mul_pd(d_hi, d_hi));
    // std::max(largest, d2) lane by lane: (largest < d2) ? d2 : largest.
    largest = _mm256_blendv_pd(largest, d2, _mm256_cmp_pd(largest, d2, _CMP_LT_OQ));
  }
  const DriftResult tail = drift_grains_scalar(pos, angle, vel, ref, i, end, dt);
  alignas(32) double lanes[4], sums[4];
  _mm256_store_pd(lanes, largest);
  _mm256_store_pd(sums, any);
  DriftResult out{tail.finite, tail.move2};
  for (int k = 0; k < 4; ++k) {
    out.move2 = std::max(out.move2, lanes[k]);
    out.finite = out.finite && sums[k] == 0.0;
  }
  return out;
}

}  // namespace shearbox
