#pragma once
// The step's kernels for one instruction set, as a table chosen once (World::kernels()) rather
// than a test at every call: the scalar loops, or the AVX2 or AVX-512 kernels, which give the
// scalar loops' bits.
#include <cstddef>

#include "engine/grain_kernels.hpp"
#include "engine/pair_kernels.hpp"
#include "engine/vector_isa.hpp"

namespace shearbox {

struct KernelSet {
  void (*spring_pairs)(const PairView&, std::size_t begin, std::size_t end);
  void (*explicit_pairs)(const PairView&, std::size_t begin, std::size_t end);
  // A run's energy lanes count from its own begin (see FinishSums).
  void (*explicit_pairs_fused)(const PairView&, std::size_t begin, std::size_t end, FinishSums&);
  void (*spring_pairs_fused)(const PairView&, std::size_t begin, std::size_t end, FinishSums&);
  double (*sweep_pairs)(const PairView&, std::size_t begin, std::size_t end);
  void (*finish_pairs)(const PairView&, std::size_t begin, std::size_t end, FinishSums&, const Velocity* end_vel,
                       const Velocity* start_vel);
  void (*start_grains)(Velocity* vel, Velocity* vel_old, std::size_t begin, std::size_t end, double dt, Vec2 g);
  DriftResult (*drift_grains)(Position* pos, double* angle, const Velocity* vel, const Position* ref,
                              std::size_t begin, std::size_t end, double dt);
};

// The kernels of `isa`, which this processor must have (available(isa)).
const KernelSet& kernel_set(VectorIsa isa);

}  // namespace shearbox
