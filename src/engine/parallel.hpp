#pragma once
// Deterministic parallel loops. Sums are taken over fixed blocks of indices and the block sums
// added in block order, so a total never depends on the number of threads.
#include <cstddef>
#include <vector>

namespace shearbox {

// Below this many items a loop runs on one thread: the fork costs more than it saves.
inline constexpr std::size_t kParallelThreshold = 20000;
inline constexpr std::size_t kReductionBlock = 4096;

// `threshold`: the loop forks from this many items (lower for heavy bodies).
template <class Body>
void parallel_for(std::size_t n, Body&& body, std::size_t threshold = kParallelThreshold) {
  if (n < threshold) {
    for (std::size_t k = 0; k < n; ++k) body(k);
    return;
  }
  const long count = static_cast<long>(n);
#pragma omp parallel for schedule(static)
  for (long k = 0; k < count; ++k) body(static_cast<std::size_t>(k));
}

// Acc must be default-constructible to zero and have operator+=.
template <class Acc, class Body>
Acc blocked_reduce(std::size_t n, Body&& body) {
  const std::size_t blocks = (n + kReductionBlock - 1) / kReductionBlock;
  std::vector<Acc> partial(blocks);
  auto block = [&](std::size_t b) {
    Acc acc{};
    const std::size_t begin = b * kReductionBlock;
    const std::size_t end = begin + kReductionBlock < n ? begin + kReductionBlock : n;
    for (std::size_t k = begin; k < end; ++k) body(acc, k);
    partial[b] = acc;
  };
  if (n < kParallelThreshold) {
    for (std::size_t b = 0; b < blocks; ++b) block(b);
  } else {
    const long count = static_cast<long>(blocks);
#pragma omp parallel for schedule(static)
    for (long b = 0; b < count; ++b) block(static_cast<std::size_t>(b));
  }
  Acc total{};
  for (const Acc& p : partial) total += p;
  return total;
}

}  // namespace shearbox
