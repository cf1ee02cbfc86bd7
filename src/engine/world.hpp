#pragma once
// The engine: disks among segment walls under gravity, advanced one step at a time. It knows
// nothing of shear boxes; drivers (scenarios) set wall velocities between steps and read the
// state, contacts, wall forces and energy ledger.
//
// One step, dt (docs/integrator.md says why):
//   1. contact geometry at x_n; springs (normal kn*delta, tangential -ks*xi) and gravity are
//      explicit: v* = v_n + dt M^-1 (F_spring + F_gravity);
//   2. the dashpots are implicit, (M + dt C) v_{n+1} = M v*, solved by projected Gauss-Seidel
//      over the contacts with accumulated dashpot forces; each visit is an exact two-body solve
//      whose impulse is equal and opposite, and is projected on Fn >= 0 and |Ft| <= mu*Fn;
//   3. x_{n+1} = x_n + dt v_{n+1}; xi_{n+1} = xi + dt u_t(v_{n+1}).
#include <cstdint>
#include <string>

#include "engine/contact_law.hpp"
#include "engine/contacts.hpp"
#include "engine/energy.hpp"
#include "engine/grains.hpp"
#include "engine/neighbor.hpp"
#include "engine/walls.hpp"

namespace shearbox {

enum class Scheme {
  implicit_dashpots,  // default: stable at Table 1 and dt = 1e-4 s
  explicit_euler,     // symplectic Euler with the dashpots at v_n (what LAMMPS-like codes do)
};

struct IntegratorSettings {
  Scheme scheme = Scheme::implicit_dashpots;
  int max_sweeps = 50;       // Gauss-Seidel sweeps per step at most
  double tolerance = 1e-6;   // m/s: stop when no sweep changes a contact's velocity by more
  bool warm_start = true;    // start each step from the last step's dashpot forces
};

struct WorldSettings {
  double dt = 1e-4;                 // s
  Vec2 gravity{0.0, -9.81};         // m/s^2
  IntegratorSettings integrator;
  NeighborSettings neighbor;
};

struct SolverStats {
  std::uint64_t steps = 0;
  std::uint64_t sweeps = 0;         // total over all steps
  int last_sweeps = 0;
  int max_sweeps_used = 0;
  std::uint64_t unconverged_steps = 0;  // steps that hit max_sweeps
  double last_residual = 0.0;       // m/s, the largest velocity change of the last sweep
};

class World {
 public:
  World(Grains grains, Walls walls, ContactLawTable laws, WorldSettings settings);

  void step();
  void run(std::uint64_t steps) {
    for (std::uint64_t s = 0; s < steps; ++s) step();
  }

  double time() const { return time_; }
  std::uint64_t step_count() const { return step_count_; }
  double dt() const { return settings_.dt; }
  const WorldSettings& settings() const { return settings_; }

  Grains& grains() { return grains_; }
  const Grains& grains() const { return grains_; }
  Walls& walls() { return walls_; }
  const Walls& walls() const { return walls_; }
  const ContactLawTable& laws() const { return laws_; }
  const ContactSet& pairs() const { return pairs_; }
  const ContactSet& wall_contacts() const { return wall_contacts_; }
  const EnergyLedger& ledger() const { return ledger_; }
  const SolverStats& solver_stats() const { return stats_; }
  const NeighborList& neighbor_list() const { return neighbors_; }

  // State energies, J/m: kinetic (translation + spin), gravitational (relative to y = 0) and
  // elastic (springs at the current positions; a stretch not yet released by an opened contact
  // still counts until the next step books it as lost).
  double kinetic_energy() const;
  double potential_energy() const;
  double elastic_energy() const;

  // Contact point of candidate k (pairs or wall contacts), m.
  Vec2 pair_point(std::size_t k) const;
  Vec2 wall_contact_point(std::size_t k) const;
  // Total contact force on the first grain of candidate k, N/m (zero when not in contact).
  Vec2 pair_force(std::size_t k) const;
  Vec2 wall_contact_force(std::size_t k) const;

  // Forces the solver is about to act with come from the current lists; call after changing
  // grains or walls by hand (e.g. after placing them) so that the lists are rebuilt.
  void invalidate_neighbors() { force_rebuild_ = true; }

 private:
  friend struct WorldStateAccess;  // checkpoints: engine/world_state.hpp

  template <class Visit>
  double for_each_contact_in_order(Visit&& visit);
  void contact_geometry();
  double drop_duplicate_wall_ends();
  void apply_springs_and_gravity();
  void solve_dashpots_implicit();
  void apply_dashpots_explicit();
  void finish_contacts();
  void drift();

  // Solver rows of this step: the active contacts, copied in the fixed colour order (colour 0's
  // pairs, colour 0's wall contacts, colour 1's pairs, ...) so that the spring pass and the
  // sweeps stream through one array. A colour touches no grain twice, pairs and wall contacts
  // included, so a colour may be split among threads without changing a bit.
  struct SolveRow {
    double nx, ny, arm_i, arm_j;      // as in ContactRow
    double spring_n, spring_t;        // N/m
    double dash_n, dash_t;            // N/m, accumulated over the sweeps
    double gain_n, gain_t, w_n, w_t;  // as in ContactRow
    double eta_n, eta_s, mu;          // the contact's law
    std::uint32_t i, j;               // grain i; grain j, or the wall's index
    std::uint32_t k;                  // index in pairs_ or wall_contacts_
    std::uint8_t wall;                // j is a wall
    std::uint8_t sliding;
  };
  void gather_rows();
  void scatter_rows();
  template <class Visit>
  double visit_rows(Visit&& visit);
  std::vector<SolveRow> rows_;
  std::vector<std::uint32_t> row_offsets_;  // colour c holds rows_[row_offsets_[c]..[c+1])
  std::vector<Velocity> wall_vel_;          // wall velocities as bodies of zero inverse mass

  Grains grains_;
  Walls walls_;
  ContactLawTable laws_;
  WorldSettings settings_;
  NeighborList neighbors_;
  ContactSet pairs_;
  ContactSet wall_contacts_;
  Colouring colouring_;
  std::vector<std::uint8_t> wall_at_end_;  // this step: the wall contact is at a rounded end
  std::vector<Velocity> vel_old_;  // v_n, for energy bookkeeping over the step
  EnergyLedger ledger_;
  SolverStats stats_;
  double time_ = 0.0;
  std::uint64_t step_count_ = 0;
  bool force_rebuild_ = true;
};

}  // namespace shearbox
