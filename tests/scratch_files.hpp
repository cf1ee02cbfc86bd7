#pragma once
// The tests' own files: a fresh folder per use, removed afterwards, and whole files as text.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <utility>

#include <fmt/format.h>
#include <gtest/gtest.h>

namespace shearbox::test {

// A fresh folder in the temporary directory, named after the running test and this process (ctest
// runs a program's tests side by side), and removed with everything in it when it goes, so that
// tests never see each other's files and a run of the suite leaves nothing behind. Set
// SHEARBOX_KEEP_TEST_FILES=1 to keep the folders for a look after a failure.
class ScratchDir {
 public:
  explicit ScratchDir(std::string_view label = "") {
    static std::atomic<int> counter{0};
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = fmt::format("shearbox_{}_{}{}{}_{}_{}", info ? info->test_suite_name() : "",
                                   info ? info->name() : "", label.empty() ? "" : "_", label, ::getpid(), counter++);
    std::replace(name.begin(), name.end(), '/', '_');  // a parameterised test's names have slashes
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    const char* keep = std::getenv("SHEARBOX_KEEP_TEST_FILES");
    if (path_.empty() || (keep && std::string_view(keep) == "1")) return;
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(ScratchDir&& other) noexcept : path_(std::exchange(other.path_, {})) {}
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  ScratchDir& operator=(ScratchDir&&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

}  // namespace shearbox::test
