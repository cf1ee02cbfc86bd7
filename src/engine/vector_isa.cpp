#include "engine/vector_isa.hpp"

namespace shearbox {

// Each answer is found once. __builtin_cpu_init() first: the question may come from a static
// initializer (a benchmark's registration), which can run before the compiler's own.
bool avx512_available() {
  static const bool available = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
           __builtin_cpu_supports("avx2") && __builtin_cpu_supports("bmi2");
  }();
  return available;
}

bool avx2_available() {
  static const bool available = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("bmi2");
  }();
  return available;
}

VectorIsa widest_vector_isa() {
  if (avx512_available()) return VectorIsa::avx512;
  if (avx2_available()) return VectorIsa::avx2;
  return VectorIsa::scalar;
}

bool available(VectorIsa isa) {
  switch (isa) {
    case VectorIsa::avx512: return avx512_available();
    case VectorIsa::avx2: return avx2_available();
    case VectorIsa::scalar: return true;
  }
  return false;
}

const char* name_of(VectorIsa isa) {
  switch (isa) {
    case VectorIsa::avx512: return "avx512";
    case VectorIsa::avx2: return "avx2";
    case VectorIsa::scalar: return "scalar";
  }
  return "?";
}

}  // namespace shearbox
