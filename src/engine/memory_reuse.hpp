#pragma once
// The C library's allocator told to keep the memory a rebuild frees, for the next rebuild.
//
// A neighbour rebuild frees the old lists and their work arrays and allocates new ones of about
// the same size. By default glibc gives the top of its heap back to the system once more than
// 128 KB of it is free, so at 3 000 grains each rebuild faulted the same pages in again: in.shear2d
// (1 108 rebuilds) took 14 400 page faults instead of 900, and about 7 % longer
// (docs/performance.md, item 47). glibc raises that limit by itself only once it has freed a block
// it had mapped on its own (128 KB and up), which big beds do and small ones never do.
//
// Process-wide, so an application calls it once at its start (the command line, the benchmarks),
// not the engine. It leaves the allocator alone when GLIBC_TUNABLES sets any of its own values.
namespace shearbox {

// Returns whether the allocator was changed.
bool keep_freed_memory_for_reuse();

}  // namespace shearbox
