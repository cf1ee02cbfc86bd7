#pragma once
// Whole sweeps or tile by tile (IntegratorSettings::sweep_order = chosen) for the implicit
// scheme's next step, chosen from the pair visits each took a step. Tile by tile takes fewer
// sweeps over the whole bed but visits a tile again while it changes: on a 60-row bed of a
// million grains, 2.1 sweeps and 2.0 visits again a step against 10 whole sweeps; on a tall bed
// collapsing, 4.2 and 8.2 against 7.8, and 1.13x to 1.19x the time (docs/integrator.md). A visit
// again counts kRepeatWeight of a sweep's: the tile's data are in cache (a step's cost over its
// sweeps was 9.1 ns a grain at 30 000 grains, in cache, and 17.5 at a million), and no barrier
// between the threads follows it. Counts, not times: the choice depends only on the bed, so it is
// the same on one thread and two, and comes back from a checkpoint.
//
// Each order's visits a pair a step are kept as a running mean over the steps it ran in a row; the
// next step takes the order with fewer, and every kTryEvery steps the other once, so that a change
// in the bed is seen (TwoWayChoice).
#include "engine/two_way_choice.hpp"

namespace shearbox {

class SweepOrder {
 public:
  // Whether the next step should sweep tile by tile.
  bool tiles() const { return choice_.second(); }
  // The step just solved swept tile by tile or whole: `sweeps` sweeps, and its tiles' pairs visited
  // again `repeats` times each, on average.
  void took(bool tiles, int sweeps, double repeats) { choice_.took(tiles, double(sweeps) + kRepeatWeight * repeats); }

  static constexpr double kRepeatWeight = 0.5;
  static constexpr int kTryEvery = 64;     // steps between tries of the order not taken
  static constexpr double kWeight = 0.25;  // of the latest step in the running mean

  // Restart support (world_state.cpp): way 1 is tile by tile.
  using State = TwoWayChoice::State;
  const State& state() const { return choice_.state(); }
  void restore(const State& s) { choice_.restore(s); }

 private:
  TwoWayChoice choice_{kTryEvery, kWeight};  // tile by tile first, then whole, then the fewer visits
};

}  // namespace shearbox
