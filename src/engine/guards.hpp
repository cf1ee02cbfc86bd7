#pragma once
// Guards of a run: checks of the state that stop a run which has gone wrong (a non-finite value,
// grains sunk deep into each other or into a wall, a grain that left the domain) before it writes
// nonsense. Linear in the grains and contacts, and deterministic: the same state gives the same
// violation, whatever the thread count (grains are reported by id, ascending).
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/world.hpp"

namespace shearbox {

struct GuardSettings {
  double max_overlap_fraction = 0.5;  // of the smaller radius (the grain's, against a wall)
  double xmin = -1e300, ymin = -1e300, xmax = 1e300, ymax = 1e300;  // m, where grain centres may be
  std::uint64_t check_every = 100;    // steps between full checks (0: no guards)
};

struct GuardViolation {
  std::string what;                      // the failure, in words, with the numbers
  std::uint64_t step = 0;                // the world's step count when found
  std::vector<std::uint32_t> grain_ids;  // the grains concerned, ascending
};

// The first kind of violation found, in this order: non-finite position, velocity or spin; an
// active contact whose overlap exceeds max_overlap_fraction of the smaller radius; a grain centre
// outside the domain. Every grain of that kind is listed.
std::optional<GuardViolation> check_guards(const World& world, const GuardSettings& settings);

// Cheap part of the check, for every step: true when every grain's position is finite and its
// velocity and spin can be squared (a finite speed beyond 1e154 m/s has an infinite kinetic
// energy), and every wall's force and displacement are finite.
bool state_is_finite(const World& world);

// A run stopped by a guard; the program exits with code 3.
class RunGuardError : public std::runtime_error {
 public:
  RunGuardError(GuardViolation violation, const std::string& message)
      : std::runtime_error(message), violation_(std::move(violation)) {}
  const GuardViolation& violation() const { return violation_; }

 private:
  GuardViolation violation_;
};

}  // namespace shearbox
