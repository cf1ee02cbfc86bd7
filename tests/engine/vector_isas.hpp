#pragma once
// The vector instruction sets this processor runs, for tests that check each one's kernels
// against the scalar loops (an AVX-512 processor runs both, a Zen 3 only AVX2).
#include <vector>

#include "engine/vector_isa.hpp"

namespace shearbox::test {

inline std::vector<VectorIsa> vector_isas() {
  std::vector<VectorIsa> out;
  for (VectorIsa isa : {VectorIsa::avx2, VectorIsa::avx512})
    if (available(isa)) out.push_back(isa);
  return out;
}

}  // namespace shearbox::test
