#include "scenarios/progress.hpp"

#include <algorithm>
#include <cstdio>
#include <unistd.h>

#include <fmt/format.h>

namespace shearbox {

Progress::Progress(double total_time_s, std::uint64_t total_steps, bool quiet, std::uint64_t first_step)
    : total_time_(total_time_s),
      total_steps_(total_steps),
      first_step_(first_step),
      quiet_(quiet),
      terminal_(isatty(fileno(stderr)) != 0),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

double Progress::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(const std::string& stage, double time_s, std::uint64_t step, const std::string& extra) {
  if (quiet_ || step % 64 != 0) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = elapsed_s();
  const double rate = elapsed > 0.0 ? double(step - std::min(step, first_step_)) / elapsed : 0.0;
  const double left = rate > 0.0 ? double(total_steps_ - std::min(step, total_steps_)) / rate : 0.0;
  const std::string line = fmt::format("{:<14} t = {:7.4f} of {:.3g} s{}  {:8.0f} steps/s  {:5.0f} s left", stage, time_s,
                                       total_time_, extra.empty() ? "" : "  " + extra, rate, left);
  if (terminal_) {
    if (now - last_print_ < std::chrono::milliseconds(500)) return;
    last_print_ = now;
    std::fprintf(stderr, "\r%s\033[K", line.c_str());
  } else {
    const int decile = total_steps_ ? int(10 * step / total_steps_) : 10;
    if (decile == last_decile_) return;
    last_decile_ = decile;
    std::fprintf(stderr, "%3d %%  %s\n", 10 * decile, line.c_str());
  }
  std::fflush(stderr);
}

void Progress::finish() {
  if (!quiet_ && terminal_) std::fprintf(stderr, "\r\033[K");
}

}  // namespace shearbox
