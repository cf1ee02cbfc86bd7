#pragma once
// Progress of a long run: on a terminal a status line redrawn twice a second (stage, simulated
// time, shear displacement, steps per second, time left); in a log a plain line every 10 %.
#include <chrono>
#include <cstdint>
#include <string>

namespace shearbox {

class Progress {
 public:
  // first_step: the steps done before this process began (a resumed run), left out of the rate.
  Progress(double total_time_s, std::uint64_t total_steps, bool quiet, std::uint64_t first_step = 0);
  // Call every step or every few; it decides itself when to print.
  void update(const std::string& stage, double time_s, std::uint64_t step, const std::string& extra = "");
  void finish();
  double elapsed_s() const;

 private:
  double total_time_;
  std::uint64_t total_steps_, first_step_;
  bool quiet_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_, last_print_;
  int last_decile_ = -1;
};

}  // namespace shearbox
