#pragma once
// The AVX-512 kernels (pair_kernels_avx512.cpp, grain_kernels_avx512.cpp) carry their own target
// attribute, so that the rest of the program stays portable; avx512_available() tells at run time
// whether this processor has every extension the attribute names.

namespace shearbox {

#define SHEARBOX_AVX512 __attribute__((target("avx512f,avx512dq,avx2,bmi2")))

// True when this processor runs the AVX-512 kernels.
bool avx512_available();

}  // namespace shearbox
