#include "scenarios/output_dir.hpp"

#include <fmt/format.h>

namespace shearbox {

void prepare_output_dir(const std::filesystem::path& dir, bool force) {
  namespace fs = std::filesystem;
  if (fs::exists(dir)) {
    if (!fs::is_directory(dir)) throw UsageError(fmt::format("output '{}' exists and is not a folder", dir.string()));
    if (!fs::is_empty(dir)) {
      if (!force)
        throw UsageError(fmt::format("output folder '{}' is not empty: choose another with --out, or pass --force to "
                                     "replace its contents",
                                     dir.string()));
      for (const auto& entry : fs::directory_iterator(dir)) fs::remove_all(entry.path());
    }
  }
  fs::create_directories(dir);
}

}  // namespace shearbox
