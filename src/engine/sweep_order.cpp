#include "engine/sweep_order.hpp"

namespace shearbox {

void SweepOrder::took(bool tiles, int sweeps, double repeats) {
  const double visits = double(sweeps) + kRepeatWeight * repeats;
  if (!(visits > 0.0)) return;  // no pair visited: nothing learnt
  // A try after steps in the other order starts afresh: the bed has moved on since.
  double& mean = visits_[tiles];
  mean = mean > 0.0 && tiles == last_ ? mean + kWeight * (visits - mean) : visits;
  last_ = tiles;
  const bool both = visits_[0] > 0.0 && visits_[1] > 0.0;
  const bool fewer = !both || visits_[1] <= visits_[0];  // tile by tile, until both are measured
  if (!both || ++since_tried_ >= kTryEvery) {  // the other order, never or not lately measured
    tiles_ = !tiles;
    since_tried_ = 0;
  } else {
    tiles_ = fewer;
  }
}

}  // namespace shearbox
