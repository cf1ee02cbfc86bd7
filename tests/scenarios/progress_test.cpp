// The progress line of a long run: its rate counts only the steps this process has taken, so a
// resumed run does not claim the steps it read from its checkpoint as done in no time.
#include <gtest/gtest.h>

#include <chrono>
#include <cctype>
#include <string>
#include <thread>

#include "scenarios/progress.hpp"

namespace shearbox {
namespace {

// The number before " steps/s" (std::regex would do, but GCC 12's sanitizer build warns inside it).
double printed_rate(const std::string& line) {
  const std::size_t end = line.find(" steps/s");
  if (end == std::string::npos) return -1.0;
  std::size_t begin = end;
  while (begin > 0 && (std::isdigit(static_cast<unsigned char>(line[begin - 1])) || line[begin - 1] == '.')) --begin;
  return begin < end ? std::stod(line.substr(begin, end - begin)) : -1.0;
}

TEST(Progress, RateLeavesOutTheStepsDoneBeforeTheResume) {
  // 900 of 1000 steps were done before. After 0.6 s a line is due both in a log (one a tenth of
  // the run) and on a terminal (one every 0.5 s).
  Progress progress(1.0, 1000, /*quiet=*/false, /*first_step=*/900);
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  ::testing::internal::CaptureStderr();
  progress.update("shear", 0.96, 960);
  const std::string line = ::testing::internal::GetCapturedStderr();
  const double rate = printed_rate(line);
  // 60 steps in at least 0.6 s: at most 100 steps/s (counting all 960: 1600 at 0.6 s).
  EXPECT_GT(rate, 0.0) << line;
  EXPECT_LE(rate, 100.0) << line;
}

}  // namespace
}  // namespace shearbox
