#pragma once
// One thread or two for a world's neighbour rebuilds, chosen from how long they take on this
// machine. A rebuild is a dozen short parallel loops, each a fork that wakes the other thread.
// On this project's virtual machines two threads build a list faster in some spells and slower in
// others, when the two virtual CPUs seem to share one core's time: in.shear2d explicit took 404 to
// 423 us a rebuild on two threads against 505 to 510 on one in one spell, 686 to 708 against 497
// to 506 in another, the same day (docs/performance.md, item 53). The list does not depend on the
// choice (neighbor.hpp), only the time does.
//
// Each rebuild's seconds a candidate are kept as a running mean for one thread and for two; the
// next rebuild takes the faster, and every kTryEvery rebuilds the other once, so that a change of
// spell is seen (TwoWayChoice, two threads first). ThreadTuner chooses for the steps; this only
// for the rebuilds of lists whose steps run on two threads.
#include <cstddef>

#include "engine/two_way_choice.hpp"

namespace shearbox {

class RebuildTuner {
 public:
  // Whether the next rebuild should run on two threads.
  bool two() const { return choice_.second(); }
  // The last rebuild, on two threads or one, took `seconds` for `candidates` candidates (the
  // pairs and wall contacts of the list it built).
  void took(bool two, std::size_t candidates, double seconds) {
    // An empty list teaches nothing, nor does a clock that did not move (TwoWayChoice ignores a
    // cost of 0).
    if (candidates > 0) choice_.took(two, seconds / double(candidates));
  }

  static constexpr int kTryEvery = 16;   // rebuilds between tries of the choice not taken
  static constexpr double kWeight = 0.25;  // of the latest rebuild in the running mean

 private:
  TwoWayChoice choice_{kTryEvery, kWeight};  // way 1: two threads
};

}  // namespace shearbox
