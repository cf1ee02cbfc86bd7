// The failure tracker's kept states: the dense set around the winning peak must hold, for each of
// its displacements, the state the run had there, and only the states it keeps are captured
// (scenarios/shear_box/failure_tracker.hpp).
#include "scenarios/shear_box/failure_tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <vector>


namespace shearbox {
namespace {

// A disk falling onto a floor: every step gives a state of its own (its time and its height).
World falling_disk() {
  Grains g;
  g.add({0.0, 0.01}, {}, 0.001, 2650.0, 0, 0);
  Walls walls{Wall{.name = "floor", .a = {-1, 0}, .b = {1, 0}, .material = 1}};
  ContactLawTable laws(2);
  laws.set(0, 0, ContactLaw{2e4, 5e3, 7.1, 3.55, 1.0});
  laws.set(0, 1, ContactLaw{3e4, 7.5e3, 8.7, 4.35, 0.5});
  return World(std::move(g), std::move(walls), laws, WorldSettings{});
}

// A rising series with drops at x = 0.30 (0.5 over 0.02) and, larger, at x = 0.70 (1.0 over
// 0.03), one row every 0.01; the leader changes from the first peak to the second.
double series(double x) {
  double y = 10.0 + x;
  if (x > 0.30 + 1e-9) y -= std::min(0.5, 25.0 * (x - 0.30));
  if (x > 0.70 + 1e-9) y -= std::min(1.0, (x - 0.70) / 0.03);
  return y;
}

struct Record {
  double time;
  double height;
};

TEST(FailureTracker, DenseStatesAreTheRunsOwnAroundTheWinningPeak) {
  World world = falling_disk();
  // window 0.1, dense snapshots 0.05 either side, a state kept every 0.02 (every second row)
  FailureTracker tracker(0.1, 0.05, 0.02);
  std::map<long, Record> truth;  // by row
  int captures = 0;
  for (long row = 0; row <= 100; ++row) {
    const double x = 0.01 * double(row);
    world.run(3);
    truth[row] = {world.time(), world.grains().pos[0].y};
    tracker.add(x, series(x), [&](SnapshotState& kept) {
      ++captures;
      capture_snapshot(world, kept);
    });
  }
  EXPECT_EQ(captures, 51) << "every second row";
  ASSERT_TRUE(tracker.found());
  EXPECT_NEAR(tracker.displacement(), 0.70, 1e-12);
  // The kept rows within 0.05 of the peak: 0.66, 0.68, 0.70, 0.72, 0.74.
  std::vector<long> rows;
  for (const auto& [x, state] : tracker.dense_states()) {
    const long row = std::lround(x / 0.01);
    rows.push_back(row);
    EXPECT_EQ(state.time, truth[row].time) << "row " << row;
    ASSERT_EQ(state.grains.size(), 1u);
    EXPECT_EQ(state.grains[0].y, truth[row].height) << "row " << row;
  }
  EXPECT_EQ(rows, (std::vector<long>{66, 68, 70, 72, 74}));
}

// Through a checkpoint: the loaded tracker's states are the saved ones, and it goes on as the
// tracker that was never saved.
TEST(FailureTracker, SavedAndLoadedGoesOnAsBefore) {
  World world = falling_disk();
  FailureTracker straight(0.1, 0.05, 0.02), resumed(0.1, 0.05, 0.02);
  for (long row = 0; row <= 100; ++row) {
    const double x = 0.01 * double(row);
    world.run(3);
    auto capture = [&](SnapshotState& kept) { capture_snapshot(world, kept); };
    straight.add(x, series(x), capture);
    if (row < 69) resumed.add(x, series(x), capture);
    if (row == 68) {
      ByteWriter out;
      resumed.save(out);
      ByteReader in(out.data());
      resumed = FailureTracker(0.1, 0.05, 0.02);
      resumed.load(in);
      EXPECT_TRUE(in.done());
    }
    if (row >= 69) resumed.add(x, series(x), capture);
  }
  ASSERT_TRUE(resumed.found());
  EXPECT_EQ(resumed.displacement(), straight.displacement());
  ASSERT_EQ(resumed.dense_states().size(), straight.dense_states().size());
  for (auto a = resumed.dense_states().begin(), b = straight.dense_states().begin(); a != resumed.dense_states().end();
       ++a, ++b) {
    EXPECT_EQ(a->first, b->first);
    EXPECT_EQ(a->second.time, b->second.time);
    EXPECT_EQ(a->second.grains[0].y, b->second.grains[0].y);
  }
}

}  // namespace
}  // namespace shearbox
