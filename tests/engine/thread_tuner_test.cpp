// The choice of one thread or two (engine/thread_tuner.hpp) from the lists' wall and processor
// times: two threads while both keep their cores, one when the team loses them and one is faster,
// two again when they are tried and faster; lists are judged a window at a time.
#include <gtest/gtest.h>

#include "engine/thread_tuner.hpp"

namespace shearbox::test {
namespace {

constexpr std::uint64_t kSteps = 50;

// The machine as the tuner sees it: a step takes `two_s` on two threads, which get `two_busy`
// processor seconds a second, or `one_s` on one thread (which gets one).
struct Machine {
  double two_s, two_busy, one_s;
};

// Feeds `lists` lists of kSteps steps, from `two`; returns how many ran on two threads.
int lists_on_two(ThreadTuner& t, bool& two, int lists, Machine m) {
  int on_two = 0;
  for (int k = 0; k < lists; ++k) {
    on_two += two;
    const double wall = double(kSteps) * (two ? m.two_s : m.one_s);
    two = t.next(two, kSteps, wall, wall * (two ? m.two_busy : 1.0));
  }
  return on_two;
}

// Lists in a window of the tuner at the machine's two-thread speed.
int window_lists(double per_step) { return int(ThreadTuner::kWindow / (double(kSteps) * per_step)) + 1; }

constexpr Machine kIdle{1e-4, 1.98, 1.8e-4};   // two threads 1.8x faster, both on their cores
constexpr Machine kBusy{3e-4, 1.2, 1.8e-4};    // the other core taken: two threads lose it
constexpr Machine kSomewhat{1.4e-4, 1.6, 1.8e-4};  // two lose some, and still win

TEST(ThreadTuner, StaysOnTwoThreadsWhileBothKeepTheirCores) {
  ThreadTuner t;
  bool two = true;
  EXPECT_EQ(lists_on_two(t, two, 2000, kIdle), 2000);  // never a try of one thread
}

TEST(ThreadTuner, GoesToOneThreadWhenTheOtherCoreIsTakenAndBackWhenItIsFree) {
  ThreadTuner t;
  bool two = true;
  lists_on_two(t, two, 3 * window_lists(kBusy.two_s), kBusy);
  EXPECT_FALSE(two) << "still on two threads three windows after they lost their cores";
  // While the load lasts, two threads are only tried, one window in kTryEvery or so.
  const int windows = 40, lists = windows * window_lists(kBusy.one_s);
  const int on_two = lists_on_two(t, two, lists, kBusy);
  EXPECT_LT(on_two, lists / 4);
  EXPECT_GT(on_two, 0);
  // The load goes away: two threads within kTryEvery windows and one, and they stay.
  lists_on_two(t, two, (ThreadTuner::kTryEvery + 2) * window_lists(kIdle.one_s), kIdle);
  EXPECT_TRUE(two);
  EXPECT_EQ(lists_on_two(t, two, 500, kIdle), 500);
}

TEST(ThreadTuner, StaysOnTwoThreadsWhenTheyLoseSomeTimeButStillWin) {
  ThreadTuner t;
  bool two = true;
  const int lists = 100 * window_lists(kSomewhat.two_s);
  const int on_two = lists_on_two(t, two, lists, kSomewhat);
  EXPECT_GT(on_two, lists * 8 / 10);  // one thread tried now and then, and found slower
  EXPECT_LT(on_two, lists);
}

TEST(ThreadTuner, AWindowIsJudgedOnlyWhenItIsFull) {
  ThreadTuner t;
  // Lists far too short for a window: nothing is decided, however slow two threads look.
  for (int k = 0; k < 100; ++k) EXPECT_TRUE(t.next(true, 1, 1e-4, 1e-4));
  EXPECT_FALSE(t.next(true, 1, ThreadTuner::kWindow, ThreadTuner::kWindow));  // now full: one thread
}

}  // namespace
}  // namespace shearbox::test
