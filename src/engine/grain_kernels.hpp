#pragma once
// The passes over the grains of a step, on a range of grain indices: the step's start (v_n kept,
// gravity) and the drift. The AVX-512 versions take eight grains at a time, the AVX2 versions four,
// and both give the scalar loops' bits (each lane repeats the scalar arithmetic; no fused
// multiply-add).
#include <cstddef>

#include "engine/grains.hpp"
#include "engine/vec2.hpp"

namespace shearbox {

// vel_old[i] = vel[i], then vel[i] += dt * g (spin unchanged), for i in [begin, end).
void start_grains_scalar(Velocity* vel, Velocity* vel_old, std::size_t begin, std::size_t end, double dt, Vec2 g);
void start_grains_avx512(Velocity* vel, Velocity* vel_old, std::size_t begin, std::size_t end, double dt, Vec2 g);
void start_grains_avx2(Velocity* vel, Velocity* vel_old, std::size_t begin, std::size_t end, double dt, Vec2 g);

// What a drift found: whether every new position and angle is finite, and the largest squared
// distance, m^2, of a new position from its reference (ref).
struct DriftResult {
  bool finite = true;
  double move2 = 0.0;
};
// pos[i] += dt * (vx, vy), angle[i] += dt * w, for i in [begin, end).
DriftResult drift_grains_scalar(Position* pos, double* angle, const Velocity* vel, const Position* ref,
                                std::size_t begin, std::size_t end, double dt);
DriftResult drift_grains_avx512(Position* pos, double* angle, const Velocity* vel, const Position* ref,
                                std::size_t begin, std::size_t end, double dt);
DriftResult drift_grains_avx2(Position* pos, double* angle, const Velocity* vel, const Position* ref,
                              std::size_t begin, std::size_t end, double dt);

}  // namespace shearbox
