#pragma once
// The inner loop of the neighbour search (NeighborList::search): which grains of a few runs of
// the cell grid's items are the partners of one grain. The grid keeps its grains' positions and
// radii in item order, so that a run is read as contiguous arrays; the AVX-512 loop takes eight
// items at a time and packs the partners it finds without a branch per item, where the scalar
// loop takes two branches an item that go either way (in.shear2d explicit, the pair search
// alternated with the loop it replaced: 269-328 -> 174-220 us a rebuild on one thread, 153-183 ->
// 106-128 on two). Both find the same partners, in the same order, from the same arithmetic.
#include <cstddef>
#include <cstdint>

#include "engine/vector_isa.hpp"

namespace shearbox {

// The grain whose partners are sought, and the reach beyond the two radii (the skin).
struct PartnerQuery {
  std::uint32_t index;
  double x, y, radius, skin;
};

// The grid's items, cell by cell: each one's grain index, centre and radius.
struct GridItems {
  const std::uint32_t* index;
  const double *x, *y, *radius;
};

// A vector loop may read this many items past a run's end: the grid's arrays are padded so.
inline constexpr std::size_t kPartnerSearchPadding = 16;

// Writes to `out` the grains of the runs [begin[r], end[r]) of `items` (r < runs), run by run in
// item order, that have an index above the query's and whose centre is closer to its centre than
// the two radii plus the skin; returns how many. `out` must have room for every item of the runs
// plus kPartnerSearchPadding.
using PartnerSearch = std::size_t (*)(const PartnerQuery& query, const GridItems& items, const std::uint32_t* begin,
                                      const std::uint32_t* end, std::size_t runs, std::uint32_t* out);

std::size_t partners_in_runs_scalar(const PartnerQuery&, const GridItems&, const std::uint32_t*, const std::uint32_t*,
                                    std::size_t, std::uint32_t*);
std::size_t partners_in_runs_avx512(const PartnerQuery&, const GridItems&, const std::uint32_t*, const std::uint32_t*,
                                    std::size_t, std::uint32_t*);

// The search of `isa`, which this processor must have; AVX2 has no instruction to pack the
// partners found, and takes the scalar loop.
PartnerSearch partner_search(VectorIsa isa);

}  // namespace shearbox
