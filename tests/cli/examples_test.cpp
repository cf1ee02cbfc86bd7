// The examples of examples/ run through the program and show what their comments promise.
#include <cmath>
#include <numbers>

#include "cli_support.hpp"
#include "scenarios/csv_table.hpp"

namespace shearbox::test {
namespace {

std::string example(const std::string& name) { return std::string(SHEARBOX_SOURCE_DIR) + "/examples/" + name; }

TEST(Examples, TwoGrainCollisionPartsAtTheNoTensionRestitution) {
  CliTempDir dir;
  const ProgramResult r = run_program({"run", example("two-grain-collision.toml"), "--out", (dir / "out").string(), "--quiet"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const CsvTable t((dir / "out/trajectories.csv").string());
  const auto id = t.numbers("id"), vx = t.numbers("vx_m_per_s");
  const double v0 = vx[1] - vx[0];  // first rows: grain 0 then 1 at t = 0
  const double v1 = vx[t.rows - 1] - vx[t.rows - 2];
  ASSERT_EQ(id[t.rows - 2], 0.0);
  // Critically damped grain-grain contact: e = exp(-2) = 0.135; within 2 % at this step.
  EXPECT_NEAR(-v1 / v0, std::exp(-2.0), 0.02 * std::exp(-2.0));
}

TEST(Examples, DiskOnAnInclineRollsAtTwoThirdsOfGSinTheta) {
  CliTempDir dir;
  const ProgramResult r = run_program({"run", example("incline.toml"), "--out", (dir / "out").string(), "--quiet"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const CsvTable t((dir / "out/trajectories.csv").string());
  const auto time = t.numbers("time_s"), vx = t.numbers("vx_m_per_s");
  const double a = (vx[t.rows - 1] - vx[t.rows / 2]) / (time[t.rows - 1] - time[t.rows / 2]);
  const double expected = 2.0 / 3.0 * 9.81 * std::sin(20.0 * std::numbers::pi / 180.0);
  EXPECT_NEAR(a, expected, 0.01 * expected);
}

TEST(Examples, SettlingBedRestsOnItsWalls) {
  CliTempDir dir;
  const ProgramResult r = run_program({"run", example("settling-bed.toml"), "--out", (dir / "out").string(), "--quiet"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const CsvTable t((dir / "out/walls.csv").string());
  const std::size_t last = t.rows - 1;
  const double carried = -(std::stod(t.text.at("floor_fy_N_per_m")[last]) + std::stod(t.text.at("left_fy_N_per_m")[last]) +
                           std::stod(t.text.at("right_fy_N_per_m")[last]));
  const double weight = 300 * 1607.0 * std::numbers::pi * 0.25e-6 * 9.81;
  EXPECT_NEAR(carried, weight, 0.01 * weight);
}

}  // namespace
}  // namespace shearbox::test
