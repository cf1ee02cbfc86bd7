#pragma once
// Where a run writes: a new or empty folder, or a non-empty one only with --force, so that no
// run overwrites results by accident.
#include <filesystem>
#include <stdexcept>

namespace shearbox {

// Raised for problems the user can fix from the command line (exit code 2).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void prepare_output_dir(const std::filesystem::path& dir, bool force);

}  // namespace shearbox
