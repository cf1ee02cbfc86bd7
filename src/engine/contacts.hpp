#pragma once
// Candidate contacts (the Verlet list) with their history. A candidate is a pair of grains, or a
// grain and a wall, closer than the sum of radii plus the skin when the list was built; it is a
// contact while the shapes overlap.
//
// Arrays are indexed by candidate (structure of arrays: the solver streams through the few
// fields a pass needs, and a colour's pairs can be loaded eight at a time). Grain pairs are
// stored colour by colour (see Colouring), so that a Gauss-Seidel sweep reads them in storage
// order; wall contacts are stored grain by grain and visited through Colouring::wall_order.
#include <cstdint>
#include <vector>

#include "engine/cache_line.hpp"

namespace shearbox {

// A wall-contact slot that holds no candidate: World lines up the second region's wall contacts
// on cache lines of their own with a few of them (World::line_up_wall_regions). Never active, no
// history; a loop over the contacts that skips those not active skips them too.
inline constexpr std::uint32_t kUnusedSlot = 0xffffffffu;

struct ContactSet {
  LineAlignedVector<std::uint32_t> first;        // grain index i
  LineAlignedVector<std::uint32_t> second;       // grain index j (> i), or wall index (or kUnusedSlot) for wall contacts
  // Kept over the contact's life:
  LineAlignedVector<double> xi;                  // tangential stretch, m
  LineAlignedVector<double> dash_n;              // normal dashpot force of the last step, N/m (repulsive positive)
  LineAlignedVector<double> dash_t;              // tangential dashpot force on i along t of the last step, N/m
  // This step's geometry and springs (meaningful where active):
  LineAlignedVector<double> nx, ny;              // unit normal from the first body (grain i) to the second
  LineAlignedVector<double> arm_i;               // distance from i's centre to the contact point, m
  LineAlignedVector<double> arm_j;               // same for grain j (0 for a wall)
  LineAlignedVector<double> spring_n;            // kn*delta, N/m: repulsive normal spring force
  LineAlignedVector<double> spring_t;            // -ks*xi, N/m: tangential spring force on i along t
  // The scheme's own: implicit, the pair's response 1/(1 + dt*eta_n*W_n) and 1/(1 + dt*eta_s*W_t);
  // explicit, the approach and slide velocities (m/s) at the step's start, for the finish.
  LineAlignedVector<double> gain_n;
  LineAlignedVector<double> gain_t;
  LineAlignedVector<std::uint32_t> law;          // index into the contact-law table
  LineAlignedVector<std::uint8_t> active;        // overlapping this step
  LineAlignedVector<std::uint8_t> sliding;       // the slider holds |Ft| = mu*Fn this step

  std::size_t size() const { return first.size(); }

  // Forces of the last step (full vectors are fn*n + ft*t on grain i): the total normal force,
  // N/m, >= 0 (never attractive), and the total tangential force on i along t, N/m.
  double fn(std::size_t k) const { return active[k] ? spring_n[k] + dash_n[k] : 0.0; }
  double ft(std::size_t k) const { return active[k] ? spring_t[k] + dash_t[k] : 0.0; }
  // Overlap of this step, m, from the first body's radius r_i: the arm is r_i - delta/2.
  double overlap(std::size_t k, double r_i) const { return 2.0 * (r_i - arm_i[k]); }

  // Calls f on every array, so that resizing and checkpoints cannot miss one.
  template <class F>
  void for_each_array(F&& f) {
    f(first), f(second);
    for_each_state_array(f);
  }
  template <class F>
  void for_each_array(F&& f) const {
    const_cast<ContactSet*>(this)->for_each_array([&](const auto& v) { f(v); });
  }
  // What a candidate carries from step to step (all a new list holds besides its identities).
  template <class F>
  void for_each_history_array(F&& f) {
    f(xi), f(dash_n), f(dash_t);
  }
  // What a step finds afresh (the geometry, springs, the scheme's own, law and flags).
  template <class F>
  void for_each_step_array(F&& f) {
    f(nx), f(ny), f(arm_i), f(arm_j), f(spring_n), f(spring_t), f(gain_n), f(gain_t), f(law), f(active), f(sliding);
  }
  // Every array but the candidate's identity (first, second).
  template <class F>
  void for_each_state_array(F&& f) {
    for_each_history_array(f);
    for_each_step_array(f);
  }

  // Every array sized n, all values zero (no contact, no history).
  void reset(std::size_t n) {
    for_each_array([n](auto& v) { v.assign(n, {}); });
  }
  // Forgets the contact's history and this step's data: it has opened.
  void clear(std::size_t k) {
    for_each_state_array([k](auto& v) { v[k] = {}; });
  }
};

// Contact order for the Gauss-Seidel sweeps. The grains are split in two regions by index, below
// and from `split` (after the spatial reordering of the neighbour list these are the lower and the
// upper part of the bed; the split balances the contact work of the two, see
// NeighborList::rebuild), and the candidates in three groups: those within region 0, those
// within region 1, and those that join the two. Each group is coloured so that no grain appears
// twice in a colour (pairs and wall contacts together). The order is group by group, colour by
// colour, pairs then wall contacts; within a colour the pairs touching when the list was built
// come first (so that the kernels skip runs of pairs apart), each part in list order. It depends
// only on the list and its history, never on the number of threads: two threads may take the two
// regions at once (they share no grain) and then the joining group, and a colour may be split
// among threads, without changing a bit of the result.
struct Colouring {
  static constexpr std::size_t kGroups = 3;  // region 0, region 1, joining both
  LineAlignedVector<std::uint32_t> pair_offsets;  // colour c holds pairs [pair_offsets[c], pair_offsets[c+1])
  LineAlignedVector<std::uint32_t> wall_offsets;  // and wall_order[wall_offsets[c]..[c+1])
  LineAlignedVector<std::uint32_t> wall_order;
  std::uint32_t group_begin[kGroups + 1] = {0, 0, 0, 0};  // group g holds colours [group_begin[g], [g+1])
  std::uint32_t split = 0;  // region 0 is the grains [0, split), region 1 [split, n)
  // Region r's tiles (NeighborList), for the sweeps: tile b holds the colours [tile_starts[r][b],
  // [b+1]), its own pairs and those joining it to the tiles before it; the last entry is
  // group_begin[r + 1]. Tiles without a colour are left out, and a thin tile is joined to its
  // neighbour, so a bed of one tile has two entries a region.
  std::vector<std::uint32_t> tile_starts[2];
  std::size_t colours() const { return pair_offsets.empty() ? 0 : pair_offsets.size() - 1; }
};

}  // namespace shearbox
