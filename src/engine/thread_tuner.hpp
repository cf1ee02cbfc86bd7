#pragma once
// One thread or two for a world's steps, chosen from how they run on this machine. The step's
// threads meet several times a step; when the other core is busy (another program, a build, a
// second run), each meeting waits for a thread the system is not running, and one thread is
// faster: in.shear2d explicit took 18 to 20 s on one thread against 34 to 64 s on two while a
// build and its tests ran beside it. The output does not depend on the choice (one thread and two
// give the same bits), only the speed does.
//
// The signal is the processor time the program got: two threads that both kept their cores use
// two seconds of it a second (a waiting thread spins). Below kBothBusy the team is losing its
// cores, and one thread is tried; two are tried again every kTryEvery windows while on one.
#include <cstdint>

namespace shearbox {

class ThreadTuner {
 public:
  // One neighbour list's steps are over: `steps` steps on two threads or one took `wall_s`
  // seconds and the program `cpu_s` seconds of processor time. Returns whether the next list's
  // steps should run on two. Lists are judged together, a window of kWindow seconds at a time.
  bool next(bool two, std::uint64_t steps, double wall_s, double cpu_s);

  static constexpr double kWindow = 0.2;     // s of lists judged together
  static constexpr double kBothBusy = 1.75;  // processor seconds a second: both threads ran
  static constexpr int kTryEvery = 16;       // windows between tries of the choice not taken

 private:
  std::uint64_t steps_ = 0;  // the window so far
  double wall_ = 0.0, cpu_ = 0.0;
  std::uint64_t windows_ = 0;
  double per_step_[2] = {0.0, 0.0};  // s a step in the last window on one thread, on two
  std::uint64_t measured_at_[2] = {0, 0};  // and the window it was (0: never)
};

}  // namespace shearbox
