#pragma once
// Whole sweeps or tile by tile (IntegratorSettings::sweep_order = chosen) for the implicit scheme's next
// step, chosen from the pair visits each took a step. Tile by tile takes fewer sweeps over the
// whole bed but visits a tile again while it changes: on a 60-row bed a million grains wide, 2.1
// sweeps and 2.2 visits again a step against 10 whole sweeps; on a tall bed collapsing, 4.2 and
// 8.2 against 7.8, and 1.13x to 1.19x the time (docs/integrator.md). A visit again counts
// kRepeatWeight of a sweep's: the tile's data are in cache (a million grains: about 9 ns a grain
// against 17 from memory), and no barrier between the threads follows it. Counts, not times: the
// choice depends only on the bed, so it is the same on one thread and two, and comes back from a
// checkpoint.
//
// Each order's visits a pair a step are kept as a running mean over the steps it ran in a row; the
// next step takes the order with fewer, and every kTryEvery steps the other once, so that a change
// in the bed is seen.
namespace shearbox {

class SweepOrder {
 public:
  // Whether the next step should sweep tile by tile.
  bool tiles() const { return tiles_; }
  // The step just solved swept tile by tile or whole: `sweeps` sweeps, and its tiles' pairs visited
  // again `repeats` times each, on average.
  void took(bool tiles, int sweeps, double repeats);

  static constexpr double kRepeatWeight = 0.5;
  static constexpr int kTryEvery = 64;   // steps between tries of the order not taken
  static constexpr double kWeight = 0.25;  // of the latest step in the running mean

  // Restart support (world_state.cpp).
  struct State {
    double visits[2] = {0.0, 0.0};  // whole, tile by tile (0: not measured yet)
    int since_tried = 0;
    bool last = true;
    bool tiles = true;
  };
  State state() const { return {{visits_[0], visits_[1]}, since_tried_, last_, tiles_}; }
  void restore(const State& s) {
    visits_[0] = s.visits[0], visits_[1] = s.visits[1];
    since_tried_ = s.since_tried;
    last_ = s.last;
    tiles_ = s.tiles;
  }

 private:
  double visits_[2] = {0.0, 0.0};
  int since_tried_ = 0;
  bool last_ = true;   // the order of the last step measured
  bool tiles_ = true;  // tile by tile first, then whole, then the fewer
};

}  // namespace shearbox
