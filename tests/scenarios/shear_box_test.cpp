// The shear-box experiment on a reduced box (300 grains, 20 mm wide, 0.5 s of consolidation,
// 1 mm of shear): the box holds its grains, carries their weight, shears them, and its outputs
// agree with each other; at a converged step its momentum balance and energy budgets close.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "csv_table.hpp"
#include "run_support.hpp"

namespace shearbox::test {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> reduced_box(double dt) {
  return {"shear_box.grain_count=300", "shear_box.width=0.02", "shear_box.shear_plane=0.008",
          "shear_box.height=0.04", "shear_box.consolidation=0.5", "shear_box.shear_distance=1e-3",
          fmt::format("simulation.time_step={}", dt),
          // one row per step during shear, so that a snapshot's instant equals its row
          fmt::format("shear_box.record.displacement_interval={}", 1e-3 * dt),
          "shear_box.record.snapshots_at=[0.0, 5e-4, 1e-3]", "shear_box.record.snapshot_every=2.5e-4"};
}

ScratchDir run(const std::string& name, double dt) { return run_config("paper.toml", reduced_box(dt), name); }

nlohmann::json summary(const ScratchDir& dir) { return read_summary(dir.path()); }

class ReducedShearBox : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { dir_ = new ScratchDir(run("paper_step", 1e-4)); }
  static void TearDownTestSuite() { delete dir_; }
  static ScratchDir* dir_;
};
ScratchDir* ReducedShearBox::dir_ = nullptr;

TEST_F(ReducedShearBox, NoGrainLeavesTheBox) {
  const CsvTable index((*dir_ / "snapshots/index.csv").string());
  const double r = 0.5e-3, W = 0.02;
  for (const std::string& i : index.text.at("index")) {
    const CsvTable grains(fmt::format("{}/snapshots/grains_{:04d}.csv", dir_->path().string(), std::stoi(i)));
    for (std::size_t k = 0; k < grains.rows; ++k) {
      const double x = std::stod(grains.text.at("x_m")[k]), y = std::stod(grains.text.at("y_m")[k]);
      // Inside the union of the boxes (the lower one moves at most 1 mm) and above the floor.
      ASSERT_GT(x, -r) << "snapshot " << i;
      ASSERT_LT(x, W + 1e-3 + r) << "snapshot " << i;
      ASSERT_GT(y, 0.0) << "snapshot " << i;
      ASSERT_LT(y, 0.04) << "snapshot " << i;
    }
    EXPECT_EQ(grains.rows, 300u);
  }
}

TEST_F(ReducedShearBox, WallsCarryTheBedsWeightAfterConsolidation) {
  const CsvTable t((*dir_ / "timeseries.csv").string());
  const auto time = t.numbers("time_s");
  double sum = 0.0;
  int rows = 0;
  for (std::size_t k = 0; k < t.rows; ++k) {
    if (t.text.at("stage")[k] != "consolidation" || time[k] <= 0.45) continue;  // the last 0.05 s
    for (const std::string& c : t.header)
      if (c.rfind("wall_", 0) == 0 && c.find("_fy_N_per_m") != std::string::npos) sum += std::stod(t.text.at(c)[k]);
    ++rows;
  }
  ASSERT_GT(rows, 3);
  const double weight = 300 * 1607.0 * std::numbers::pi * 0.25e-6 * 9.81;  // N/m
  EXPECT_NEAR(-sum / rows, weight, 0.01 * weight);
}

TEST_F(ReducedShearBox, SettledPackingFractionIsThatOfARandomDiskPacking) {
  const CsvTable t((*dir_ / "timeseries.csv").string());
  for (const char* column : {"porosity_lower", "porosity_upper"}) {
    // The first shear row: the bed as consolidation left it.
    std::size_t k = 0;
    while (t.text.at("stage")[k] != "shear") ++k;
    const double phi = 1.0 - std::stod(t.text.at(column)[k]);
    EXPECT_GT(phi, 0.78) << column;
    EXPECT_LT(phi, 0.87) << column;
  }
}

TEST_F(ReducedShearBox, ShearingLoadsTheRightWall) {
  const CsvTable t((*dir_ / "timeseries.csv").string());
  const auto time = t.numbers("time_s"), force = t.numbers("shear_force_N_per_m"), d = t.numbers("shear_displacement_mm");
  double rest = 0, sheared = 0;
  int n_rest = 0, n_sheared = 0;
  for (std::size_t k = 0; k < t.rows; ++k) {
    const bool consolidating = t.text.at("stage")[k] == "consolidation";
    if (consolidating && time[k] > 0.4) rest += force[k], ++n_rest;
    if (!consolidating && d[k] >= 0.5 && d[k] <= 1.0) sheared += force[k], ++n_sheared;
  }
  ASSERT_GT(n_rest, 0);
  ASSERT_GT(n_sheared, 0);
  EXPECT_GE(sheared / n_sheared, 2.0 * rest / n_rest);
}

