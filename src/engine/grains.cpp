#include "engine/grains.hpp"

#include "engine/permute.hpp"

namespace shearbox {

void Grains::permute(const LineAlignedVector<std::uint32_t>& order) {
  permute_by(pos, order);
  permute_by(vel, order);
  permute_by(angle, order);
  permute_by(radius, order);
  permute_by(inverse, order);
  permute_by(material, order);
  permute_by(id, order);
  permute_by(tag, order);
}

}  // namespace shearbox
