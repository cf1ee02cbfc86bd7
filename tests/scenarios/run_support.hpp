#pragma once
// Running a shear-box configuration of configs/ for a test, and reading its summary.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenarios/load.hpp"
#include "scenarios/shear_box/shear_box_run.hpp"
#include "scratch_files.hpp"

namespace shearbox::test {

// Runs configs/<config> with the overrides into a scratch folder, and returns the folder (removed
// when the caller lets it go).
inline ScratchDir run_config(const std::string& config, const std::vector<std::string>& overrides,
                             const std::string& name) {
  ScratchDir out(name);
  const ShearBoxScene box = load_shear_box(std::filesystem::path(SHEARBOX_SOURCE_DIR) / "configs" / config, overrides);
  RunOptions options;
  options.out = out.path();
  options.force = true;
  options.quiet = true;
  run_shear_box(box, options);
  return out;
}

inline nlohmann::json read_summary(const std::filesystem::path& dir) {
  std::ifstream in(dir / "summary.json");
  return nlohmann::json::parse(in);
}

}  // namespace shearbox::test
