#pragma once
// Finds the critical failure while the run goes on (DESIGN.md section 3): the largest drop of the
// upper-box contact-force sum within `window` of shear, taken at the peak before it. It keeps
// the recent states as their snapshots would show them (a ring buffer over window + halfwidth of
// shear) so that the dense snapshots from f - halfwidth to f + halfwidth exist for whichever peak
// wins in the end.
#include <deque>
#include <functional>
#include <map>
#include <vector>

#include "engine/byte_stream.hpp"
#include "measure/critical_failure.hpp"
#include "output/snapshot_state.hpp"

namespace shearbox {

class FailureTracker {
 public:
  FailureTracker(double window, double halfwidth, double spacing)
      : window_(window), halfwidth_(halfwidth), spacing_(spacing) {}

  // One row of the shear stage: displacement (m) and the upper sum; `capture` fills in the state
  // at that moment, and is called only when the tracker keeps it.
  void add(double displacement, double upper_sum, const std::function<void(SnapshotState&)>& capture);

  bool found() const { return best_.peak_index < x_.size() && best_.drop > 0.0; }
  const Drop& best() const { return best_; }
  double displacement() const { return found() ? x_[best_.peak_index] : 0.0; }
  // Where the drop ends (m): its lowest row within the window after the peak.
  double trough_displacement() const { return found() ? x_[best_.trough_index] : 0.0; }
  // The kept states around the best peak, by displacement (m).
  const std::map<double, SnapshotState>& dense_states() const { return dense_; }

  // Checkpoints: the series, the best drop and the kept states.
  void save(ByteWriter& out) const;
  void load(ByteReader& in);

 private:
  double window_, halfwidth_, spacing_;
  std::vector<double> x_, y_;
  Drop best_{};
  std::deque<std::pair<double, SnapshotState>> recent_;
  std::map<double, SnapshotState> dense_;
  double last_kept_ = -1.0;
};

}  // namespace shearbox
