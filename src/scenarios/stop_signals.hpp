#pragma once
// Stopping a run by SIGINT or SIGTERM: the signal sets a flag, the run loops read it at their next
// record boundary, take a checkpoint there (scenarios/checkpoint.hpp) and stop with RunInterrupted,
// which the program turns into exit code 130 or 143.
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace shearbox {

// SIGINT and SIGTERM set a flag that the run loops read at their next record boundary.
void install_stop_signals();
// Test hook: behave as if SIGTERM arrived once the world has taken `step` steps (0: never).
void request_stop_at_step(std::uint64_t step);
// True when the run should checkpoint and stop now (a signal arrived, or the test hook's step).
bool stop_requested(std::uint64_t world_step);
int stop_signal();  // the signal that asked, SIGTERM for the test hook

class RunInterrupted : public std::runtime_error {
 public:
  RunInterrupted(int signal, const std::string& what) : std::runtime_error(what), signal_(signal) {}
  int exit_code() const { return 128 + signal_; }

 private:
  int signal_;
};
[[noreturn]] void throw_interrupted(const std::filesystem::path& out, std::uint64_t step);

}  // namespace shearbox
