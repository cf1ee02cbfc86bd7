// `run --seeds`: each seed a complete run of its own, and over them ensemble.csv (each column's
// mean and sample standard deviation, row by row) and ensemble.json (the critical failures),
// checked against the seeds' own files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/cli_support.hpp"
#include "scenarios/csv_table.hpp"

namespace shearbox::test {
namespace {

namespace fs = std::filesystem;

TEST(Ensemble, ItsTablesAreTheSeedsMeansAndDeviations) {
  ScratchDir dir;
  const ProgramResult r = run_program(
      {"run", std::string(SHEARBOX_SOURCE_DIR) + "/configs/paper.toml", "--seeds", "3,1", "--out", "e", "--quiet",
       "--set", "shear_box.grain_count=300", "--set", "shear_box.width=0.02", "--set", "shear_box.shear_plane=0.008",
       "--set", "shear_box.height=0.04", "--set", "shear_box.consolidation=0.3", "--set", "shear_box.shear_distance=5e-4"},
      dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const CsvTable a((dir / "e/seed_3/timeseries.csv").string()), b((dir / "e/seed_1/timeseries.csv").string());
  const CsvTable e((dir / "e/ensemble.csv").string());
  ASSERT_EQ(e.rows, std::min(a.rows, b.rows));
  EXPECT_EQ(e.text.at("time_s"), std::vector<std::string>(a.text.at("time_s").begin(), a.text.at("time_s").begin() + long(e.rows)));
  int differing = 0;
  for (const std::string& c : a.header) {
    if (c == "time_s" || c == "stage" || c == "shear_displacement_mm") continue;
    const auto x = a.numbers(c), y = b.numbers(c), mean = e.numbers(c + "_mean"), sd = e.numbers(c + "_std");
    for (std::size_t k = 0; k < e.rows; ++k) {
      const double scale = std::max(std::abs(x[k]), std::abs(y[k]));
      ASSERT_NEAR(mean[k], 0.5 * (x[k] + y[k]), 1e-12 * scale) << c << " row " << k;
      // Two seeds: s = |a - b| / sqrt(2) (divisor N - 1), 0 where they agree.
      ASSERT_NEAR(sd[k], std::abs(x[k] - y[k]) / std::sqrt(2.0), 1e-12 * scale) << c << " row " << k;
      differing += x[k] != y[k];
    }
  }
  EXPECT_GT(differing, 100) << "two seeds should differ";
  std::ifstream in(dir / "e/ensemble.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["seeds"], nlohmann::json({3, 1}));
  std::vector<double> f;
  for (const char* seed : {"seed_3", "seed_1"}) {
    std::ifstream s(dir / "e" / seed / "summary.json");
    const nlohmann::json summary = nlohmann::json::parse(s);
    if (summary["critical_failure"].is_object()) f.push_back(summary["critical_failure"]["shear_displacement_mm"].get<double>());
  }
  EXPECT_EQ(j["critical_failure_mm"]["count"].get<std::size_t>(), f.size());
  if (f.size() == 2) {
    EXPECT_NEAR(j["critical_failure_mm"]["mean"].get<double>(), 0.5 * (f[0] + f[1]), 1e-12);
    EXPECT_NEAR(j["critical_failure_mm"]["std"].get<double>(), std::abs(f[0] - f[1]) / std::sqrt(2.0), 1e-12);
  }
}

// A series' default folders follow the configuration's name, simulation.name, as a single run's
// do, not the file's: a copy of normal-load.toml saved as copy.toml still writes results/normal-load*.
TEST(Series, DefaultFoldersFollowTheConfigurationsName) {
  ScratchDir dir;
  fs::copy_file(std::string(SHEARBOX_SOURCE_DIR) + "/configs/normal-load.toml", dir / "copy.toml");
  const std::vector<std::string> reduced = {"--quiet", "--set", "shear_box.grain_count=200", "--set",
                                            "shear_box.width=0.02", "--set", "shear_box.height=0.04", "--set",
                                            "shear_box.shear_plane=0.008", "--set", "shear_box.consolidation=0.05",
                                            "--set", "shear_box.lid.loading_time=0.02", "--set",
                                            "shear_box.shear_distance=4e-5"};
  std::vector<std::string> sweep = {"sweep", "copy.toml", "--normal-stress", "1"};
  sweep.insert(sweep.end(), reduced.begin(), reduced.end());
  const ProgramResult s = run_program(sweep, dir.path());
  ASSERT_EQ(s.exit_code, 0) << s.output;
  EXPECT_TRUE(fs::exists(dir / "results/normal-load-sweep/sweep.json")) << s.output;
  EXPECT_FALSE(fs::exists(dir / "results/copy-sweep"));
  const auto doc = nlohmann::json::parse(read_text(dir / "results/normal-load-sweep/sweep.json"));
  EXPECT_EQ(doc["config"], "normal-load");
  std::vector<std::string> seeds = {"run", "copy.toml", "--seeds", "1"};
  seeds.insert(seeds.end(), reduced.begin(), reduced.end());
  const ProgramResult e = run_program(seeds, dir.path());
  ASSERT_EQ(e.exit_code, 0) << e.output;
  EXPECT_TRUE(fs::exists(dir / "results/normal-load/ensemble.json")) << e.output;
  // And --set simulation.name renames both.
  sweep.insert(sweep.end(), {"--set", "simulation.name=\"other\""});
  ASSERT_EQ(run_program(sweep, dir.path()).exit_code, 0);
  EXPECT_TRUE(fs::exists(dir / "results/other-sweep/sweep.json"));
}

}  // namespace
}  // namespace shearbox::test
