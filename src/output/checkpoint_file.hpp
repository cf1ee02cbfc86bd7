#pragma once
// Checkpoint files (docs/checkpoints.md): an 8-byte magic "SHBXCKPT", a format version (u32), the
// payload's length (u64) and its FNV-1a 64-bit checksum (u64), then the payload. Written with
// write_file_atomically after the last good checkpoint is kept as checkpoint.prev.bin, so that a
// failed or torn write never loses the last good state.
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace shearbox {

// 2: contact sets as structure of arrays, pairs in colour order; 3: the regions' split is kept;
// 4: the neighbour skin and the step its list was built at; 5: the dashpot forces the implicit
// scheme's extrapolated warm start keeps; 7: the shear box's failure tracker keeps its states as
// snapshots' records (output/snapshot_state.hpp), not copies of the World; 8: the shear box keeps
// each row's fast-grain speed beside its centroid (the failure's burst, summary.json)
inline constexpr std::uint32_t kCheckpointVersion = 8;

// A checkpoint that cannot be used: missing, truncated, corrupted, of another version or
// of another run. The program turns it into exit code 2 (nothing was run).
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::uint64_t fnv1a64(std::string_view data);

std::filesystem::path checkpoint_path(const std::filesystem::path& dir);       // DIR/checkpoint.bin
std::filesystem::path previous_checkpoint_path(const std::filesystem::path& dir);  // DIR/checkpoint.prev.bin

// Writes DIR/checkpoint.bin; a valid existing one becomes checkpoint.prev.bin first (an invalid
// one is replaced and the older checkpoint.prev.bin kept).
void write_checkpoint(const std::filesystem::path& dir, std::string_view payload);

// The payload of `file`; throws CheckpointError naming the file and what is wrong with it.
std::string read_checkpoint(const std::filesystem::path& file);

}  // namespace shearbox
