#include "engine/partner_search.hpp"

namespace shearbox {

std::size_t partners_in_runs_scalar(const PartnerQuery& q, const GridItems& items, const std::uint32_t* begin,
                                    const std::uint32_t* end, std::size_t runs, std::uint32_t* out) {
  std::size_t found = 0;
  for (std::size_t r = 0; r < runs; ++r)
    for (std::uint32_t s = begin[r]; s < end[r]; ++s) {
      const std::uint32_t j = items.index[s];
      if (j <= q.index) continue;
      const double dx = items.x[s] - q.x, dy = items.y[s] - q.y;
      const double reach = q.radius + items.radius[s] + q.skin;
      if (dx * dx + dy * dy < reach * reach) out[found++] = j;
    }
  return found;
}

PartnerSearch partner_search(VectorIsa isa) {
  return isa == VectorIsa::avx512 ? partners_in_runs_avx512 : partners_in_runs_scalar;
}

}  // namespace shearbox
