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
