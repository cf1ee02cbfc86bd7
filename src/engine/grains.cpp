#include "engine/grains.hpp"

namespace shearbox {
namespace {
template <class T>
void reorder(std::vector<T>& v, const std::vector<std::uint32_t>& order) {
  std::vector<T> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
  v.swap(out);
}
}  // namespace

void Grains::permute(const std::vector<std::uint32_t>& order) {
  reorder(pos, order);
  reorder(vel, order);
  reorder(angle, order);
  reorder(radius, order);
  reorder(inv_mass, order);
  reorder(inv_inertia, order);
  reorder(material, order);
  reorder(id, order);
  reorder(tag, order);
}

}  // namespace shearbox
