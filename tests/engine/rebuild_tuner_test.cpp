// The choice of one thread or two for the neighbour rebuilds (engine/rebuild_tuner.hpp) from their
// times: both are tried, the faster is kept, the other tried again every kTryEvery rebuilds, and a
// change of the machine's speeds is followed within a few tries.
#include <gtest/gtest.h>

#include "engine/rebuild_tuner.hpp"

namespace shearbox::test {
namespace {

constexpr std::size_t kCandidates = 9000;

// A machine on which a rebuild takes `one_s` on one thread and `two_s` on two.
struct Machine {
  double one_s, two_s;
};

// Feeds `rebuilds` rebuilds, each on the tuner's choice; returns how many ran on two threads.
int rebuilds_on_two(RebuildTuner& t, int rebuilds, Machine m) {
  int on_two = 0;
  for (int k = 0; k < rebuilds; ++k) {
    const bool two = t.two();
    on_two += two;
    t.took(two, kCandidates, two ? m.two_s : m.one_s);
  }
  return on_two;
}

constexpr Machine kTwoFaster{500e-6, 400e-6}, kTwoSlower{500e-6, 700e-6};

TEST(RebuildTuner, StartsOnTwoThreadsTriesOneAndKeepsTheFaster) {
  RebuildTuner t;
  EXPECT_TRUE(t.two());
  t.took(true, kCandidates, kTwoFaster.two_s);
  EXPECT_FALSE(t.two()) << "one thread not tried after the first rebuild";
  t.took(false, kCandidates, kTwoFaster.one_s);
  EXPECT_TRUE(t.two());
  // From now on one thread only once every kTryEvery rebuilds.
  const int n = 20 * RebuildTuner::kTryEvery;
  const int on_two = rebuilds_on_two(t, n, kTwoFaster);
  EXPECT_EQ(n - on_two, 20);
}

TEST(RebuildTuner, KeepsOneThreadWhereTwoAreSlower) {
  RebuildTuner t;
  const int n = 20 * RebuildTuner::kTryEvery;
  const int on_two = rebuilds_on_two(t, n, kTwoSlower);
  EXPECT_LE(on_two, 21);  // the first rebuild, and a try every kTryEvery
  EXPECT_GE(on_two, 19);
}

TEST(RebuildTuner, FollowsTheMachineWhenTheFasterChoiceChanges) {
  RebuildTuner t;
  const int n = 4 * RebuildTuner::kTryEvery;
  EXPECT_GE(rebuilds_on_two(t, n, kTwoFaster), n - 5);
  // The spell changes: after two tries' worth of rebuilds the tuner is on one thread, but for
  // its tries of two.
  rebuilds_on_two(t, 2 * RebuildTuner::kTryEvery, kTwoSlower);
  EXPECT_LE(rebuilds_on_two(t, n, kTwoSlower), 5);
  // And back.
  rebuilds_on_two(t, 2 * RebuildTuner::kTryEvery, kTwoFaster);
  EXPECT_GE(rebuilds_on_two(t, n, kTwoFaster), n - 5);
}

TEST(RebuildTuner, ARebuildWithoutTimeOrCandidatesTeachesNothing) {
  RebuildTuner t;
  t.took(true, kCandidates, 0.0);
  t.took(true, 0, 1e-3);
  EXPECT_TRUE(t.two()) << "one thread tried on a rebuild that measured nothing";
}

}  // namespace
}  // namespace shearbox::test
