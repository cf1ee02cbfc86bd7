// timeseries.csv's columns hold what their names say: the relations between them that the probes
// build in (a stress is its force over the box width, the momentum balance's residual is the rate
// less the forces) hold row by row, so two columns written in each other's place would show.
#include <cmath>
#include <string>

#include "cli_support.hpp"
#include "scenarios/csv_table.hpp"

namespace shearbox::test {
namespace {

TEST(TimeSeriesColumns, RelationsBetweenTheColumnsOfALidRun) {
  ScratchDir dir;
  const double width = 0.02, speed = 1e-3;  // m, m/s
  const ProgramResult r = run_small_lid_box(dir.path(), "1e-3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const CsvTable t((dir / "out" / "timeseries.csv").string());
  ASSERT_GT(t.rows, 30u);
  const auto col = [&](const char* name) { return t.numbers(name); };
  const auto time = col("time_s"), d = col("shear_displacement_mm");
  const auto shear_force = col("shear_force_N_per_m"), wall_stress = col("shear_stress_wall_Pa");
  const auto lid_force = col("lid_force_N_per_m"), lid_stress = col("lid_stress_Pa");
  const auto plane = col("balance_plane_fx_N_per_m"), plane_stress = col("shear_stress_plane_Pa");
  const auto rate = col("balance_momentum_rate_fx_N_per_m"), residual = col("balance_residual_fx_N_per_m");
  const auto left = col("balance_left_wall_fx_N_per_m"), right = col("balance_right_wall_fx_N_per_m");
  const auto lips = col("balance_lips_fx_N_per_m"), flux = col("balance_flux_fx_N_per_m");
  const auto lid_y = col("lid_y_m"), lid_displacement = col("lid_displacement_m");
  const auto& stage = t.text.at("stage");
  std::size_t shear_rows = 0, first_shear = t.rows;
  for (std::size_t k = 0; k < t.rows; ++k) {
    const auto near = [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b)) + 1e-300; };
    EXPECT_TRUE(near(wall_stress[k] * width, shear_force[k])) << "row " << k;
    EXPECT_TRUE(near(lid_stress[k] * width, lid_force[k])) << "row " << k;
    EXPECT_TRUE(near(plane_stress[k] * width, plane[k])) << "row " << k;  // direction +x
    const double terms = std::abs(rate[k]) + std::abs(plane[k]) + std::abs(left[k]) + std::abs(right[k]) +
                         std::abs(lips[k]) + std::abs(flux[k]);
    EXPECT_NEAR(residual[k], rate[k] - (plane[k] + left[k] + right[k] + lips[k] + flux[k]), 1e-12 * terms + 1e-300)
        << "row " << k;
    if (k > 0) {
      EXPECT_GT(time[k], time[k - 1]) << "row " << k;
    }
    if (stage[k] != "shear") {
      EXPECT_EQ(d[k], 0.0) << "row " << k;
      EXPECT_EQ(lid_displacement[k], 0.0) << "row " << k;
      continue;
    }
    if (first_shear == t.rows) first_shear = k;
    ++shear_rows;
  }
  ASSERT_GT(shear_rows, 10u);
  // In shear the lower box has moved at the shear speed since the shear began, and the lid has
  // moved from where it was then.
  const double start = time[first_shear] - d[first_shear] * 1e-3 / speed;
  const double lid_start = lid_y[first_shear] - lid_displacement[first_shear];
  for (std::size_t k = first_shear; k < t.rows; ++k) {
    EXPECT_NEAR(d[k], (time[k] - start) * speed * 1e3, 1e-9) << "row " << k;
    EXPECT_NEAR(lid_displacement[k], lid_y[k] - lid_start, 1e-15) << "row " << k;
  }
  EXPECT_EQ(stage.front(), "consolidation");
  EXPECT_EQ(stage[first_shear - 1], "loading");
}

}  // namespace
}  // namespace shearbox::test
