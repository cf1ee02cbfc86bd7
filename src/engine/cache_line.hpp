#pragma once
// Arrays that start on a cache line of their own. Two threads that write neighbouring elements of
// one array pass the line between their cores at every write; where the program splits an array
// between the two regions of a step (World), it lines up the second region's part on a fresh
// line, and that needs the array's first element on a line boundary (malloc aligns to 16 bytes).
#include <cstddef>
#include <new>
#include <vector>

namespace shearbox {

inline constexpr std::size_t kCacheLine = 64;  // bytes, on every x86-64 processor

template <class T>
struct CacheLineAllocator {
  using value_type = T;
  CacheLineAllocator() = default;
  template <class U>
  CacheLineAllocator(const CacheLineAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t{kCacheLine})); }
  void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, std::align_val_t{kCacheLine}); }
  template <class U>
  bool operator==(const CacheLineAllocator<U>&) const noexcept { return true; }
};

template <class T>
using LineAlignedVector = std::vector<T, CacheLineAllocator<T>>;

}  // namespace shearbox
