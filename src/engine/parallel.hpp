#pragma once
// Deterministic parallel loops. Sums are taken over fixed blocks of indices and the block sums
// added in block order, so a total never depends on the number of threads.
#include <omp.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <thread>
#include <vector>

namespace shearbox {

// Below this many items a loop runs on one thread: the fork costs more than it saves.
inline constexpr std::size_t kParallelThreshold = 20000;
inline constexpr std::size_t kReductionBlock = 4096;
// A neighbour rebuild's heavier loops over the candidates fork from this many, not
// kParallelThreshold: the other thread has nothing to do but wait for them, and at 3 000 grains
// (8 800 candidates) the fork pays (over in.shear2d explicit's 1 108 rebuilds: applying the
// history 114-120 -> 68-74 ms, the colouring 236-254 -> 202-218 ms).
inline constexpr std::size_t kRebuildForkPairs = 2048;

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

// Runs first() and second(), at once on two threads when `together` and the program has two,
// else one after the other. The two must touch different data. An exception from either comes
// out here, first()'s if both throw.
template <class First, class Second>
void run_both(bool together, First&& first, Second&& second) {
  std::exception_ptr error[2];
  auto guarded = [&](int which) {
    try {
      if (which == 0) {
        first();
      } else {
        second();
      }
    } catch (...) {
      error[which] = std::current_exception();
    }
  };
  if (together && omp_get_max_threads() > 1) {
#pragma omp parallel num_threads(2)
    {
      if (omp_get_num_threads() == 1) {
        guarded(0), guarded(1);
      } else {
        guarded(omp_get_thread_num());
      }
    }
  } else {
    guarded(0), guarded(1);
  }
  for (const std::exception_ptr& e : error)
    if (e) std::rethrow_exception(e);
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

// Spins until ready() holds. The waits of a step's passes are microseconds, and a barrier of
// OpenMP costs a system call (a futex wake), which on this project's virtual machines costs more
// than a microsecond (docs/performance.md); so the threads of a step wait by spinning, and yield
// their core once a wait grows long (the machine may run more threads than it has cores).
template <class Ready>
void spin_until(Ready&& ready) {
  for (int spins = 0; !ready(); ++spins) {
    if (spins < 4096) {
#if defined(__x86_64__) || defined(__i386__)
      __builtin_ia32_pause();
#endif
    } else {
      std::this_thread::yield();
    }
  }
}

// A one-way signal from one thread of a team to another within a pass: the sender posts a number
// (the pass's, never 0), the receiver waits until it sees that number. Only the receiver waits,
// and only if it gets there first. A copy starts unposted: a signal belongs to the pass under way.
class PassSignal {
 public:
  PassSignal() = default;
  PassSignal(const PassSignal&) {}
  PassSignal& operator=(const PassSignal&) {
    value_.store(0, std::memory_order_relaxed);
    return *this;
  }
  void post(std::uint64_t pass) { value_.store(pass, std::memory_order_release); }
  void wait(std::uint64_t pass) const {
    spin_until([&] { return value_.load(std::memory_order_acquire) == pass; });
  }

 private:
  std::atomic<std::uint64_t> value_{0};
};

// A barrier of the two threads of a step (thread numbers 0 and 1), waiting as spin_until() does.
// Each thread counts the barriers it has reached, in a cache line of its own, and waits until the
// other's count has caught up: what either wrote before the barrier is visible to both after it.
// A copy starts from no barrier reached.
class PairBarrier {
 public:
  PairBarrier() = default;
  PairBarrier(const PairBarrier&) {}
  PairBarrier& operator=(const PairBarrier&) {
    for (Count& c : reached_) c.n.store(0, std::memory_order_relaxed);
    return *this;
  }
  void wait(int thread) {
    Count& mine = reached_[thread & 1];
    const Count& other = reached_[(thread & 1) ^ 1];
    const std::uint64_t n = mine.n.load(std::memory_order_relaxed) + 1;
    mine.n.store(n, std::memory_order_release);
    spin_until([&] { return other.n.load(std::memory_order_acquire) >= n; });
  }

 private:
  struct alignas(64) Count {
    std::atomic<std::uint64_t> n{0};
  };
  Count reached_[2];
};

}  // namespace shearbox
