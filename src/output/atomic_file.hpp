#pragma once
// Whole-file writes that a reader (the report, ParaView, a resumed run) never sees half done.
#include <filesystem>
#include <string_view>

namespace shearbox {

// How long a write is made to last once write_file_atomically() returns:
// - durable: the file and its folder are fsynced, so it survives a power cut (checkpoints, the
//   run's summary and configuration: what a resumed or a finished run relies on);
// - whole: renamed into place only. A reader never sees a part of it and a killed process loses
//   nothing, but a power cut before the kernel has written it back may. For the bulk outputs
//   (snapshots and their collections: hundreds of files a run, each fsync a wait for the disk);
//   sync_file_system() makes them durable before a checkpoint counts them.
enum class Durability { durable, whole };

// Writes `content` to a temporary file in the target's folder and renames it over `path`: the
// target holds either its old content or the new content, never a part. Throws
// std::runtime_error naming the path and the OS error; the old file is then left as it was.
void write_file_atomically(const std::filesystem::path& path, std::string_view content,
                           Durability durability = Durability::durable);

// Makes every file written so far on the file system that holds `folder` durable (syncfs), in
// one wait for the disk. Throws std::runtime_error naming the folder and the OS error.
void sync_file_system(const std::filesystem::path& folder);

}  // namespace shearbox
