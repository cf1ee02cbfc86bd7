#include "output/atomic_file.hpp"

#include <sys/resource.h>

#include <csignal>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace shearbox {
namespace {

using test::read_text;
using test::ScratchDir;

std::size_t files_in(const std::filesystem::path& folder) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(folder)) ++n;
  return n;
}

// Both durabilities promise the same to a reader: the old content or the new, never a part.
class AtomicFileAs : public ::testing::TestWithParam<Durability> {};

TEST_P(AtomicFileAs, WritesAndReplaces) {
  ScratchDir dir;
  const auto target = dir / "a.txt";
  write_file_atomically(target, "first\n", GetParam());
  EXPECT_EQ(read_text(target), "first\n");
  write_file_atomically(target, "second, longer\n", GetParam());
  EXPECT_EQ(read_text(target), "second, longer\n");
  EXPECT_EQ(files_in(dir.path()), 1u) << "the temporary file must be gone";
}

TEST(AtomicFile, ErrorNamesPathAndOsError) {
  ScratchDir dir;
  test::write_text(dir / "plain", "a regular file\n");
  const auto target = dir / "plain" / "target.txt";  // parent is a file: fails even as root
  try {
    write_file_atomically(target, "x");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(target.string()), std::string::npos) << what;
    EXPECT_NE(what.find("Not a directory"), std::string::npos) << what;
  }
  EXPECT_EQ(read_text(dir / "plain"), "a regular file\n");
}

// A write that fails half way (the file-size limit applies to root too) must leave the old
// content in place and no temporary behind.
TEST_P(AtomicFileAs, FailedWriteLeavesOldFileIntact) {
  ScratchDir dir;
  const auto target = dir / "keep.csv";
  write_file_atomically(target, "old content\n", GetParam());

  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  auto* old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string error;
  try {
    write_file_atomically(target, std::string(100000, 'x'), GetParam());
  } catch (const std::runtime_error& e) {
    error = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, old_handler);

  EXPECT_NE(error.find(target.string()), std::string::npos) << "no error, or no path in: " << error;
  EXPECT_EQ(read_text(target), "old content\n");
  EXPECT_EQ(files_in(dir.path()), 1u) << "the temporary file must be removed";
}

std::string durability_name(const ::testing::TestParamInfo<Durability>& row) {
  return row.param == Durability::durable ? "durable" : "whole";
}
INSTANTIATE_TEST_SUITE_P(Durabilities, AtomicFileAs, ::testing::Values(Durability::durable, Durability::whole),
                         durability_name);

TEST(SyncFileSystem, SyncsAFolderAndNamesOneItCannotOpen) {
  ScratchDir dir;
  write_file_atomically(dir / "a.csv", "x\n", Durability::whole);
  EXPECT_NO_THROW(sync_file_system(dir.path()));
  const auto missing = dir / "no such folder";
  try {
    sync_file_system(missing);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(missing.string()), std::string::npos) << what;
    EXPECT_NE(what.find("No such file"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace shearbox
