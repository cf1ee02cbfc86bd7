#pragma once
// Cumulative energy ledger, J per metre of depth. With the state energies (kinetic,
// gravitational, elastic) it closes the budget:
//   dKE + dPE + dElastic = wall_work - (normal + tangential + slip + opening) + residual,
// where the residual is the integrator's own error (small at a converged step).
namespace shearbox {

struct EnergyLedger {
  double wall_work = 0.0;             // work done by the moving walls on the grains
  double dissipated_normal = 0.0;     // normal dashpots (including the no-tension clamp)
  double dissipated_tangential = 0.0; // tangential dashpots
  double dissipated_slip = 0.0;       // Coulomb sliders
  double lost_at_opening = 0.0;       // tangential spring energy of contacts that opened

  EnergyLedger& operator+=(const EnergyLedger& o) {
    wall_work += o.wall_work;
    dissipated_normal += o.dissipated_normal;
    dissipated_tangential += o.dissipated_tangential;
    dissipated_slip += o.dissipated_slip;
    lost_at_opening += o.lost_at_opening;
    return *this;
  }
  double dissipated() const {
    return dissipated_normal + dissipated_tangential + dissipated_slip + lost_at_opening;
  }
};

}  // namespace shearbox
