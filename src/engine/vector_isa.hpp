#pragma once
// The vector kernels (pair_kernels_avx512.cpp, pair_kernels_avx2.cpp and the grain_kernels_*
// files) carry their own target attribute, so that the rest of the program stays portable; the
// *_available() functions tell at run time whether this processor has every extension an
// attribute names. AVX-512 takes eight doubles at a time, AVX2 four: processors without AVX-512
// (AMD before Zen 4, many Intel desktops) still get vector kernels.

namespace shearbox {

#define SHEARBOX_AVX512 __attribute__((target("avx512f,avx512dq,avx2,bmi2")))
#define SHEARBOX_AVX2 __attribute__((target("avx2,bmi2")))

// True when this processor runs the AVX-512 kernels.
bool avx512_available();
// True when this processor runs the AVX2 kernels.
bool avx2_available();

// The kernels a world steps with: the widest this processor runs, unless asked for narrower.
// Every kind gives the scalar loops' bits.
enum class VectorIsa { scalar, avx2, avx512 };
VectorIsa widest_vector_isa();
bool available(VectorIsa isa);
const char* name_of(VectorIsa isa);

}  // namespace shearbox
