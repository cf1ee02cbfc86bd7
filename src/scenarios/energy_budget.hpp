#pragma once
// The energy budget of a run: state energies and the engine's cumulative ledger, and the
// closing error dKE + dPE + dElastic - W_walls + D (zero for exact bookkeeping), overall and
// per stage.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/byte_stream.hpp"
#include "engine/world.hpp"
#include "output/csv_writer.hpp"

namespace shearbox {

struct EnergyState {
  double kinetic = 0.0, gravitational = 0.0, elastic = 0.0;
  EnergyLedger ledger;
  double mechanical() const { return kinetic + gravitational + elastic; }
};

EnergyState energy_state(const World& world);

class EnergyBudget {
 public:
  explicit EnergyBudget(const World& world) : start_(energy_state(world)), stage_start_(start_) {}

  // Residual since `from`: positive when the grains hold more energy than the books explain.
  static double residual(const EnergyState& from, const EnergyState& to);
  // The largest of the stage's work, dissipation and energy changes: what its error is relative to.
  static double scale(const EnergyState& from, const EnergyState& to);

  void begin_stage(const World& world, const std::string& name);
  void end_stage(const World& world);
  std::vector<CsvValue> row(const World& world) const;
  nlohmann::json summary(const World& world) const;

  // For checkpoints (scenarios/checkpoint.hpp): everything the budget has accumulated.
  void save(ByteWriter& out) const;
  void load(ByteReader& in);

 private:
  EnergyState start_, stage_start_;
  std::string stage_name_;
  nlohmann::json stages_ = nlohmann::json::object();
};

std::vector<std::string> energy_budget_columns();

}  // namespace shearbox
