#include "output/checkpoint_file.hpp"

#include <cstring>
#include <fstream>
#include <iterator>

#include <fmt/format.h>

#include "output/atomic_file.hpp"

namespace shearbox {
namespace {

constexpr char kMagic[8] = {'S', 'H', 'B', 'X', 'C', 'K', 'P', 'T'};
constexpr std::size_t kHeader = 8 + 4 + 8 + 8;

template <class T>
T read_at(const std::string& s, std::size_t at) {
  T v;
  std::memcpy(&v, s.data() + at, sizeof(T));
  return v;
}

template <class T>
void append(std::string& s, T v) {
  s.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

// Empty when `bytes` is a good checkpoint, else what is wrong.
std::string problem(const std::string& bytes, std::string_view& payload) {
  if (bytes.size() < kHeader)
    return fmt::format("truncated: {} bytes, fewer than the {}-byte header", bytes.size(), kHeader);
  if (std::memcmp(bytes.data(), kMagic, 8) != 0) return "not a shearbox checkpoint (its first bytes are not SHBXCKPT)";
  const auto version = read_at<std::uint32_t>(bytes, 8);
  if (version != kCheckpointVersion)
    return fmt::format("format version {}, but this program reads version {}", version, kCheckpointVersion);
  const auto size = read_at<std::uint64_t>(bytes, 12);
  if (size != bytes.size() - kHeader)
    return fmt::format("truncated or extended: the header announces {} bytes of state, the file holds {}", size,
                       bytes.size() - kHeader);
  payload = std::string_view(bytes).substr(kHeader);
  const auto sum = read_at<std::uint64_t>(bytes, 20);
  if (sum != fnv1a64(payload))
    return fmt::format("corrupted: the checksum of its {} bytes of state is {:016x}, the header says {:016x}", size,
                       fnv1a64(payload), sum);
  return {};
}

std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CheckpointError(fmt::format("{}: cannot be opened (no checkpoint there?)", file.string()));
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

std::uint64_t fnv1a64(std::string_view data) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : data) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

std::filesystem::path checkpoint_path(const std::filesystem::path& dir) { return dir / "checkpoint.bin"; }
std::filesystem::path previous_checkpoint_path(const std::filesystem::path& dir) { return dir / "checkpoint.prev.bin"; }

void write_checkpoint(const std::filesystem::path& dir, std::string_view payload) {
  // The rows and snapshots the checkpoint counts were written without an fsync each
  // (Durability::whole): they reach the disk first, so that a checkpoint that survives a power
  // cut never counts files that did not.
  sync_file_system(dir);
  const std::filesystem::path current = checkpoint_path(dir);
  if (std::filesystem::exists(current)) {
    const std::string bytes = slurp(current);
    std::string_view p;
    if (problem(bytes, p).empty()) std::filesystem::rename(current, previous_checkpoint_path(dir));
  }
  std::string out(kMagic, 8);
  append(out, kCheckpointVersion);
  append(out, std::uint64_t(payload.size()));
  append(out, fnv1a64(payload));
  out.append(payload);
  write_file_atomically(current, out);
}

std::string read_checkpoint(const std::filesystem::path& file) {
  const std::string bytes = slurp(file);
  std::string_view payload;
  const std::string what = problem(bytes, payload);
  if (!what.empty()) throw CheckpointError(fmt::format("{}: refused: {}", file.string(), what));
  return std::string(payload);
}

}  // namespace shearbox
