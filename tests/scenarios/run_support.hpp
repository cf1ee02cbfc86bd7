#pragma once
// Running a shear-box configuration of configs/ for a test, and reading its summary.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "scenarios/shear_box_run.hpp"

namespace shearbox::test {

// Runs configs/<config> with the overrides into a temporary folder named after the test and
// this process (ctest runs a file's tests side by side), and returns the folder.
inline std::filesystem::path run_config(const std::string& config, const std::vector<std::string>& overrides,
                                        const std::string& name) {
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / fmt::format("shearbox_test_{}_{}", name, ::getpid());
  const ShearBoxScene box = load_shear_box(std::filesystem::path(SHEARBOX_SOURCE_DIR) / "configs" / config, overrides);
  RunOptions options;
  options.out = out;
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
