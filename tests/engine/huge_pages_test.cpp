// The engine's big arrays (cache_line.hpp, huge_pages.hpp): from kHugePage bytes on they start on a
// huge page, come zeroed, get huge pages where the kernel gives them, and are unmapped when freed.
#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

#include "engine/cache_line.hpp"
#include "engine/huge_pages.hpp"

namespace shearbox::test {
namespace {

std::uintptr_t address(const void* p) { return reinterpret_cast<std::uintptr_t>(p); }

// The kB of the mapping holding `p` that sit on huge pages (AnonHugePages of /proc/self/smaps),
// or -1 when no mapping holds it.
long huge_kb_of_mapping(const void* p) {
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    std::uintptr_t from = 0, to = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> from >> dash >> to && dash == '-' && line.find(':') > line.find(' ')) {
      inside = from <= address(p) && address(p) < to;
      continue;
    }
    if (inside && line.rfind("AnonHugePages:", 0) == 0) return std::stol(line.substr(14));
  }
  return -1;
}

bool kernel_gives_huge_pages_on_advice() {
  std::ifstream f("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string s;
  std::getline(f, s);
  return s.find("[always]") != std::string::npos || s.find("[madvise]") != std::string::npos;
}

TEST(HugePages, BigArraysStartOnAHugePageAndComeZeroed) {
  const std::size_t n = 3 * kHugePage / sizeof(double) + 5;  // three huge pages and a bit
  LineAlignedVector<double> big(n);
  EXPECT_EQ(address(big.data()) % kHugePage, 0u);
  EXPECT_TRUE(std::all_of(big.begin(), big.end(), [](double x) { return x == 0.0; }));
  // Grown past a huge page from small: moved to a block of its own, the values kept.
  LineAlignedVector<std::uint32_t> grown;
  for (std::uint32_t k = 0; k < kHugePage; ++k) grown.push_back(k);
  EXPECT_EQ(address(grown.data()) % kHugePage, 0u);
  for (std::uint32_t k = 0; k < kHugePage; k += 4099) ASSERT_EQ(grown[k], k);
  // A small array stays with the C library's allocator: on a line only.
  LineAlignedVector<double> small(1000, 1.0);
  EXPECT_EQ(address(small.data()) % kCacheLine, 0u);
}

TEST(HugePages, BigArraysGetHugePagesWhereTheKernelGivesThem) {
  if (!kernel_gives_huge_pages_on_advice()) GTEST_SKIP() << "transparent huge pages are off on this kernel";
  LineAlignedVector<double> big(4 * kHugePage / sizeof(double), 1.0);  // written through
  const long kb = huge_kb_of_mapping(big.data());
  ASSERT_GE(kb, 0) << "no mapping holds the array";
  // All four huge pages are whole and aligned; the kernel may lack one or two at a busy moment.
  EXPECT_GE(kb, 2 * long(kHugePage / 1024));
}

TEST(HugePages, AFreedBigArrayIsGivenBackToTheSystem) {
  const long page = sysconf(_SC_PAGESIZE);
  unsigned char resident = 0;
  void* start = nullptr;
  {
    LineAlignedVector<double> big(kHugePage / sizeof(double) + 1, 2.0);
    start = big.data();
    ASSERT_EQ(mincore(start, std::size_t(page), &resident), 0);
  }
  // mincore fails with ENOMEM on an address no mapping holds.
  errno = 0;
  EXPECT_EQ(mincore(start, std::size_t(page), &resident), -1);
  EXPECT_EQ(errno, ENOMEM);
}

}  // namespace
}  // namespace shearbox::test
