#include "scenarios/stop_signals.hpp"

#include <atomic>
#include <csignal>

#include <fmt/format.h>

#include "output/checkpoint_file.hpp"

namespace shearbox {
namespace {

volatile std::sig_atomic_t g_signal = 0;
std::atomic<std::uint64_t> g_stop_at{0};

extern "C" void on_stop_signal(int sig) { g_signal = sig; }

}  // namespace

void install_stop_signals() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

void request_stop_at_step(std::uint64_t step) { g_stop_at = step; }

bool stop_requested(std::uint64_t world_step) {
  const std::uint64_t at = g_stop_at;
  return g_signal != 0 || (at != 0 && world_step >= at);
}

int stop_signal() { return g_signal != 0 ? int(g_signal) : SIGTERM; }

void throw_interrupted(const std::filesystem::path& out, std::uint64_t step) {
  const int sig = stop_signal();
  throw RunInterrupted(sig, fmt::format("stopped by {} at step {}; the state is in {}; continue with: shearbox resume {}",
                                        sig == SIGINT ? "SIGINT" : "SIGTERM", step, checkpoint_path(out).string(),
                                        out.string()));
}

}  // namespace shearbox
