#pragma once
// Checkpoints and restart of a run (docs/checkpoints.md). A run takes a checkpoint at a record
// boundary (the end of a time-series row, when the interval sums are empty) every
// `checkpoint_every` steps, and when SIGINT or SIGTERM has arrived, after which it stops with
// RunInterrupted (scenarios/stop_signals.hpp). `shearbox resume DIR` continues it from
// DIR/checkpoint.bin and DIR/config.toml; its outputs are bit-identical to an uninterrupted run's.
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "engine/byte_stream.hpp"
#include "output/checkpoint_file.hpp"
#include "scenarios/scene_run.hpp"

namespace shearbox {

// What a checkpoint starts with: which runner, of which configuration.
struct CheckpointHeader {
  std::string kind;            // "scene" or "shear_box"
  std::uint64_t config_hash = 0;  // FNV-1a of DIR/config.toml
  std::string name;            // the scene's name and source, as the run had them
  std::string source;
};
void put_header(ByteWriter& out, const CheckpointHeader& h);
CheckpointHeader get_header(ByteReader& in);
std::uint64_t config_hash(const std::filesystem::path& dir);

// Byte lengths of output files (relative to `dir`) now; on resume each is cut back to its length.
void put_file_lengths(ByteWriter& out, const std::filesystem::path& dir, const std::vector<std::string>& files);
void restore_file_lengths(ByteReader& in, const std::filesystem::path& dir);

// Runs `read` over a checkpoint's state; anything it cannot read becomes a CheckpointError that
// says the checkpoint does not fit DIR/config.toml.
template <class Read>
void read_checkpoint_state(const std::filesystem::path& dir, ByteReader& in, Read&& read) {
  try {
    read();
    if (!in.done()) throw std::runtime_error("it holds more than this program reads");
  } catch (const CheckpointError&) {
    throw;
  } catch (const std::exception& e) {
    throw CheckpointError(fmt::format("{}: refused: it does not fit {}: {}", checkpoint_path(dir).string(),
                                      (dir / "config.toml").string(), e.what()));
  }
}

// `shearbox resume DIR`: continues the run whose checkpoint is DIR/checkpoint.bin (or
// DIR/checkpoint.prev.bin with `previous`). Throws CheckpointError when it cannot be used.
RunResult resume_run(const std::filesystem::path& dir, bool previous, bool quiet);

}  // namespace shearbox
