#pragma once
// The engine's arrays: each starts on a cache line of its own, and one of kHugePage bytes or more
// on huge pages of its own (huge_pages.hpp). Two threads that write neighbouring elements of
// one array pass the line between their cores at every write; where the program splits an array
// between the two regions of a step (World), it lines up the second region's part on a fresh
// line, and that needs the array's first element on a line boundary (malloc aligns to 16 bytes).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <new>
#include <vector>

#include "engine/huge_pages.hpp"

namespace shearbox {

inline constexpr std::size_t kCacheLine = 64;  // bytes, on every x86-64 processor

template <class T>
struct CacheLineAllocator {
  using value_type = T;
  CacheLineAllocator() = default;
  template <class U>
  CacheLineAllocator(const CacheLineAllocator<U>&) noexcept {}
  // A line more than asked, from plain operator new, rounded up to a line; the block's own address
  // is kept in the word before. (The aligned operator new made the peak at a million grains 667
  // bytes a grain instead of 517: glibc's aligned allocation does not hand big blocks back alike.)
  T* allocate(std::size_t n) {
    if (n * sizeof(T) >= kHugePage) return static_cast<T*>(allocate_huge_page_block(n * sizeof(T)));
    char* block = static_cast<char*>(::operator new(n * sizeof(T) + kCacheLine));
    char* aligned = block + (kCacheLine - reinterpret_cast<std::uintptr_t>(block) % kCacheLine);
    std::memcpy(aligned - sizeof(char*), &block, sizeof(char*));
    return reinterpret_cast<T*>(aligned);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) >= kHugePage) return free_huge_page_block(p, n * sizeof(T));
    char* block;
    std::memcpy(&block, reinterpret_cast<char*>(p) - sizeof(char*), sizeof(char*));
    ::operator delete(block);
  }
  template <class U>
  bool operator==(const CacheLineAllocator<U>&) const noexcept { return true; }
};

template <class T>
using LineAlignedVector = std::vector<T, CacheLineAllocator<T>>;

// A value on a cache line of its own: one thread's part of a per-region array of sums.
template <class T>
struct alignas(kCacheLine) OnItsOwnLine {
  T value{};
};

}  // namespace shearbox
