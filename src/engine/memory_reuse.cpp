#include "engine/memory_reuse.hpp"

#include <cstdlib>
#include <cstring>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace shearbox {

bool allocator_tuned_by_user() {
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  return tunables && std::strstr(tunables, "glibc.malloc.");
}

bool keep_freed_memory_for_reuse(std::size_t grains) {
#if defined(__GLIBC__)
  if (grains >= kReuseBelowGrains || allocator_tuned_by_user()) return false;
  // The values glibc's own adjustment reaches at most (its largest mapping threshold, and twice
  // it for the trim): blocks up to 32 MB come from the heap and are reused, bigger ones are
  // mapped and given back when freed, and the heap keeps up to 64 MB free.
  constexpr int kMapAbove = 32 * 1024 * 1024;
  constexpr int kKeepFree = 2 * kMapAbove;
  return mallopt(M_MMAP_THRESHOLD, kMapAbove) == 1 && mallopt(M_TRIM_THRESHOLD, kKeepFree) == 1;
#else
  (void)grains;
  return false;
#endif
}

}  // namespace shearbox
