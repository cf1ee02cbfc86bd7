#pragma once
#include <cstdint>
#include <vector>

namespace shearbox {

// Reorders v by `order`: new index k takes old index order[k].
template <class T>
void permute_by(std::vector<T>& v, const std::vector<std::uint32_t>& order) {
  std::vector<T> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
  v.swap(out);
}

}  // namespace shearbox
