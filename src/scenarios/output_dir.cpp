#include "scenarios/output_dir.hpp"

#include <algorithm>
#include <array>
#include <string_view>
#include <system_error>

#include <fmt/format.h>

namespace shearbox {

namespace {

// What a run, a series or a report writes at the top of its folder. --force replaces a folder
// that holds only these: one holding anything else (the configuration being run, notes, another
// project) is not a results folder, and its files are not ours to delete.
bool written_by_shearbox(const std::filesystem::path& entry) {
  static constexpr std::array<std::string_view, 18> names = {
      "config.toml",  "summary.json", "timeseries.csv", "walls.csv",    "energy.csv",       "grains.csv",
      "contacts.csv", "grains.pvd",   "contacts.pvd",   "trajectories.csv", "snapshots",    "diagnostic",
      "report",       "checkpoint.bin", "checkpoint.prev.bin", "ensemble.csv", "ensemble.json", "sweep.json"};
  const std::string name = entry.filename().string();
  if (std::find(names.begin(), names.end(), name) != names.end()) return true;
  // A series' runs (seed_<n>/, sigma_<s>kPa/) and what an atomic write left when its run died.
  return name.starts_with("seed_") || name.starts_with("sigma_") || name.find(".tmp.") != std::string::npos;
}

}  // namespace

void prepare_output_dir(const std::filesystem::path& dir, bool force) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir)) throw UsageError(fmt::format("output '{}' exists and is not a folder", dir.string()));
    if (!fs::is_empty(dir)) {
      if (!force)
        throw UsageError(fmt::format("output folder '{}' is not empty: choose another with --out, or pass --force to "
                                     "replace its contents",
                                     dir.string()));
      for (const auto& entry : fs::directory_iterator(dir))
        if (!written_by_shearbox(entry.path()))
          throw UsageError(fmt::format("output folder '{}' holds '{}', which is not a shearbox output: --force replaces "
                                       "only a results folder's contents; choose another folder with --out",
                                       dir.string(), entry.path().filename().string()));
      for (const auto& entry : fs::directory_iterator(dir)) fs::remove_all(entry.path());
    }
  }
  if (!fs::create_directories(dir, ec) && ec)
    throw UsageError(fmt::format("output folder '{}' cannot be created: {}", dir.string(), ec.message()));
}

}  // namespace shearbox
