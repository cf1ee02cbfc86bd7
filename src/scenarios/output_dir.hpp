#pragma once
// Where a run writes: a new or empty folder, or a non-empty one only with --force, so that no
// run overwrites results by accident.
#include <filesystem>

#include "scenarios/usage_error.hpp"

namespace shearbox {

// Makes `dir` an empty folder. A non-empty one is emptied only with `force`, and only when all it
// holds is what shearbox writes (a run's, series' or report's files); a folder that cannot be
// made is a UsageError naming it.
void prepare_output_dir(const std::filesystem::path& dir, bool force);

}  // namespace shearbox
