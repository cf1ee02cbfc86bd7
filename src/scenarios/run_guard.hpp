#pragma once
// The guards of a run (engine/guards.hpp) as the run loops use them: after every step a cheap
// check that the state is finite, every guards.check_every steps the full check (overlaps, the
// domain). On a violation it writes a diagnostic snapshot to <out>/diagnostic/ (violation.txt,
// grains.csv, contacts.csv) and throws RunGuardError, which the program turns into exit code 3.
// So no row with a NaN is ever written: the run stops at the step the value appears.
#include <filesystem>

#include "engine/guards.hpp"
#include "engine/world.hpp"
#include "scene/scene.hpp"

namespace shearbox {

class RunGuard {
 public:
  RunGuard(const Scene& scene, std::filesystem::path out) : settings_(resolved_guards(scene)), out_(std::move(out)) {}

  void after_step(const World& world) {
    if (settings_.check_every == 0) return;
    if (world.step_count() % settings_.check_every == 0 || !world.last_step_finite()) check(world);
  }
  // Before a row is written: a state that is finite but too large to square (its kinetic energy is
  // infinite) is stopped as a guard's violation, not left to a writer's refusal of an infinite value.
  void before_record(const World& world) const {
    if (settings_.check_every != 0 && !state_is_finite(world)) check(world);
  }
  // The full check now; throws RunGuardError after writing the diagnostic snapshot.
  void check(const World& world) const;

 private:
  GuardSettings settings_;
  std::filesystem::path out_;
};

// Writes <out>/diagnostic/ for `violation` and returns the folder.
std::filesystem::path write_guard_diagnostic(const World& world, const GuardViolation& violation,
                                             const GuardSettings& settings, const std::filesystem::path& out);

}  // namespace shearbox
