#include "engine/kernel_set.hpp"

namespace shearbox {

const KernelSet& kernel_set(VectorIsa isa) {
  static const KernelSet scalar{
      spring_pairs_scalar,
      explicit_pairs_scalar,
      [](const PairView& p, std::size_t begin, std::size_t end, FinishSums& sums) {
        explicit_pairs_fused_scalar(p, begin, end, begin, sums);
      },
      [](const PairView& p, std::size_t begin, std::size_t end, FinishSums& sums) {
        spring_pairs_fused_scalar(p, begin, end, begin, sums);
      },
      sweep_pairs_scalar,
      [](const PairView& p, std::size_t begin, std::size_t end, FinishSums& sums, const Velocity* end_vel,
         const Velocity* start_vel) { finish_pairs_scalar(p, begin, end, begin, sums, end_vel, start_vel); },
      start_grains_scalar,
      drift_grains_scalar};
  static const KernelSet avx2{spring_pairs_avx2,        explicit_pairs_avx2, explicit_pairs_fused_avx2,
                              spring_pairs_fused_avx2,  sweep_pairs_avx2,    finish_pairs_avx2,
                              start_grains_avx2,        drift_grains_avx2};
  static const KernelSet avx512{spring_pairs_avx512,       explicit_pairs_avx512, explicit_pairs_fused_avx512,
                                spring_pairs_fused_avx512, sweep_pairs_avx512,    finish_pairs_avx512,
                                start_grains_avx512,       drift_grains_avx512};
  switch (isa) {
    case VectorIsa::avx512: return avx512;
    case VectorIsa::avx2: return avx2;
    case VectorIsa::scalar: break;
  }
  return scalar;
}

}  // namespace shearbox
