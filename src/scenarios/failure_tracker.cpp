#include "scenarios/failure_tracker.hpp"

#include <cmath>

namespace shearbox {

void FailureTracker::add(double displacement, double upper_sum, const World& world) {
  x_.push_back(displacement);
  y_.push_back(upper_sum);
  // Keep a state every `spacing` of shear, for as long back as a peak can still win.
  const bool keep = last_kept_ < 0.0 || displacement - last_kept_ >= spacing_ * (1.0 - 1e-6);
  if (keep) {
    recent_.emplace_back(displacement, world);
    last_kept_ = displacement;
    while (!recent_.empty() && recent_.front().first < displacement - window_ - halfwidth_ - spacing_) recent_.pop_front();
  }
  if (x_.size() < 2) return;
  const Drop d = largest_drop(x_, y_, window_);
  if (!(d.drop > 0.0)) return;
  const double f = x_[d.peak_index];
  if (!found() || d.peak_index != best_.peak_index) {
    // A new leader: its states are still in the ring buffer.
    dense_.clear();
    for (const auto& [x, w] : recent_)
      if (std::abs(x - f) <= halfwidth_ * (1.0 + 1e-6)) dense_.emplace(x, w);
  } else if (keep && displacement - f <= halfwidth_ * (1.0 + 1e-6)) {
    dense_.emplace(displacement, world);
  }
  best_ = d;
}

}  // namespace shearbox
