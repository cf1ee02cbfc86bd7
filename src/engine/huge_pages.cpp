#include "engine/huge_pages.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <new>

namespace shearbox {
namespace {

std::size_t small_page() {
  static const std::size_t size = std::size_t(sysconf(_SC_PAGESIZE));
  return size;
}

std::uintptr_t round_up(std::uintptr_t value, std::size_t to) { return (value + to - 1) / to * to; }

std::atomic<std::size_t> bytes_in_use{0}, most_bytes{0};

void count_in(std::size_t length) noexcept {
  const std::size_t now = bytes_in_use.fetch_add(length) + length;
  std::size_t most = most_bytes.load();
  while (now > most && !most_bytes.compare_exchange_weak(most, now)) {
  }
}

}  // namespace

void* allocate_huge_page_block(std::size_t bytes) {
  const std::size_t length = round_up(bytes, small_page());
  // Map a huge page more than asked, then give back what lies outside the aligned block: mmap
  // itself only aligns to small pages.
  const std::size_t span = length + kHugePage;
  void* mapped = mmap(nullptr, span, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (mapped == MAP_FAILED) throw std::bad_alloc();
  const auto first = reinterpret_cast<std::uintptr_t>(mapped);
  const std::uintptr_t start = round_up(first, kHugePage), end = start + length;
  if (start > first) munmap(mapped, start - first);
  if (first + span > end) munmap(reinterpret_cast<void*>(end), first + span - end);
#if defined(MADV_HUGEPAGE)
  madvise(reinterpret_cast<void*>(start), length, MADV_HUGEPAGE);  // refused advice leaves small pages
#endif
  count_in(length);
  return reinterpret_cast<void*>(start);
}

void free_huge_page_block(void* block, std::size_t bytes) noexcept {
  const std::size_t length = round_up(bytes, small_page());
  munmap(block, length);
  bytes_in_use.fetch_sub(length);
}

HugePageBytes huge_page_bytes() noexcept { return {bytes_in_use.load(), most_bytes.load()}; }

void reset_most_huge_page_bytes() noexcept { most_bytes.store(bytes_in_use.load()); }

}  // namespace shearbox
