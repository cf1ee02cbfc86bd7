#include "output/json_file.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "output/atomic_file.hpp"

namespace shearbox {
namespace {

void check_finite(const nlohmann::json& value, const std::string& key, const std::filesystem::path& file) {
  if (value.is_number_float()) {
    const double d = value.get<double>();
    if (!std::isfinite(d))
      throw std::runtime_error(fmt::format("{}: key '{}': value {} is not finite", file.string(),
                                           key.empty() ? "(root)" : key, d));
  } else if (value.is_object()) {
    for (const auto& [name, item] : value.items())
      check_finite(item, key.empty() ? name : key + "." + name, file);
  } else if (value.is_array()) {
    for (std::size_t k = 0; k < value.size(); ++k)
      check_finite(value[k], fmt::format("{}[{}]", key, k), file);
  }
}

}  // namespace

void write_json_atomically(const std::filesystem::path& path, const nlohmann::json& value) {
  check_finite(value, "", path);
  write_file_atomically(path, value.dump(2) + "\n");
}

}  // namespace shearbox