TEST_F(ReducedShearBox, SnapshotContactsSumToTheTimeSeries) {
  const CsvTable index((*dir_ / "snapshots/index.csv").string());
  const CsvTable t((*dir_ / "timeseries.csv").string());
  const auto times = t.numbers("time_s"), upper = t.numbers("contact_force_sum_upper_N_per_m"),
             lower = t.numbers("contact_force_sum_lower_N_per_m");
  int checked = 0;
  for (std::size_t s = 0; s < index.rows; ++s) {
    if (index.text.at("label")[s] == "initial") continue;
    const double time = std::stod(index.text.at("time_s")[s]);
    std::size_t k = 0;
    while (k < t.rows && std::abs(times[k] - time) > 1e-9) ++k;
    if (k == t.rows || t.text.at("stage")[k] != "shear") continue;
    const CsvTable contacts(fmt::format("{}/snapshots/contacts_{:04d}.csv", dir_->path().string(), std::stoi(index.text.at("index")[s])));
    double up = 0, down = 0;
    for (std::size_t c = 0; c < contacts.rows; ++c) {
      if (contacts.text.at("kind")[c] != "grain") continue;
      const double f = std::hypot(std::stod(contacts.text.at("fn_N_per_m")[c]), std::stod(contacts.text.at("ft_N_per_m")[c]));
      (std::stod(contacts.text.at("y_m")[c]) > 0.008 ? up : down) += f;
    }
    EXPECT_NEAR(up, upper[k], 1e-9 * upper[k]) << "snapshot " << s;
    EXPECT_NEAR(down, lower[k], 1e-9 * lower[k]) << "snapshot " << s;
    ++checked;
  }
  EXPECT_GE(checked, 4);
}

// Every snapshot instant is in the collections once, in time order (ParaView keeps one dataset a
// timestep); a snapshot at an instant already listed (a failure snapshot that is also a regular
// one) shows the same state.
TEST_F(ReducedShearBox, ParaViewCollectionNamesEverySnapshotInstantInOrder) {
  const CsvTable index((*dir_ / "snapshots/index.csv").string());
  const auto times = index.numbers("time_s");
  std::set<double> instants(times.begin(), times.end());
  for (const char* kind : {"grains", "contacts"}) {
    std::ifstream in(*dir_ / (std::string(kind) + ".pvd"));
    const std::string pvd((std::istreambuf_iterator<char>(in)), {});
    std::size_t vtp = 0;
    for (const auto& e : fs::directory_iterator(*dir_ / "snapshots"))
      if (e.path().extension() == ".vtp" && e.path().filename().string().rfind(kind, 0) == 0) ++vtp;
    EXPECT_EQ(vtp, index.rows) << kind;
    std::vector<double> listed;
    for (std::size_t at = 0; (at = pvd.find("timestep=\"", at)) != std::string::npos; ++at) {
      const std::size_t from = at + 10;
      listed.push_back(std::stod(pvd.substr(from, pvd.find('"', from) - from)));
      const std::size_t file = pvd.find("file=\"", at) + 6;
      EXPECT_TRUE(fs::exists(*dir_ / pvd.substr(file, pvd.find('"', file) - file))) << kind;
    }
    EXPECT_TRUE(std::is_sorted(listed.begin(), listed.end())) << kind;
    EXPECT_EQ(std::set<double>(listed.begin(), listed.end()).size(), listed.size()) << kind;
    EXPECT_EQ(listed.size(), instants.size()) << kind;
  }
}

