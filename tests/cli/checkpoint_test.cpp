// Checkpoints and restart (docs/checkpoints.md): a run stopped after a checkpoint (the test hook
// --stop-after-steps, or a real SIGTERM) and resumed writes the same bytes as a run that was never
// stopped; a truncated or corrupted checkpoint is refused (exit code 2) and the previous one kept.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "cli/cli_support.hpp"
#include "cli/same_results.hpp"

namespace shearbox::test {
namespace {

namespace fs = std::filesystem;

const std::string settling = std::string(SHEARBOX_SOURCE_DIR) + "/examples/settling-bed.toml";

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::vector<std::string> scene_args(const std::string& out) {
  return {"run", settling, "--out", out, "--quiet", "--set", "output.checkpoint_every=700"};
}

TEST(Checkpoint, SceneStoppedAndResumedIsBitIdentical) {
  ScratchDir dir;
  ASSERT_EQ(run_program(scene_args("A"), dir.path()).exit_code, 0);
  const ProgramResult stopped = run_program(with(scene_args("B"), {"--stop-after-steps", "1650"}), dir.path());
  EXPECT_EQ(stopped.exit_code, 143) << stopped.output;
  EXPECT_NE(stopped.output.find("shearbox resume B"), std::string::npos) << stopped.output;
  EXPECT_TRUE(fs::exists(dir / "B/checkpoint.bin"));
  EXPECT_TRUE(fs::exists(dir / "B/checkpoint.prev.bin"));
  EXPECT_FALSE(fs::exists(dir / "B/summary.json"));
  expect_resume_matches(dir.path());
}

// A real SIGTERM, and SIGINT: the run checkpoints at its next record and stops with 128 + the
// signal. The settling lasts 4 s here (40 000 steps, about a second), and the signal is sent at
// its first checkpoint (step 700): a run that ends with 0 has not heard the signal, a failure.
void signal_then_resume(int signal, int exit_code) {
  ScratchDir dir;
  const std::vector<std::string> longer{"--set", "stages.0.duration=4.0", "--threads", "1"};
  ASSERT_EQ(run_program(with(scene_args("A"), longer), dir.path()).exit_code, 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const fs::path out = dir / "B";
    ::execl(SHEARBOX_BINARY, SHEARBOX_BINARY, "run", settling.c_str(), "--out", out.c_str(), "--quiet", "--set",
            "output.checkpoint_every=700", "--set", "stages.0.duration=4.0", "--threads", "1", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto start = std::chrono::steady_clock::now();
  while (!fs::exists(dir / "B/checkpoint.bin") && std::chrono::steady_clock::now() - start < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  const bool checkpointed = fs::exists(dir / "B/checkpoint.bin");
  ::kill(child, signal);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(checkpointed) << "no checkpoint in 60 s";
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), exit_code);
  expect_resume_matches(dir.path());
}

TEST(Checkpoint, RealSigtermThenResume) { signal_then_resume(SIGTERM, 143); }
TEST(Checkpoint, RealSigintThenResume) { signal_then_resume(SIGINT, 130); }

TEST(Checkpoint, CorruptedOrTruncatedIsRefusedAndPreviousKept) {
  ScratchDir dir;
  ASSERT_EQ(run_program(scene_args("A"), dir.path()).exit_code, 0);
  ASSERT_EQ(run_program(with(scene_args("B"), {"--stop-after-steps", "2000"}), dir.path()).exit_code, 143);
  const fs::path ckpt = dir / "B/checkpoint.bin";
  const std::string good = read_text(ckpt);
  const std::string walls_before = read_text(dir / "B/walls.csv");

  std::string flipped = good;
  flipped[flipped.size() / 2] = char(flipped[flipped.size() / 2] ^ 0x10);
  write_text(ckpt, flipped);
  ProgramResult r = run_program({"resume", "B", "--quiet"}, dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("checkpoint.bin"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("corrupted"), std::string::npos) << r.output;

  write_text(ckpt, good.substr(0, good.size() - 100));
  r = run_program({"resume", "B", "--quiet"}, dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("truncated"), std::string::npos) << r.output;

  write_text(ckpt, "");
  r = run_program({"resume", "B", "--quiet"}, dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(read_text(dir / "B/walls.csv"), walls_before);  // nothing touched by a refused resume

  // The previous checkpoint is intact and continues the run to the same bytes.
  expect_resume_matches(dir.path(), {"--previous"});
}

// A finished run keeps its last checkpoints (checkpoint_every): resuming one would compute its
// tail again over the results. Refused, and nothing touched.
TEST(Checkpoint, FinishedRunIsNotResumed) {
  ScratchDir dir;
  ASSERT_EQ(run_program(scene_args("A"), dir.path()).exit_code, 0);
  ASSERT_TRUE(fs::exists(dir / "A/checkpoint.bin"));
  const std::string summary = read_text(dir / "A/summary.json"), walls = read_text(dir / "A/walls.csv");
  for (const std::vector<std::string>& args : {std::vector<std::string>{"resume", "A", "--quiet"},
                                               std::vector<std::string>{"resume", "A", "--previous", "--quiet"}}) {
    const ProgramResult r = run_program(args, dir.path());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("is complete"), std::string::npos) << r.output;
  }
  EXPECT_EQ(read_text(dir / "A/summary.json"), summary);
  EXPECT_EQ(read_text(dir / "A/walls.csv"), walls);
}

}  // namespace
}  // namespace shearbox::test
