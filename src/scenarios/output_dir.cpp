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
constexpr std::array<std::string_view, 18> kOutputs = {
    "config.toml",      "summary.json", "timeseries.csv", "walls.csv",      "energy.csv",          "grains.csv",
    "contacts.csv",     "grains.pvd",   "contacts.pvd",   "trajectories.csv", "snapshots",         "diagnostic",
    "report",           "checkpoint.bin", "checkpoint.prev.bin", "ensemble.csv", "ensemble.json",  "sweep.json"};

bool all_digits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

bool written_by_shearbox(const std::string& name) {
  if (std::find(kOutputs.begin(), kOutputs.end(), name) != kOutputs.end()) return true;
  // A series' runs: seed_<n>/ and sigma_<stress>kPa/.
  if (name.starts_with("seed_")) return all_digits(std::string_view(name).substr(5));
  if (name.starts_with("sigma_") && name.ends_with("kPa")) return name.size() > 9;
  // What an atomic write left when its run died: <output>.tmp.<pid>.<count>.
  const std::size_t tmp = name.find(".tmp.");
  return tmp != std::string::npos && std::find(kOutputs.begin(), kOutputs.end(), name.substr(0, tmp)) != kOutputs.end();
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
        if (!written_by_shearbox(entry.path().filename().string()))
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