// The critical failure is the largest drop of the upper sum within 0.2 mm of shear, from the peak
// before it (DESIGN.md section 3): recomputed here by brute force over timeseries.csv.
TEST_F(ReducedShearBox, SummaryFindsACriticalFailure) {
  const nlohmann::json s = summary(*dir_);
  ASSERT_TRUE(s["critical_failure"].is_object());
  const nlohmann::json& c = s["critical_failure"];
  const double f = c["shear_displacement_mm"].get<double>(), trough = c["trough_shear_displacement_mm"].get<double>();
  const double drop = c["drop_N_per_m"].get<double>();
  const CsvTable t((*dir_ / "timeseries.csv").string());
  std::vector<double> d, upper;
  const auto all_d = t.numbers("shear_displacement_mm"), all_upper = t.numbers("contact_force_sum_upper_N_per_m");
  for (std::size_t k = 0; k < t.rows; ++k)
    if (t.text.at("stage")[k] == "shear") d.push_back(all_d[k]), upper.push_back(all_upper[k]);
  auto row_at = [&](double x) {
    return std::size_t(std::min_element(d.begin(), d.end(), [&](double a, double b) { return std::abs(a - x) < std::abs(b - x); }) - d.begin());
  };
  const std::size_t peak = row_at(f), low = row_at(trough);
  EXPECT_NEAR(d[peak], f, 1e-9);
  EXPECT_NEAR(d[low], trough, 1e-9);
  EXPECT_GT(d[low], d[peak]);
  EXPECT_LE(d[low] - d[peak], 0.2 + 1e-9);
  EXPECT_DOUBLE_EQ(drop, upper[peak] - upper[low]);
  EXPECT_DOUBLE_EQ(c["drop_fraction"].get<double>(), drop / upper[peak]);
  EXPECT_GT(drop, 0.0);
  // No larger drop within a window a hair shorter than 0.2 mm (the rows are 1e-4 mm apart, so
  // the window's edge falls on a row, where rounding decides).
  double largest = 0.0;
  for (std::size_t i = 0; i < d.size(); ++i)
    for (std::size_t k = i + 1; k < d.size() && d[k] - d[i] <= 0.2 - 1e-6; ++k) largest = std::max(largest, upper[i] - upper[k]);
  EXPECT_LE(largest, drop);
  if (d[low] - d[peak] <= 0.2 - 1e-6) {
    EXPECT_EQ(largest, drop);
  }
  EXPECT_GT(s["particle_steps_per_second"].get<double>(), 0.0);
  // The rebuilds and the recording are timed within the run, apart: some time each, and less
  // than the whole run's together.
  EXPECT_GT(s["neighbor_rebuild_wall_time_s"].get<double>(), 0.0);
  EXPECT_GT(s["recording_wall_time_s"].get<double>(), 0.0);
  EXPECT_LT(s["neighbor_rebuild_wall_time_s"].get<double>() + s["recording_wall_time_s"].get<double>(),
            s["wall_time_s"].get<double>());
}

// Where the failure starts is the first row after its peak; its burst is the row of the drop
// (f, trough] whose upper-box grains went fastest: both as timeseries.csv has them.
TEST_F(ReducedShearBox, FailuresStartAndBurstAreRowsOfItsDrop) {
  const nlohmann::json c = summary(*dir_)["critical_failure"];
  ASSERT_TRUE(c.is_object());
  const double f = c["shear_displacement_mm"].get<double>(), trough = c["trough_shear_displacement_mm"].get<double>();
  ASSERT_GT(trough, f);
  const CsvTable t((*dir_ / "timeseries.csv").string());
  const auto d = t.numbers("shear_displacement_mm"), p95 = t.numbers("fast_speed_p95_m_per_s"),
             x = t.numbers("fast_centroid_x_m"), y = t.numbers("fast_centroid_y_m");
  std::size_t start = t.rows, fastest = t.rows;
  for (std::size_t k = 0; k < t.rows; ++k) {
    if (t.text.at("stage")[k] != "shear" || d[k] <= f + 1e-12 || d[k] > trough + 1e-12) continue;
    if (start == t.rows) start = k;
    if (fastest == t.rows || p95[k] > p95[fastest]) fastest = k;
  }
  ASSERT_LT(start, t.rows);
  EXPECT_DOUBLE_EQ(c["x_m"].get<double>(), x[start]);
  EXPECT_DOUBLE_EQ(c["y_m"].get<double>(), y[start]);
  const nlohmann::json& b = c["burst"];
  ASSERT_TRUE(b.is_object());
  EXPECT_NEAR(b["shear_displacement_mm"].get<double>(), d[fastest], 1e-9);
  EXPECT_DOUBLE_EQ(b["speed_p95_m_per_s"].get<double>(), p95[fastest]);
  EXPECT_DOUBLE_EQ(b["x_m"].get<double>(), x[fastest]);
  EXPECT_DOUBLE_EQ(b["y_m"].get<double>(), y[fastest]);
  const double near = 10 * 1e-3, width = 0.02;
  const std::string wall = x[fastest] < near ? "left" : x[fastest] > width - near ? "right" : "neither";
  EXPECT_EQ(b["near_wall"].get<std::string>(), wall);
}

TEST(ReducedShearBoxConverged, MomentumBalanceAndEnergyBudgetsClose) {
  const ScratchDir dir = run("converged", 2.5e-5);
  const nlohmann::json s = summary(dir);
  EXPECT_LT(s["momentum_balance"]["relative_error"].get<double>(), 0.01);
  EXPECT_LT(s["energy_budget"]["consolidation"]["relative_error"].get<double>(), 0.01);
  EXPECT_LT(s["energy_budget"]["shear"]["relative_error"].get<double>(), 0.01);
}

}  // namespace
}  // namespace shearbox::test
