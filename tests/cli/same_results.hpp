#pragma once
// What the checkpoint tests compare: a resumed run's folder against one never stopped.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli/cli_support.hpp"

namespace shearbox::test {

// summary.json without the fields that time the run.
inline nlohmann::json without_timing(const std::filesystem::path& summary) {
  nlohmann::json j = nlohmann::json::parse(read_text(summary));
  j.erase("wall_time_s");
  j.erase("neighbor_rebuild_wall_time_s");
  j.erase("recording_wall_time_s");
  j.erase("particle_steps_per_second");
  return j;
}

// The files of a results folder, checkpoints left out, relative and sorted.
inline std::vector<std::filesystem::path> result_files(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename().string().rfind("checkpoint", 0) != 0)
      files.push_back(std::filesystem::relative(e.path(), dir));
  std::sort(files.begin(), files.end());
  return files;
}

// Every file of `a` is in `b` with the same bytes (summary.json without its timing), and no more.
inline void expect_same_results(const std::filesystem::path& a, const std::filesystem::path& b) {
  const std::vector<std::filesystem::path> files = result_files(a);
  EXPECT_EQ(files, result_files(b));
  ASSERT_FALSE(files.empty());
  for (const std::filesystem::path& f : files) {
    if (f == "summary.json")
      EXPECT_EQ(without_timing(a / f), without_timing(b / f));
    else
      EXPECT_TRUE(read_text(a / f) == read_text(b / f)) << f << " differs";
  }
}

// `shearbox resume B` (with `extra` options) in dir succeeds, and B then holds what A does.
inline void expect_resume_matches(const std::filesystem::path& dir, std::vector<std::string> extra = {}) {
  std::vector<std::string> args{"resume", "B"};
  args.insert(args.end(), extra.begin(), extra.end());
  args.push_back("--quiet");
  const ProgramResult resumed = run_program(args, dir);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  expect_same_results(dir / "A", dir / "B");
}

}  // namespace shearbox::test
