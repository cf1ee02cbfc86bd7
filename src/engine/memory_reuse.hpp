#pragma once
// The C library's allocator told to keep the memory a rebuild frees, for the next rebuild.
//
// A neighbour rebuild frees the old lists and their work arrays and allocates new ones of about
// the same size. By default glibc gives the top of its heap back to the system once more than
// 128 KB of it is free, so at 3 000 grains each rebuild faulted the same pages in again: in.shear2d
// (1 108 rebuilds) took 14 400 page faults instead of 900, and 3 to 4 % longer
// (docs/performance.md, item 47). glibc raises that limit by itself once it has freed a block it
// had mapped on its own: for a bed of a million grains its limits end near the size of the
// biggest arrays, which serves as well, and fixing them there raised the peak memory from 523 to
// 559 bytes a grain. So only beds below kReuseBelowGrains get fixed limits. The engine's arrays
// of 2 MiB or more do not come from this allocator at all (huge_pages.hpp), so it serves the
// smaller ones.
//
// Process-wide, so it is the application's call (the scenarios' make_world, the benchmarks), not
// the engine's. It leaves the allocator alone when GLIBC_TUNABLES sets any of its values.
#include <cstddef>

namespace shearbox {

inline constexpr std::size_t kReuseBelowGrains = 500000;

// For a bed of `grains` grains. Returns whether this call set the allocator's limits.
bool keep_freed_memory_for_reuse(std::size_t grains);

// True when GLIBC_TUNABLES sets any of glibc's allocator values (the user's own choice).
bool allocator_tuned_by_user();

}  // namespace shearbox
