#pragma once
// The loading lid's servo: before each step it sets the lid's vertical velocity from the force
// the grains put on it in the last step, so that the force over the box width holds the target
// normal stress (or it stops the lid, to hold its height).
#include <nlohmann/json.hpp>

#include "engine/byte_stream.hpp"
#include "engine/world.hpp"
#include "scenarios/shear_box/shear_box.hpp"

namespace shearbox {

class LidServo {
 public:
  LidServo(const ShearBoxSpec& spec, const ShearBoxWalls& walls, const Scene& scene);
  bool present() const { return lid_ != SIZE_MAX; }
  // Puts the lid just above the highest grain, ready to press.
  void lower_onto_bed(World& world) const;
  // hold_stress: servo on the target stress; otherwise the lid stays where it is.
  void drive(World& world, bool hold_stress);
  nlohmann::json summary(const Scene& scene) const;
  // Checkpoints: the smoothed force and the integral term.
  void save(ByteWriter& out) const {
    out.put(force_);
    out.put(integral_);
  }
  void load(ByteReader& in) {
    force_ = in.get<double>();
    integral_ = in.get<double>();
  }

 private:
  const ShearBoxSpec& spec_;
  std::size_t lid_;
  double kn_wall_ = 0.0;   // N/m, grain-lid contact stiffness (after scaling)
  double force_ = -1.0;    // N/m, the lid's force smoothed over the last steps (< 0: none yet)
  double integral_ = 0.0;  // m, the integral term's share of the lid's position
};

}  // namespace shearbox
