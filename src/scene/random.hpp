#pragma once
// The program's own random numbers: a fixed generator and a fixed conversion to [0, 1), so that
// a seed gives the same grains with any compiler or standard library.
#include <cstdint>
#include <random>

namespace shearbox {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return double(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace shearbox
