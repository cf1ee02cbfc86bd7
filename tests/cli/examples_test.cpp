// The examples of examples/ run through the program and show what their comments promise.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "scenarios/csv_table.hpp"

namespace shearbox::test {
namespace {

std::string example(const std::string& name) { return std::string(SHEARBOX_SOURCE_DIR) + "/examples/" + name; }

TEST(Examples, TwoGrainCollisionPartsAtTheNoTensionRestitution) {
  ScratchDir dir;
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
  ScratchDir dir;
  const ProgramResult r = run_program({"run", example("incline.toml"), "--out", (dir / "out").string(), "--quiet"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const CsvTable t((dir / "out/trajectories.csv").string());
  const auto time = t.numbers("time_s"), vx = t.numbers("vx_m_per_s");
  const double a = (vx[t.rows - 1] - vx[t.rows / 2]) / (time[t.rows - 1] - time[t.rows / 2]);
  const double expected = 2.0 / 3.0 * 9.81 * std::sin(20.0 * std::numbers::pi / 180.0);
  EXPECT_NEAR(a, expected, 0.01 * expected);
}

TEST(Examples, SettlingBedRestsOnItsWalls) {
  ScratchDir dir;
  const ProgramResult r = run_program({"run", example("settling-bed.toml"), "--out", (dir / "out").string(), "--quiet"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const CsvTable t((dir / "out/walls.csv").string());
  const std::size_t last = t.rows - 1;
  const double carried = -(std::stod(t.text.at("floor_fy_N_per_m")[last]) + std::stod(t.text.at("left_fy_N_per_m")[last]) +
                           std::stod(t.text.at("right_fy_N_per_m")[last]));
  const double weight = 300 * 1607.0 * std::numbers::pi * 0.25e-6 * 9.81;
  EXPECT_NEAR(carried, weight, 0.01 * weight);
}

// The README's scene, as a reader copies it: it runs, and its walls carry the bed's weight.
TEST(Examples, ReadmeSceneRunsAndRestsOnItsWalls) {
  ScratchDir dir;
  const std::string readme = read_text(std::string(SHEARBOX_SOURCE_DIR) + "/README.md");
  const std::size_t section = readme.find("## Scenes by example");
  ASSERT_NE(section, std::string::npos);
  const std::size_t begin = readme.find("```toml\n", section) + 8, end = readme.find("```", begin);
  ASSERT_NE(end, std::string::npos);
  write_text(dir / "readme.toml", readme.substr(begin, end - begin));
  const ProgramResult r = run_program({"run", "readme.toml", "--out", "out", "--quiet"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const CsvTable t((dir / "out/walls.csv").string());
  const std::size_t last = t.rows - 1;
  double carried = 0.0;
  for (const char* wall : {"floor_fy_N_per_m", "left_fy_N_per_m", "right_fy_N_per_m"}) carried -= std::stod(t.text.at(wall)[last]);
  const double weight = 300 * 1607.0 * std::numbers::pi * 0.25e-6 * 9.81;
  EXPECT_NEAR(carried, weight, 0.01 * weight);
}

// The closing line tells where the wall time went, as summary.json does: the rebuilds and the
// recording, each a part of the whole.
TEST(Examples, ClosingLineSplitsTheWallTimeAsTheSummary) {
  ScratchDir dir;
  const ProgramResult r = run_program({"run", example("settling-bed.toml"), "--out", (dir / "out").string(), "--quiet"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::size_t at = r.output.find(" in ");
  ASSERT_NE(at, std::string::npos) << r.output;
  double wall = -1, rate = -1, rebuilds = -1, recording = -1;
  ASSERT_EQ(std::sscanf(r.output.c_str() + at, " in %lf s (%lf particle-steps/s; neighbour rebuilds %lf s, recording %lf s)",
                        &wall, &rate, &rebuilds, &recording),
            4)
      << r.output;
  const auto summary = nlohmann::json::parse(read_text(dir / "out/summary.json"));
  EXPECT_NEAR(wall, summary["wall_time_s"].get<double>(), 0.005 + 1e-9);
  EXPECT_NEAR(rebuilds, summary["neighbor_rebuild_wall_time_s"].get<double>(), 0.005 + 1e-9);
  EXPECT_NEAR(recording, summary["recording_wall_time_s"].get<double>(), 0.005 + 1e-9);
  EXPECT_GT(summary["neighbor_rebuild_wall_time_s"].get<double>(), 0.0);
  EXPECT_GT(summary["recording_wall_time_s"].get<double>(), 0.0);
  EXPECT_LT(summary["neighbor_rebuild_wall_time_s"].get<double>() + summary["recording_wall_time_s"].get<double>(),
            summary["wall_time_s"].get<double>());
}

}  // namespace
}  // namespace shearbox::test
