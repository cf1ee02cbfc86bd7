// Checkpoints of the shear-box run (docs/checkpoints.md): a reduced box stopped (the test hook
// --stop-after-steps) during consolidation, or during shear once the failure tracker holds its
// World copies, and resumed writes every file with the same bytes as a run never stopped; a
// corrupted checkpoint is refused (exit code 2).
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli/cli_support.hpp"
#include "cli/same_results.hpp"

namespace shearbox::test {
namespace {

namespace fs = std::filesystem;

// 300 grains, 0.2 s of consolidation (2000 steps, a row every 100), 0.5 mm of shear (5000 steps,
// a row every 100); a checkpoint every 1000 steps.
std::vector<std::string> box_args(const std::string& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> a{"run", std::string(SHEARBOX_SOURCE_DIR) + "/configs/paper.toml", "--out", out, "--quiet",
                             "--set", "shear_box.grain_count=300", "shear_box.width=0.02", "shear_box.shear_plane=0.008",
                             "shear_box.height=0.04", "shear_box.consolidation=0.2", "shear_box.shear_distance=5e-4",
                             "shear_box.record.checkpoint_every=1000"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

void stop_resume_and_compare(std::uint64_t stop_at) {
  ScratchDir dir;
  ASSERT_EQ(run_program(box_args("A"), dir.path()).exit_code, 0);
  ASSERT_FALSE(without_timing(dir / "A/summary.json")["critical_failure"].is_null());  // dense snapshots written
  const ProgramResult stopped = run_program(box_args("B", {"--stop-after-steps", std::to_string(stop_at)}), dir.path());
  EXPECT_EQ(stopped.exit_code, 143) << stopped.output;
  EXPECT_NE(stopped.output.find("shearbox resume B"), std::string::npos) << stopped.output;
  EXPECT_TRUE(fs::exists(dir / "B/checkpoint.bin"));
  EXPECT_FALSE(fs::exists(dir / "B/summary.json"));
  expect_resume_matches(dir.path());
}

TEST(ShearBoxCheckpoint, StoppedInConsolidationAndResumedIsBitIdentical) {
  stop_resume_and_compare(1250);  // the checkpoint at the row of step 1300, before the initial snapshot
}

TEST(ShearBoxCheckpoint, StoppedInShearAndResumedIsBitIdentical) {
  // Shear begins at step 2000; the critical failure is near 0.28 mm (step 4800): at step 5600 the
  // failure tracker holds its recent states and the dense ones around the peak (they reach 0.1 mm
  // past f, so f must lie before 0.26 mm of the 0.36 mm sheared by then for the test to cover them).
  ScratchDir dir;
  ASSERT_EQ(run_program(box_args("A"), dir.path()).exit_code, 0);
  EXPECT_LE(without_timing(dir / "A/summary.json")["critical_failure"]["shear_displacement_mm"].get<double>(), 0.26);
  stop_resume_and_compare(5550);
}

// Under a lid (configs/normal-load.toml reduced: 0.1 s of consolidation, 10 102 steps; 0.05 s of
// loading, 5 051; 0.1 mm of shear, 6 734): the lid's servo, the loading stage and the scaled
// stiffnesses come back from the checkpoint too.
std::vector<std::string> lid_args(const std::string& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> a{"run", std::string(SHEARBOX_SOURCE_DIR) + "/configs/normal-load.toml", "--out", out,
                             "--quiet", "--set", "shear_box.grain_count=300", "shear_box.width=0.02",
                             "shear_box.shear_plane=0.008", "shear_box.height=0.04", "shear_box.consolidation=0.1",
                             "shear_box.lid.loading_time=0.05", "shear_box.shear_distance=1e-4",
                             "shear_box.record.checkpoint_every=1000"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

TEST(ShearBoxCheckpoint, UnderALidStoppedInLoadingAndInShearAndResumedIsBitIdentical) {
  for (std::uint64_t stop_at : {12500u, 19000u}) {
    SCOPED_TRACE(testing::Message() << "stopped after step " << stop_at);
    ScratchDir dir;
    ASSERT_EQ(run_program(lid_args("A"), dir.path()).exit_code, 0);
    ASSERT_FALSE(without_timing(dir / "A/summary.json")["lid"].is_null());
    const ProgramResult stopped = run_program(lid_args("B", {"--stop-after-steps", std::to_string(stop_at)}), dir.path());
    ASSERT_EQ(stopped.exit_code, 143) << stopped.output;
    expect_resume_matches(dir.path());
  }
}

// The checkpoint holds a checksum of config.toml: a resume of an edited configuration is refused
// and touches nothing.
TEST(ShearBoxCheckpoint, AChangedConfigurationIsRefused) {
  ScratchDir dir;
  ASSERT_EQ(run_program(box_args("B", {"--stop-after-steps", "3000"}), dir.path()).exit_code, 143);
  const std::string series_before = read_text(dir / "B/timeseries.csv");
  write_text(dir / "B/config.toml", read_text(dir / "B/config.toml") + "# edited\n");
  const ProgramResult r = run_program({"resume", "B", "--quiet"}, dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("config.toml is not the configuration the checkpoint was taken with"), std::string::npos)
      << r.output;
  EXPECT_EQ(read_text(dir / "B/timeseries.csv"), series_before);
  EXPECT_FALSE(fs::exists(dir / "B/summary.json"));
}

TEST(ShearBoxCheckpoint, CorruptedIsRefused) {
  ScratchDir dir;
  ASSERT_EQ(run_program(box_args("B", {"--stop-after-steps", "3000"}), dir.path()).exit_code, 143);
  const fs::path ckpt = dir / "B/checkpoint.bin";
  const std::string series_before = read_text(dir / "B/timeseries.csv");
  std::string flipped = read_text(ckpt);
  flipped[flipped.size() / 3] = char(flipped[flipped.size() / 3] ^ 0x04);
  write_text(ckpt, flipped);
  const ProgramResult r = run_program({"resume", "B", "--quiet"}, dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("checkpoint.bin"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("corrupted"), std::string::npos) << r.output;
  EXPECT_EQ(read_text(dir / "B/timeseries.csv"), series_before);  // nothing touched
  EXPECT_FALSE(fs::exists(dir / "B/summary.json"));
}

}  // namespace
}  // namespace shearbox::test
