#pragma once
// Stability limits of a configuration, computed before a run (DESIGN.md section 1, "the
// stability trap"). A mode of frequency omega and damping rate c under the explicit update is
// stable only while (omega dt)^2 + 2 c dt < 4; with implicit dashpots the condition is
// omega dt < 2 for the springs alone, whatever the damping. omega and c of the whole bed are
// bounded by summing, over the most contacts a grain can have, each contact's own rates k*W and
// eta*W (W its inverse effective mass along n, and along t with the spins): the
// Gershgorin/Anderson-Morley bound of the bed's stiffness and damping matrices.
#include <string>

#include "engine/contact_law.hpp"
#include "engine/grains.hpp"
#include "engine/walls.hpp"
#include "engine/world.hpp"

namespace shearbox {

struct StabilityReport {
  int max_contacts = 0;          // most contacts one grain can have (size ratio of the grains)
  double omega_max = 0.0;        // rad/s, bound on the bed's highest frequency
  double damping_rate_max = 0.0; // 1/s, bound on the bed's highest damping rate
  double dt_limit = 0.0;         // s, the largest step the chosen scheme can take
  double dt = 0.0;               // s, the step asked for
  bool stable = false;
  std::string explanation;       // the numbers, in words, for an error message or a log
};

StabilityReport stability_limits(const Grains& grains, const Walls& walls, const ContactLawTable& laws,
                                 const WorldSettings& settings);

}  // namespace shearbox
