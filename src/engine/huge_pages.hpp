#pragma once
// Big arrays on the processor's 2 MiB pages.
//
// A step of a million grains reads its grains' records in contact order, all over arrays of 16 to
// 32 MB each. On 4 KiB pages that is a translation miss for nearly every grain: the processor's
// second-level TLB maps a few thousand pages, 16 MB at most, against 400 MB of arrays. Linux
// backs a mapping with 2 MiB pages where the program asks for them (when
// /sys/kernel/mm/transparent_hugepage/enabled says madvise, as on this project's machines; with
// always it needs no asking) and the range is aligned to them, so
// blocks of kHugePage or more get a mapping of their own, aligned, with that advice
// (docs/performance.md, item 56). The same advice on blocks from malloc raised the peak at a
// million grains from 493 to 555 bytes a grain: the heap reuses advised memory for other blocks,
// and a small block's first write there faults in a whole huge page. The advice is only advice:
// where the kernel has no huge page to give, or was told never to, the block is the same memory
// on small pages.
#include <cstddef>

namespace shearbox {

inline constexpr std::size_t kHugePage = std::size_t(2) << 20;  // bytes

// `bytes` (> 0) of zeroed memory, starting on a kHugePage boundary; throws std::bad_alloc when
// the system has none. Its last part, short of a whole huge page, is on small pages: no memory is
// spent on rounding up.
void* allocate_huge_page_block(std::size_t bytes);

// Gives back a block from allocate_huge_page_block, with the same `bytes`.
void free_huge_page_block(void* block, std::size_t bytes) noexcept;

// The bytes in such blocks, now and at most since the last reset_most_huge_page_bytes(): most of
// a big bed's memory, so a rebuild's peak can be told from its lists' own size (the tests).
struct HugePageBytes {
  std::size_t in_use = 0, most = 0;
};
HugePageBytes huge_page_bytes() noexcept;
void reset_most_huge_page_bytes() noexcept;

}  // namespace shearbox
