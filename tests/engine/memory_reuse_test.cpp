// keep_freed_memory_for_reuse (engine/memory_reuse.hpp): for a bed below kReuseBelowGrains, memory
// a rebuild frees is kept for the next one, so that allocating it again faults no page in, while
// blocks above 32 MB are still given back to the system; a bigger bed leaves glibc to itself.
// Page faults are counted by the kernel (getrusage), so the tests do not depend on the machine's
// speed.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "engine/memory_reuse.hpp"

namespace shearbox::test {
namespace {

long minor_faults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

// Allocates `count` blocks of `bytes`, writes every page of each, frees them all (last first, so
// that the freed memory joins the top of the heap, as a rebuild's arrays do); returns the page
// faults this took.
long faults_to_fill_and_free(std::size_t count, std::size_t bytes) {
  const long before = minor_faults();
  std::vector<char*> blocks(count);
  for (char*& b : blocks) {
    b = static_cast<char*>(std::malloc(bytes));
    std::memset(b, 1, bytes);
    asm volatile("" : : "r"(b) : "memory");  // the writes must happen
  }
  for (std::size_t k = count; k-- > 0;) std::free(blocks[k]);
  return minor_faults() - before;
}

#if defined(__SANITIZE_ADDRESS__) || !defined(__GLIBC__)
#define SHEARBOX_OWN_ALLOCATOR 0
#else
#define SHEARBOX_OWN_ALLOCATOR 1
#endif

TEST(MemoryReuse, FreedBlocksAreReusedWithoutFaultingPagesIn) {
  if (!SHEARBOX_OWN_ALLOCATOR) GTEST_SKIP() << "the sanitizer's allocator replaces glibc's";
  if (allocator_tuned_by_user()) GTEST_SKIP() << "GLIBC_TUNABLES sets the allocator";
  ASSERT_TRUE(keep_freed_memory_for_reuse(3000));
  // 8 MB in blocks of 64 KB (a 3 000-grain list's arrays are 30 to 60 KB): 2 048 pages of 4 KB.
  constexpr std::size_t kBlocks = 128, kBytes = 64 * 1024, kPages = kBlocks * kBytes / 4096;
  faults_to_fill_and_free(kBlocks, kBytes);  // the heap grows to its size once
  const long again = faults_to_fill_and_free(kBlocks, kBytes);
  EXPECT_LT(again, long(kPages / 8)) << "the freed heap was given back and faulted in again";
}

TEST(MemoryReuse, BlocksAbove32MegabytesAreStillGivenBack) {
  if (!SHEARBOX_OWN_ALLOCATOR) GTEST_SKIP() << "the sanitizer's allocator replaces glibc's";
  if (allocator_tuned_by_user()) GTEST_SKIP() << "GLIBC_TUNABLES sets the allocator";
  ASSERT_TRUE(keep_freed_memory_for_reuse(3000));
  constexpr std::size_t kBytes = 40u << 20, kPages = kBytes / 4096;  // 10 240 pages
  faults_to_fill_and_free(1, kBytes);
  // A mapped block comes back as fresh pages, each faulted in when written (a huge page faults
  // in 512 at once, so the bound is loose).
  EXPECT_GT(faults_to_fill_and_free(1, kBytes), long(kPages / 1024)) << "a 40 MB block was kept after it was freed";
}

TEST(MemoryReuse, LeavesTheAllocatorAloneWhenTheUserTunesIt) {
  const char* before = std::getenv("GLIBC_TUNABLES");
  const std::string saved = before ? before : "";
  setenv("GLIBC_TUNABLES", "glibc.malloc.trim_threshold=131072", 1);
  EXPECT_FALSE(keep_freed_memory_for_reuse(3000));
  if (before) setenv("GLIBC_TUNABLES", saved.c_str(), 1); else unsetenv("GLIBC_TUNABLES");
}

TEST(MemoryReuse, LeavesTheAllocatorAloneForABigBed) {
  // glibc's own adjustment serves a big bed, with a lower peak (memory_reuse.hpp).
  EXPECT_FALSE(keep_freed_memory_for_reuse(kReuseBelowGrains));
  EXPECT_FALSE(keep_freed_memory_for_reuse(1000000));
}

}  // namespace
}  // namespace shearbox::test
