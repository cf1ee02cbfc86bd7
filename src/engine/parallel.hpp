#pragma once
// Deterministic parallel loops. Sums are taken over fixed blocks of indices and the block sums
// added in block order, so a total never depends on the number of threads.
#include <cstddef>
#include <vector>

namespace shearbox {

// Below this many items a loop runs on one thread: the fork costs more than it saves.
inline constexpr std::size_t kParallelThreshold = 20000;
inline constexpr std::size_t kReductionBlock = 4096;

template <class Body>
void parallel_for(std::size_t n, Body&& body) {
  const long count = static_cast<long>(n);
#pragma omp parallel for schedule(static) if (n >= kParallelThreshold)
  for (long k = 0; k < count; ++k) body(static_cast<std::size_t>(k));
}

// Acc must be default-constructible to zero and have operator+=.
template <class Acc, class Body>
Acc blocked_reduce(std::size_t n, Body&& body) {
  const std::size_t blocks = (n + kReductionBlock - 1) / kReductionBlock;
  std::vector<Acc> partial(blocks);
  const long count = static_cast<long>(blocks);
#pragma omp parallel for schedule(static) if (n >= kParallelThreshold)
  for (long b = 0; b < count; ++b) {
    Acc acc{};
    const std::size_t begin = static_cast<std::size_t>(b) * kReductionBlock;
    const std::size_t end = begin + kReductionBlock < n ? begin + kReductionBlock : n;
    for (std::size_t k = begin; k < end; ++k) body(acc, k);
    partial[static_cast<std::size_t>(b)] = acc;
  }
  Acc total{};
  for (const Acc& p : partial) total += p;
  return total;
}

}  // namespace shearbox
