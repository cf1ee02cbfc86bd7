#pragma once
// Candidate contacts (the Verlet list) with their history. A candidate is a pair of grains, or a
// grain and a wall, closer than the sum of radii plus the skin when the list was built; it is a
// contact while the shapes overlap. Arrays are indexed by candidate; the list is sorted by
// (first, second) so that history can be carried over by a merge when the list is rebuilt.
#include <cstdint>
#include <vector>

namespace shearbox {

// Per-step solver data of one candidate, packed because the Gauss-Seidel sweep reads it whole.
struct ContactRow {
  double nx = 0.0, ny = 0.0;      // unit normal from the first body (grain i) to the second
  double arm_i = 0.0;             // distance from i's centre to the contact point, m
  double arm_j = 0.0;             // same for grain j (0 for a wall)
  double delta = 0.0;             // overlap, m (> 0 while in contact)
  double spring_n = 0.0;          // kn*delta, N/m: repulsive normal spring force
  double spring_t = 0.0;          // -ks*xi, N/m: tangential spring force on i along t
  double dash_n = 0.0;            // normal dashpot force, N/m (repulsive positive)
  double dash_t = 0.0;            // tangential dashpot force on i along t, N/m
  double gain_n = 0.0;            // 1/(1 + dt*eta_n*W_n): the pair's implicit normal response
  double gain_t = 0.0;            // 1/(1 + dt*eta_s*W_t)
  double w_n = 0.0;               // inverse effective mass along n, 1/kg
  double w_t = 0.0;               // inverse effective mass along t, spins included, 1/kg
  std::uint32_t law = 0;          // index into the contact-law table
  std::uint8_t active = 0;        // overlapping this step
  std::uint8_t sliding = 0;       // the slider holds |Ft| = mu*Fn this step
};

struct ContactSet {
  std::vector<std::uint32_t> first;   // grain index i
  std::vector<std::uint32_t> second;  // grain index j (> i), or wall index for wall contacts
  std::vector<double> xi;             // tangential stretch kept over the contact's life, m
  std::vector<ContactRow> row;
  // Recorded forces of the last step (full vectors are fn*n + ft*t on grain i):
  std::vector<double> fn;             // total normal force, N/m, >= 0 (never attractive)
  std::vector<double> ft;             // total tangential force on i along t, N/m

  std::size_t size() const { return first.size(); }
  void resize(std::size_t n) {
    first.resize(n);
    second.resize(n);
    xi.resize(n);
    row.resize(n);
    fn.resize(n);
    ft.resize(n);
  }
};

// Contact order for the Gauss-Seidel sweeps: candidates grouped in colours such that no grain
// appears twice in one colour. The order (colour by colour, index within a colour ascending)
// depends only on the list, never on the number of threads, so results are bit-identical.
struct Colouring {
  std::vector<std::uint32_t> pair_offsets;  // colour c holds pair_order[pair_offsets[c]..[c+1])
  std::vector<std::uint32_t> pair_order;
  std::vector<std::uint32_t> wall_offsets;
  std::vector<std::uint32_t> wall_order;
  std::size_t colours() const { return pair_offsets.empty() ? 0 : pair_offsets.size() - 1; }
};

}  // namespace shearbox
