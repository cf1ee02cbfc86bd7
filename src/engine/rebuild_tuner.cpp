#include "engine/rebuild_tuner.hpp"

namespace shearbox {

void RebuildTuner::took(bool two, std::size_t candidates, double seconds) {
  if (candidates == 0 || !(seconds > 0.0)) return;  // nothing learnt (a clock that did not move)
  const double latest = seconds / double(candidates);
  // Rebuilds on one choice in a row are averaged; a try after rebuilds on the other starts afresh,
  // since the machine may have changed in between.
  double& mean = per_candidate_[two];
  mean = mean > 0.0 && two == last_ ? mean + kWeight * (latest - mean) : latest;
  last_ = two;
  const bool both = per_candidate_[0] > 0.0 && per_candidate_[1] > 0.0;
  const bool faster = !both || per_candidate_[1] <= per_candidate_[0];  // two, until one is measured
  if (!both || ++since_tried_ >= kTryEvery) {  // the other choice, never or not lately measured
    two_ = !faster;
    since_tried_ = 0;
  } else {
    two_ = faster;
  }
}

}  // namespace shearbox
