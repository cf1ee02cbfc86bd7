#pragma once
// JSON outputs (summary.json): pretty-printed, written atomically, and never with a NaN, which
// nlohmann_json would otherwise write as a silent null.
#include <filesystem>

#include <nlohmann/json.hpp>

namespace shearbox {

// 2-space indent, trailing newline. Throws std::runtime_error naming the file and the key path
// (e.g. "critical_failure.drop_N_per_m" or "walls[2].x") of the first non-finite number.
void write_json_atomically(const std::filesystem::path& path, const nlohmann::json& value);

}  // namespace shearbox
