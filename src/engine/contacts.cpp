#include "engine/contacts.hpp"

#include "engine/permute.hpp"

namespace shearbox {

void ContactSet::permute(const std::vector<std::uint32_t>& order) {
  for_each_array([&](auto& v) { permute_by(v, order); });
}

}  // namespace shearbox
