#include "scenarios/shear_box/lid_servo.hpp"

#include <algorithm>
#include <cmath>

namespace shearbox {

LidServo::LidServo(const ShearBoxSpec& spec, const ShearBoxWalls& walls, const Scene& scene) : spec_(spec), lid_(walls.lid) {
  if (!present()) return;
  const std::uint32_t wall_material = scene.walls[lid_].material;
  for (std::uint32_t m : scene.grains.material)
    if (scene.laws.has(m, wall_material)) kn_wall_ = std::max(kn_wall_, scene.laws.get(m, wall_material).kn);
}

void LidServo::lower_onto_bed(World& world) const {
  if (!present()) return;
  const Grains& g = world.grains();
  double top = spec_.shear_plane;
  for (std::size_t i = 0; i < g.size(); ++i)
    if (g.pos[i].x > 0.0 && g.pos[i].x < spec_.width) top = std::max(top, g.pos[i].y + g.radius[i]);
  Wall& lid = world.walls()[lid_];
  lid.a.y = lid.b.y = std::min(spec_.height, top + 0.25 * spec_.radius);
  world.invalidate_neighbors();  // the lid jumped: the candidate lists must see it
}

void LidServo::drive(World& world, bool hold_stress) {
  if (!present()) return;
  Wall& lid = world.walls()[lid_];
  if (!hold_stress) {
    lid.velocity = {0.0, 0.0};
    return;
  }
  // Proportional-integral velocity control on the force smoothed over about 10 steps (the
  // contacts under the lid rattle far faster than the bed deforms). The lid's stiffness against
  // the bed is at most its contacts' in parallel, n kn, so a proportional move of
  // gain * error / (n kn) a step corrects at most that fraction of the error: stable for
  // gain < 1; the integral term removes the bias a rattling bed would leave; the speed limit
  // keeps the approach gentle.
  std::size_t contacts = 0;
  const ContactSet& wc = world.wall_contacts();
  for (std::size_t k = 0; k < wc.size(); ++k) contacts += wc.active[k] && wc.second[k] == lid_;
  force_ = force_ < 0.0 ? lid.force.y : force_ + 0.1 * (lid.force.y - force_);
  const double target = spec_.lid.normal_stress * spec_.width;  // N/m
  const double error = force_ - target;                          // > 0: pressed too hard, go up
  const double compliance = 1.0 / (kn_wall_ * double(std::max<std::size_t>(contacts, 1)));  // m per N/m
  integral_ = contacts > 0 ? integral_ + 0.005 * spec_.lid.servo_gain * error * compliance : 0.0;
  const double v = (spec_.lid.servo_gain * error * compliance + integral_) / world.dt();
  lid.velocity = {0.0, std::clamp(v, -spec_.lid.max_speed, spec_.lid.max_speed)};
}

nlohmann::json LidServo::summary(const Scene& scene) const {
  if (!present()) return nullptr;
  const double kn = softest_contact(scene);
  return {{"mode", spec_.lid.mode == LidSpec::Mode::stress ? "stress" : "height"},
          {"target_stress_Pa", spec_.lid.normal_stress},
          {"stiffness_scale", spec_.lid.stiffness_scale},
          {"stiffness_number", kn / (spec_.lid.normal_stress * 1.0)},
          {"dt_s", scene.settings.dt},
          {"shear_speed_m_per_s", spec_.shear_speed}};
}

}  // namespace shearbox
