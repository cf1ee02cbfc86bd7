// partner_search.hpp's loop eight items at a time with AVX-512, in the scalar loop's arithmetic
// (no fused multiply-add: the project builds with -ffp-contract=off), so each lane decides as
// the scalar loop does. It carries its own target attribute, as the other vector kernels do.
#include <immintrin.h>

// GCC 12's own AVX-512 headers trip its -W(maybe-)uninitialized (their _mm512_undefined_* inputs).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif

#include "engine/partner_search.hpp"

namespace shearbox {
namespace {

struct Lanes {
  __m512i index;
  __m512d x, y, radius, skin;
};

// Items [s, s + 8) of a run ending at `end` (fewer at its end): the partners among them packed
// at out[found], with all sixteen lanes stored (out has the room); returns the new count.
SHEARBOX_AVX512 inline std::size_t eight_items(const Lanes& q, const GridItems& items, std::uint32_t s,
                                               std::uint32_t end, std::uint32_t* out, std::size_t found) {
  const std::uint32_t left = end - s;
  const auto in_run = static_cast<__mmask16>(left >= 8 ? 0xffu : (1u << left) - 1u);
  const __m512i j = _mm512_maskz_loadu_epi32(in_run, items.index + s);
  const __mmask16 above = _mm512_mask_cmpgt_epu32_mask(in_run, j, q.index);
  // Lanes past the run read the padding or the next run's items; `above` leaves them out.
  const __m512d dx = _mm512_sub_pd(_mm512_loadu_pd(items.x + s), q.x);
  const __m512d dy = _mm512_sub_pd(_mm512_loadu_pd(items.y + s), q.y);
  const __m512d reach = _mm512_add_pd(_mm512_add_pd(q.radius, _mm512_loadu_pd(items.radius + s)), q.skin);
  const __m512d d2 = _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy));
  const __mmask8 near = _mm512_mask_cmp_pd_mask(static_cast<__mmask8>(above), d2, _mm512_mul_pd(reach, reach), _CMP_LT_OQ);
  // Packed in a register, then stored whole: a packing store to memory was slower here (the pair
  // search 188-190 against 179-183 us a rebuild on one thread).
  _mm512_storeu_si512(out + found, _mm512_maskz_compress_epi32(near, j));
  return found + static_cast<std::size_t>(__builtin_popcount(near));
}

}  // namespace

SHEARBOX_AVX512 std::size_t partners_in_runs_avx512(const PartnerQuery& query, const GridItems& items,
                                                    const std::uint32_t* begin, const std::uint32_t* end,
                                                    std::size_t runs, std::uint32_t* out) {
  const Lanes q{_mm512_set1_epi32(static_cast<int>(query.index)), _mm512_set1_pd(query.x), _mm512_set1_pd(query.y),
                _mm512_set1_pd(query.radius), _mm512_set1_pd(query.skin)};
  std::size_t found = 0;
  for (std::size_t r = 0; r < runs; ++r) {
    for (std::uint32_t s = begin[r]; s < end[r]; s += 8) found = eight_items(q, items, s, end[r], out, found);
  }
  return found;
}

}  // namespace shearbox
