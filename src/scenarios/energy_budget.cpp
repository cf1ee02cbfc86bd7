#include "scenarios/energy_budget.hpp"

#include <algorithm>
#include <cmath>

namespace shearbox {

EnergyState energy_state(const World& world) {
  return {world.kinetic_energy(), world.potential_energy(), world.elastic_energy(), world.ledger()};
}

double EnergyBudget::residual(const EnergyState& a, const EnergyState& b) {
  const double work = b.ledger.wall_work - a.ledger.wall_work;
  const double dissipated = b.ledger.dissipated() - a.ledger.dissipated();
  return (b.mechanical() - a.mechanical()) - work + dissipated;
}

double EnergyBudget::scale(const EnergyState& a, const EnergyState& b) {
  return std::max({std::abs(b.ledger.wall_work - a.ledger.wall_work), std::abs(b.ledger.dissipated() - a.ledger.dissipated()),
                   std::abs(b.kinetic - a.kinetic), std::abs(b.gravitational - a.gravitational),
                   std::abs(b.elastic - a.elastic)});
}

void EnergyBudget::begin_stage(const World& world, const std::string& name) {
  stage_start_ = energy_state(world);
  stage_name_ = name;
}

void EnergyBudget::end_stage(const World& world) {
  const EnergyState now = energy_state(world);
  const double r = residual(stage_start_, now), s = scale(stage_start_, now);
  stages_[stage_name_] = {
      {"wall_work_J_per_m", now.ledger.wall_work - stage_start_.ledger.wall_work},
      {"dissipated_normal_J_per_m", now.ledger.dissipated_normal - stage_start_.ledger.dissipated_normal},
      {"dissipated_tangential_J_per_m", now.ledger.dissipated_tangential - stage_start_.ledger.dissipated_tangential},
      {"dissipated_slip_J_per_m", now.ledger.dissipated_slip - stage_start_.ledger.dissipated_slip},
      {"lost_at_opening_J_per_m", now.ledger.lost_at_opening - stage_start_.ledger.lost_at_opening},
      {"kinetic_change_J_per_m", now.kinetic - stage_start_.kinetic},
      {"gravitational_change_J_per_m", now.gravitational - stage_start_.gravitational},
      {"elastic_change_J_per_m", now.elastic - stage_start_.elastic},
      {"residual_J_per_m", r},
      {"relative_error", s > 0.0 ? std::abs(r) / s : 0.0},
  };
}

void EnergyBudget::save(ByteWriter& out) const {
  for (const EnergyState* e : {&start_, &stage_start_})
    for (double d : {e->kinetic, e->gravitational, e->elastic, e->ledger.wall_work, e->ledger.dissipated_normal,
                     e->ledger.dissipated_tangential, e->ledger.dissipated_slip, e->ledger.lost_at_opening})
      out.put(d);
  out.put(stage_name_);
  out.put(stages_.dump());
}

void EnergyBudget::load(ByteReader& in) {
  for (EnergyState* e : {&start_, &stage_start_}) {
    e->kinetic = in.get<double>();
    e->gravitational = in.get<double>();
    e->elastic = in.get<double>();
    EnergyLedger& l = e->ledger;
    for (double* d : {&l.wall_work, &l.dissipated_normal, &l.dissipated_tangential, &l.dissipated_slip, &l.lost_at_opening})
      *d = in.get<double>();
  }
  stage_name_ = in.get_string();
  stages_ = nlohmann::json::parse(in.get_string());
}

std::vector<std::string> energy_budget_columns() {
  return {"time_s",
          "energy_kinetic_J_per_m",
          "energy_gravitational_J_per_m",
          "energy_elastic_J_per_m",
          "energy_wall_work_J_per_m",
          "energy_dissipated_normal_J_per_m",
          "energy_dissipated_tangential_J_per_m",
          "energy_dissipated_slip_J_per_m",
          "energy_lost_at_opening_J_per_m",
          "energy_residual_J_per_m"};
}

std::vector<CsvValue> EnergyBudget::row(const World& world) const {
  const EnergyState s = energy_state(world);
  return {world.time(), s.kinetic, s.gravitational, s.elastic, s.ledger.wall_work, s.ledger.dissipated_normal,
          s.ledger.dissipated_tangential, s.ledger.dissipated_slip, s.ledger.lost_at_opening, residual(start_, s)};
}

nlohmann::json EnergyBudget::summary(const World& world) const {
  const EnergyState now = energy_state(world);
  const double r = residual(start_, now), s = scale(start_, now);
  nlohmann::json out = stages_;
  out["total"] = {{"residual_J_per_m", r}, {"relative_error", s > 0.0 ? std::abs(r) / s : 0.0}};
  return out;
}

}  // namespace shearbox
