#include "engine/thread_tuner.hpp"

namespace shearbox {

bool ThreadTuner::next(bool two, std::uint64_t steps, double wall_s, double cpu_s) {
  steps_ += steps, wall_ += wall_s, cpu_ += cpu_s;
  if (wall_ < kWindow || steps_ == 0) return two;
  const double per_step = wall_ / double(steps_), busy = cpu_ / wall_;
  steps_ = 0, wall_ = cpu_ = 0.0;
  ++windows_;
  per_step_[two] = per_step;
  measured_at_[two] = windows_;
  const auto lately = [&](int choice) { return measured_at_[choice] > 0 && windows_ - measured_at_[choice] < kTryEvery; };
  if (two) {
    if (busy >= kBothBusy) return true;  // both threads kept their cores
    // The team lost its cores for part of the window: one thread, unless one was measured
    // lately and was slower (a machine busy, but not enough for one thread to win).
    return lately(0) && per_step_[0] > per_step;
  }
  // On one thread: back to two if they were faster when last measured, and try them again every
  // kTryEvery windows (the load may have gone).
  return (measured_at_[1] > 0 && per_step_[1] < per_step) || !lately(1);
}

}  // namespace shearbox
