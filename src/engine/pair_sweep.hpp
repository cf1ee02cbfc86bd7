#pragma once
// The Gauss-Seidel sweep over a run of one colour's grain pairs: the hot loop of a step. No
// grain appears twice in a colour, so the pairs of a run are independent and may be solved
// eight at a time; the vector kernel (AVX-512, used where the processor has it) repeats the
// scalar arithmetic of contact_solve.hpp operation for operation and gives the same bits.
#include <cstddef>
#include <cstdint>

#include "engine/contact_law.hpp"
#include "engine/contacts.hpp"
#include "engine/grains.hpp"

namespace shearbox {

// Raw views of the arrays a sweep reads and writes.
struct PairSweep {
  const std::uint32_t* i;
  const std::uint32_t* j;
  const double *nx, *ny, *arm_i, *arm_j;
  const double *spring_n, *spring_t, *gain_n, *gain_t, *w_n, *w_t;
  double* dash_n;
  double* dash_t;
  const std::uint32_t* law;
  const std::uint8_t* active;
  std::uint8_t* sliding;
  Velocity* vel;
  const double* inv_m;
  const double* inv_i;
  const ContactLaw* laws;
  double dt;

  static PairSweep of(ContactSet& pairs, Grains& grains, const ContactLawTable& laws, double dt);
};

// One visit of every active pair in [begin, end); returns the largest velocity change, m/s.
double sweep_pairs_scalar(const PairSweep& p, std::size_t begin, std::size_t end);
double sweep_pairs_avx512(const PairSweep& p, std::size_t begin, std::size_t end);
// True when this processor runs the AVX-512 kernel.
bool avx512_available();

}  // namespace shearbox
