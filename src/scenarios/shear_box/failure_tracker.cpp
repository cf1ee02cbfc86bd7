#include "scenarios/shear_box/failure_tracker.hpp"

#include <cmath>
#include <utility>

namespace shearbox {

void FailureTracker::add(double displacement, double upper_sum, const std::function<void(SnapshotState&)>& capture) {
  x_.push_back(displacement);
  y_.push_back(upper_sum);
  // Keep a state every `spacing` of shear, for as long back as a peak can still win.
  const bool keep = last_kept_ < 0.0 || displacement - last_kept_ >= spacing_ * (1.0 - 1e-6);
  if (keep) {
    // Into the memory of the oldest state, if it is to go: fresh pages cost as much as the copy.
    const double oldest = displacement - window_ - halfwidth_ - spacing_;
    SnapshotState state;
    if (!recent_.empty() && recent_.front().first < oldest) {
      state = std::move(recent_.front().second);
      recent_.pop_front();
    }
    capture(state);
    recent_.emplace_back(displacement, std::move(state));
    last_kept_ = displacement;
    while (!recent_.empty() && recent_.front().first < oldest) recent_.pop_front();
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
    dense_.emplace(displacement, recent_.back().second);  // the state just kept
  }
  best_ = d;
}

void FailureTracker::save(ByteWriter& out) const {
  out.put_vector(x_);
  out.put_vector(y_);
  out.put(std::uint64_t(best_.peak_index));
  out.put(best_.peak_x);
  out.put(best_.drop);
  out.put(best_.drop_fraction);
  out.put(std::uint64_t(best_.trough_index));
  out.put(last_kept_);
  out.put(std::uint64_t(recent_.size()));
  for (const auto& [d, w] : recent_) {
    out.put(d);
    save_snapshot_state(out, w);
  }
  out.put(std::uint64_t(dense_.size()));
  for (const auto& [d, w] : dense_) {
    out.put(d);
    save_snapshot_state(out, w);
  }
}

void FailureTracker::load(ByteReader& in) {
  x_ = in.get_vector<double>();
  y_ = in.get_vector<double>();
  best_.peak_index = std::size_t(in.get<std::uint64_t>());
  best_.peak_x = in.get<double>();
  best_.drop = in.get<double>();
  best_.drop_fraction = in.get<double>();
  best_.trough_index = std::size_t(in.get<std::uint64_t>());
  last_kept_ = in.get<double>();
  recent_.clear();
  dense_.clear();
  for (auto n = in.get<std::uint64_t>(); n > 0; --n) {
    const double d = in.get<double>();
    recent_.emplace_back(d, SnapshotState{});
    load_snapshot_state(in, recent_.back().second);
  }
  for (auto n = in.get<std::uint64_t>(); n > 0; --n) {
    const double d = in.get<double>();
    load_snapshot_state(in, dense_[d]);
  }
}

}  // namespace shearbox
