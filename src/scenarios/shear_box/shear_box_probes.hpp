#pragma once
// The measurements of a shear-box run (DESIGN.md section 3, names of docs/outputs.md): sums over
// every step of a recording interval, and the state at its end, as one row of timeseries.csv.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/byte_stream.hpp"
#include "engine/parallel.hpp"
#include "engine/world.hpp"
#include "measure/window.hpp"
#include "output/csv_writer.hpp"
#include "scenarios/energy_budget.hpp"
#include "scenarios/shear_box/shear_box.hpp"

namespace shearbox {

class ShearBoxProbes {
 public:
  ShearBoxProbes(const ShearBoxSpec& spec, const ShearBoxWalls& walls, const World& world);

  std::vector<std::string> columns() const;
  // Fixes the upper porosity window from the free surface at the start of shear.
  void begin_shear(const World& world);
  // After each step, in two calls: sum_part() by each thread of the world's team (World::run's
  // each_thread: the sums over the pairs, wall contacts and grains of that thread's part; alone,
  // once for all of them), then after_step() on one thread, which adds the parts in order.
  void sum_part(const World& world, int thread, bool team);
  void after_step(const World& world);
  // The row of the interval that ends now; starts the next interval.
  std::vector<CsvValue> row(const World& world, const std::string& stage, double shear_displacement);

  // Of the last row: what the critical-failure search follows, and how fast the fastest grains
  // of the upper box went and where they were.
  struct FastGrains {
    double p95 = 0.0;  // the interval's largest 95th-percentile speed, m/s
    Vec2 centroid{};   // of the fastest 5 % at that moment, m
  };
  double last_upper_sum() const { return last_upper_sum_; }
  FastGrains last_fast_grains() const { return last_fast_; }
  // Accumulated over the shear stage: sum of |residual| and of |terms| of the momentum balance.
  double balance_residual_sum() const { return balance_abs_residual_; }
  double balance_term_sum() const { return balance_abs_terms_; }
  const Rect& upper_window() const { return upper_window_; }
  // Stresses of the last row, Pa (docs/outputs.md, shear under normal load).
  // Plain doubles, so that a checkpoint writes a row whole (ByteWriter::put).
  struct Stresses {
    double wall = 0, upper_box = 0, plane = 0, normal_plane = 0, lid = 0, lid_displacement = 0, inertial = 0;
  };
  static_assert(sizeof(Stresses) == 7 * sizeof(double), "no padding: a checkpoint holds its bytes");
  const Stresses& last_stresses() const { return last_stresses_; }
  EnergyBudget& budget() { return budget_; }
  // Checkpoints (scenarios/checkpoint.hpp): everything the probes hold that the World does not.
  void save(ByteWriter& out) const;
  void load(ByteReader& in);

 private:
  struct Interval {
    std::uint64_t steps = 0;
    double shear_force = 0.0, sum_upper = 0.0, sum_lower = 0.0, kinetic = 0.0;
    double plane = 0.0, left = 0.0, right = 0.0, lips = 0.0, flux = 0.0;
    double plane_y = 0.0, upper_box_x = 0.0, lid_y_force = 0.0;
    std::vector<Vec2> wall_force;
    std::int64_t crossed_down = 0, crossed_up = 0;
    double fast_p95 = 0.0;
    Vec2 fast_centroid{};
    double momentum_start = 0.0;
  };
  double upper_momentum(const World& world) const;
  // The lowest point of the free surface more than 2 diameters from the side walls (the box's
  // height when none is found): the top of the windows that must hold only grains.
  double lowest_surface(const World& world) const;
  void sample_fast_grains(const World& world);
  double inertial_number(const World& world, double& zone_width) const;

  // One part's sums of a step (the engine's regions 0 and 1 and the pairs joining them), added in
  // part order: the same bits on one thread or two. A cache line to itself: two threads write
  // their own parts at once.
  struct alignas(64) Part {
    double sum_upper = 0.0, sum_lower = 0.0, plane = 0.0, plane_y = 0.0, flux = 0.0, kinetic = 0.0;
    double left = 0.0, right = 0.0, lips = 0.0;  // the upper bed's wall contacts, x
    std::int64_t crossed_up = 0, crossed_down = 0;
  };
  void sum_pairs(const World& world, int group);
  void sum_walls(const World& world, int region);
  void sum_grains(const World& world, int region);

  ShearBoxSpec spec_;
  std::array<Part, 3> parts_{};
  PairBarrier part_barrier_;  // spins, as the step's own barriers do (engine/parallel.hpp)
  ShearBoxWalls walls_;
  std::vector<std::string> wall_names_;
  EnergyBudget budget_;
  Interval interval_;
  std::vector<std::uint8_t> upper_;  // by grain id: centre above the shear plane (after the last step)
  Rect upper_window_{};
  bool shearing_ = false;
  double interval_start_time_ = 0.0;
  double last_upper_sum_ = 0.0;
  FastGrains last_fast_;
  double balance_abs_residual_ = 0.0, balance_abs_terms_ = 0.0;
  double lid_start_y_ = 0.0;
  Stresses last_stresses_;
};

// The free surface over the upper box: one column per grain diameter.
std::vector<std::pair<double, double>> surface_profile(const World& world, const ShearBoxSpec& spec);

}  // namespace shearbox
