// Runs stopped by a guard: exit code 3, a message with the step and the grain ids, a diagnostic
// snapshot in <out>/diagnostic/, and the files written before the stop hold complete rows and no
// NaN or infinity.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "cli/cli_support.hpp"

namespace shearbox::test {
namespace {

// A grain shot at a floor so soft (kn = 1e-3 N/m) that it passes through and leaves the domain
// (by default the walls' and grains' box grown by 10 grain diameters: below y = -0.01 m).
const std::string escaping = R"([simulation]
time_step = 1e-4
gravity = [0.0, 0.0]

[[materials]]
name = "grain"
density = 1607.0

[[materials]]
name = "wall"

[[interactions]]
between = ["grain", "wall"]
kn = 1e-3

[[walls]]
name = "floor"
from = [0.0, 0.0]
to = [0.01, 0.0]
material = "wall"

[[grains]]
kind = "single"
material = "grain"
radius = 0.5e-3
position = [0.005, 0.002]
velocity = [0.0, -1.0]

[[stages]]
duration = 0.1

[output]
interval = 1e-3
track = [0]
)";

// Two grains pushed into each other with a spring so soft (kn = 1 N/m) that they sink through.
const std::string sinking = R"([simulation]
time_step = 1e-5
gravity = [0.0, 0.0]

[[materials]]
name = "grain"
density = 1607.0

[[interactions]]
between = ["grain", "grain"]
kn = 1.0

[[grains]]
kind = "single"
material = "grain"
radius = 0.5e-3
position = [0.0, 0.0]
velocity = [0.5, 0.0]

[[grains]]
kind = "single"
material = "grain"
radius = 0.5e-3
position = [1.1e-3, 0.0]
velocity = [-0.5, 0.0]

[[stages]]
duration = 0.01

[output]
interval = 1e-4
track = [0, 1]
)";

// Every CSV file under `dir` but the diagnostic: whole rows of the header's width, no NaN or inf.
void expect_clean_csv(const std::filesystem::path& dir) {
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    if (entry.path().extension() != ".csv" || entry.path().parent_path().filename() == "diagnostic") continue;
    ++files;
    const std::string text = read_text(entry.path());
    ASSERT_FALSE(text.empty()) << entry.path();
    EXPECT_EQ(text.back(), '\n') << entry.path() << ": the last row is cut";
    std::string lower = text;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    EXPECT_EQ(lower.find("nan"), std::string::npos) << entry.path();
    EXPECT_EQ(lower.find("inf"), std::string::npos) << entry.path();
    std::istringstream lines(text);
    std::string header;
    std::getline(lines, header);
    const auto width = std::count(header.begin(), header.end(), ',');
    int rows = 0;
    for (std::string line; std::getline(lines, line); ++rows)
      EXPECT_EQ(std::count(line.begin(), line.end(), ','), width) << entry.path() << " row " << rows + 1;
  }
  EXPECT_GE(files, 2) << "the run wrote no time series before it stopped";
}

