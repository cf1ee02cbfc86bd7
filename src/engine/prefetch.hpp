#pragma once
// Software prefetch for the vector kernels' passes over long candidate lists (PairView::prefetch):
// a big bed streams its candidate arrays from memory, more of them at once than the hardware
// prefetcher follows.
#include <xmmintrin.h>

#include <cstddef>
#include <cstdint>

namespace shearbox {

// kPrefetchAhead candidates ahead of a pass that takes eight at a time from k, the line of each
// array that will hold them: a line of doubles every eight candidates, of indices every sixteen,
// of flags every sixty-four.
inline constexpr std::size_t kPrefetchAhead = 128;
// The address is found in integers: near the end of a run it may lie past the array (a prefetch
// never faults), where pointer arithmetic would be undefined.
// Forced inline: GCC finds a function that only prefetches free of side effects, and where it
// does not inline it, it drops the call. The AVX-512 passes, which call prefetch_lines() straight
// from the pass, prefetched nothing from session 8 (when these helpers lost the AVX-512 target
// attribute) to session 15; bench/prefetch_check.py now fails if that happens again
// (docs/performance.md, item 42).
template <class T>
__attribute__((always_inline)) inline void prefetch_line(const T* array, std::size_t k) {
  constexpr std::size_t per_line = 64 / sizeof(T);
  const std::size_t f = k + kPrefetchAhead;
  if (f % per_line >= 8) return;
  const std::uintptr_t at = reinterpret_cast<std::uintptr_t>(array) + f * sizeof(T);
  _mm_prefetch(reinterpret_cast<const char*>(at), _MM_HINT_T0);
}
template <class... T>
__attribute__((always_inline)) inline void prefetch_lines(std::size_t k, const T*... arrays) {
  (prefetch_line(arrays, k), ...);
}

// Every line of array[begin, end) asked for at once: a short run that the other core wrote last,
// whose lines a pass would otherwise miss a block at a time, one wait after another.
template <class T>
__attribute__((always_inline)) inline void prefetch_run(const T* array, std::size_t begin, std::size_t end) {
  if (begin >= end) return;
  const std::uintptr_t first = reinterpret_cast<std::uintptr_t>(array + begin) & ~std::uintptr_t(63);
  const std::uintptr_t last = reinterpret_cast<std::uintptr_t>(array + end);
  for (std::uintptr_t at = first; at < last; at += 64) _mm_prefetch(reinterpret_cast<const char*>(at), _MM_HINT_T0);
}
template <class... T>
__attribute__((always_inline)) inline void prefetch_runs(std::size_t begin, std::size_t end, const T*... arrays) {
  (prefetch_run(arrays, begin, end), ...);
}

}  // namespace shearbox
