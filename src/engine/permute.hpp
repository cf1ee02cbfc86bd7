#pragma once
#include <cstdint>
#include <vector>

#include "engine/cache_line.hpp"

namespace shearbox {

// Reorders v by `order`: new index k takes old index order[k].
template <class T, class Allocator>
void permute_by(std::vector<T, Allocator>& v, const LineAlignedVector<std::uint32_t>& order) {
  std::vector<T, Allocator> out;  // filled as it grows: zeroing it first would cost a pass of its own
  out.reserve(order.size());
  for (std::uint32_t from : order) out.push_back(v[from]);
  v.swap(out);
}

}  // namespace shearbox