TEST(RunGuard, GrainLeavingTheDomainStopsTheRunWithExitCode3) {
  ScratchDir dir;
  write_text(dir / "escaping.toml", escaping);
  const ProgramResult r = run_program({"run", "escaping.toml", "--out", "out", "--quiet"}, dir.path());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  // 1 m/s from y = 2 mm: below y = -10.5 mm (the domain's bottom) after 125 steps; found at 200.
  EXPECT_NE(r.output.find("run stopped by a guard at step 200"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("left the domain"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(grains 0)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("diagnostic snapshot in out/diagnostic"), std::string::npos) << r.output;
  const std::string violation = read_text(dir / "out" / "diagnostic" / "violation.txt");
  EXPECT_NE(violation.find("step: 200"), std::string::npos) << violation;
  EXPECT_NE(violation.find("grain_ids: 0\n"), std::string::npos) << violation;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "diagnostic" / "grains.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "diagnostic" / "contacts.csv"));
  expect_clean_csv(dir / "out");
  // The rows go up to the stop: 1e-3 s apart, the last at t = 0.019 s (step 190; the stop at 200
  // comes before that step's row).
  const std::string tracks = read_text(dir / "out" / "trajectories.csv");
  const std::size_t last = tracks.rfind('\n', tracks.size() - 2) + 1;
  EXPECT_NEAR(std::stod(tracks.substr(last)), 0.019, 1e-9) << tracks;
}

// A guard that stops one run of a series stops the program with code 3 too, named by the run.
TEST(RunGuard, SeriesStoppedByAGuardExitWithCode3) {
  ScratchDir dir;
  const std::string config = std::string(SHEARBOX_SOURCE_DIR) + "/configs/";
  const std::vector<std::string> reduced = {"--quiet", "--set", "shear_box.grain_count=200", "--set",
                                            "shear_box.consolidation=0.01", "--set", "shear_box.shear_distance=1e-5",
                                            "--set", "guards.domain=[0.0, 0.0, 0.001, 0.001]", "--set", "guards.check_every=1"};
  std::vector<std::string> sweep = {"sweep", config + "normal-load.toml", "--normal-stress", "1,2", "--out", "sweep"};
  sweep.insert(sweep.end(), reduced.begin(), reduced.end());
  const ProgramResult s = run_program(sweep, dir.path());
  EXPECT_EQ(s.exit_code, 3) << s.output;
  EXPECT_NE(s.output.find("sigma_1kPa/seed_1: run stopped by a guard at step 1"), std::string::npos) << s.output;
  std::vector<std::string> seeds = {"run", config + "paper.toml", "--seeds", "1,2", "--out", "seeds"};
  seeds.insert(seeds.end(), reduced.begin(), reduced.end());
  const ProgramResult e = run_program(seeds, dir.path());
  EXPECT_EQ(e.exit_code, 3) << e.output;
  EXPECT_NE(e.output.find("seed 1: run stopped by a guard at step 1"), std::string::npos) << e.output;
}

TEST(RunGuard, GrainsSinkingIntoEachOtherStopTheRun) {
  ScratchDir dir;
  write_text(dir / "sinking.toml", sinking);
  const ProgramResult r = run_program({"run", "sinking.toml", "--out", "out", "--quiet"}, dir.path());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("at step 100"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("overlap beyond the limit"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("limit 0.5 (guards.max_overlap_fraction)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(grains 0, 1)"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "diagnostic" / "violation.txt"));
  const std::string contacts = read_text(dir / "out" / "diagnostic" / "contacts.csv");
  EXPECT_NE(contacts.find("\ngrain,0,1,"), std::string::npos) << contacts;
  expect_clean_csv(dir / "out");
}

// A spring of 1e300 N/m, run as asked beyond its stability limit: within a hundred steps the
// grains move so fast that their kinetic energy overflows while their state is still finite. The
// run stops as at a non-finite value (exit 3, a diagnostic), with its rows up to then clean; it
// once went on to the first row and stopped with a writer's refusal of an infinite energy.
TEST(RunGuard, AKineticEnergyThatOverflowsStopsTheRun) {
  ScratchDir dir;
  const ProgramResult r = run_program(
      {"run", std::string(SHEARBOX_SOURCE_DIR) + "/examples/settling-bed.toml", "--out", "out", "--quiet", "--set",
       "interactions.0.kn=1e300", "--set", "integrator.stability_limit=warn", "--set", "guards.check_every=100000"},
      dir.path());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("too large to square"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "diagnostic" / "violation.txt"));
  expect_clean_csv(dir / "out");
}

TEST(RunGuard, SettingsComeFromTheGuardsTable) {
  ScratchDir dir;
  write_text(dir / "sinking.toml", sinking);
  // A looser limit and a finer check: caught later in overlap, at a step of its own.
  const ProgramResult later = run_program({"run", "sinking.toml", "--out", "a", "--quiet", "--set",
                                           "guards.max_overlap_fraction=1.5", "--set", "guards.check_every=7"},
                                          dir.path());
  EXPECT_EQ(later.exit_code, 3) << later.output;
  EXPECT_NE(later.output.find("limit 1.5"), std::string::npos) << later.output;
  // check_every = 0: no guards, the run ends normally.
  const ProgramResult off =
      run_program({"run", "sinking.toml", "--out", "b", "--quiet", "--set", "guards.check_every=0"}, dir.path());
  EXPECT_EQ(off.exit_code, 0) << off.output;
  // A domain given by hand that the grains start outside of.
  const ProgramResult tight = run_program(
      {"run", "sinking.toml", "--out", "c", "--quiet", "--set", "guards.domain=[0.0005, -1.0, 1.0, 1.0]", "--set", "guards.check_every=1"},
      dir.path());
  EXPECT_EQ(tight.exit_code, 3) << tight.output;
  EXPECT_NE(tight.output.find("left the domain [0.0005, -1, 1, 1] m"), std::string::npos) << tight.output;
  EXPECT_NE(tight.output.find("(grains 0)"), std::string::npos) << tight.output;
}

}  // namespace
}  // namespace shearbox::test
