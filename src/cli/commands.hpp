#pragma once
// The commands of the program, one function each; main() only parses the command line.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace shearbox {

struct CommandOptions {
  std::filesystem::path config;
  std::filesystem::path out;
  std::vector<std::string> overrides;
  std::vector<std::filesystem::path> compare;
  std::string seeds;
  std::string normal_stress;
  std::filesystem::path self_weight;
  bool force = false;
  bool quiet = false;
  int threads = 0;
  bool previous = false;           // resume: from checkpoint.prev.bin
  std::uint64_t stop_after_steps = 0;  // test hook: as if SIGTERM arrived after this many steps
};

int command_run(const CommandOptions& options);
int command_check(const CommandOptions& options);
int command_report(const CommandOptions& options);
// Continues the run whose results folder is options.out from its checkpoint.
int command_resume(const CommandOptions& options);
// Under mpirun the series is spread over the ranks; without, over the cores.
int command_sweep(const CommandOptions& options, int argc, char** argv);

// configs/paper.toml of the source tree, or of the current folder.
std::filesystem::path default_config();

}  // namespace shearbox
