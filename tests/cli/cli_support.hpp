#pragma once
// Helpers of the command-line tests: running the built program.
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "scratch_files.hpp"

namespace shearbox::test {

struct ProgramResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

inline std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out.append(c == '\'' ? std::string_view("'\\''") : std::string_view(&c, 1));
  out += '\'';
  return out;
}

// Runs the built program with `args` in folder `cwd`.
inline ProgramResult run_program(const std::vector<std::string>& args, const std::filesystem::path& cwd) {
  const std::filesystem::path log = cwd / fmt::format("program_{}.log", ::getpid());
  // fmt rather than string concatenation: GCC 12's -Wrestrict misfires on the latter.
  std::string cmd = fmt::format("cd {} && {}", shell_quote(cwd.string()), shell_quote(SHEARBOX_BINARY));
  for (const std::string& a : args) cmd += fmt::format(" {}", shell_quote(a));
  cmd += fmt::format(" > {} 2>&1", shell_quote(log.string()));
  const int status = std::system(cmd.c_str());
  ProgramResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.output = read_text(log);
  std::filesystem::remove(log);
  return r;
}

// Runs configs/normal-load.toml, made small and quick (300 grains in a 20 mm box, 0.3 mm of shear
// at `shear_speed`), into cwd/out: every stage of a lid run, in under a second.
inline ProgramResult run_small_lid_box(const std::filesystem::path& cwd, const std::string& shear_speed = "1.5e-3") {
  return run_program({"run", std::string(SHEARBOX_SOURCE_DIR) + "/configs/normal-load.toml", "--out", "out", "--quiet",
                      "--set", "shear_box.grain_count=300", "--set", "shear_box.width=0.02", "--set",
                      "shear_box.height=0.04", "--set", "shear_box.shear_plane=0.008", "--set",
                      "shear_box.consolidation=0.1", "--set", "shear_box.lid.loading_time=0.05", "--set",
                      "shear_box.shear_distance=3e-4", "--set", "shear_box.shear_speed=" + shear_speed},
                     cwd);
}

// 1-based number of the first line of `text` that holds `needle` (0 if none).
inline int line_holding(const std::string& text, const std::string& needle) {
  std::istringstream in(text);
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (line.find(needle) != std::string::npos) return n;
  }
  return 0;
}

}  // namespace shearbox::test
