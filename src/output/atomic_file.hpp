#pragma once
// Whole-file writes that a reader (the report, ParaView, a resumed run) never sees half done.
#include <filesystem>
#include <string_view>

namespace shearbox {

// Writes `content` to a temporary file in the target's folder, fsyncs it and renames it over
// `path`: the target holds either its old content or the new content, never a part. Throws
// std::runtime_error naming the path and the OS error; the old file is then left as it was.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace shearbox
