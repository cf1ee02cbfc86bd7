#include "scenarios/checkpoint.hpp"

#include <fstream>
#include <iterator>

#include <fmt/format.h>

#include "scenarios/load.hpp"
#include "scenarios/shear_box/shear_box.hpp"
#include "scenarios/shear_box/shear_box_run.hpp"

namespace shearbox {
void put_header(ByteWriter& out, const CheckpointHeader& h) {
  out.put(h.kind);
  out.put(h.config_hash);
  out.put(h.name);
  out.put(h.source);
}

CheckpointHeader get_header(ByteReader& in) {
  CheckpointHeader h;
  h.kind = in.get_string();
  h.config_hash = in.get<std::uint64_t>();
  h.name = in.get_string();
  h.source = in.get_string();
  return h;
}

std::uint64_t config_hash(const std::filesystem::path& dir) {
  std::ifstream in(dir / "config.toml", std::ios::binary);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return fnv1a64(text);
}

void put_file_lengths(ByteWriter& out, const std::filesystem::path& dir, const std::vector<std::string>& files) {
  out.put(std::uint64_t(files.size()));
  for (const std::string& f : files) {
    out.put(f);
    const std::filesystem::path p = dir / f;
    out.put(std::uint64_t(std::filesystem::exists(p) ? std::filesystem::file_size(p) : 0));
  }
}

void restore_file_lengths(ByteReader& in, const std::filesystem::path& dir) {
  const auto n = std::size_t(in.get<std::uint64_t>());
  for (std::size_t k = 0; k < n; ++k) {
    const std::string f = in.get_string();
    const auto length = in.get<std::uint64_t>();
    const std::filesystem::path p = dir / f;
    const std::uint64_t now = std::filesystem::exists(p) ? std::filesystem::file_size(p) : 0;
    if (now < length)
      throw CheckpointError(fmt::format("{}: holds {} bytes, fewer than the {} it had at the checkpoint: the results "
                                        "folder was changed since, it cannot be resumed",
                                        p.string(), now, length));
    if (now > length) std::filesystem::resize_file(p, length);
  }
}

RunResult resume_run(const std::filesystem::path& dir, bool previous, bool quiet) {
  const std::filesystem::path file = previous ? previous_checkpoint_path(dir) : checkpoint_path(dir);
  // A run writes summary.json as it ends: its checkpoints (every checkpoint_every steps) are then
  // of a finished run, and resuming one would only compute its tail again over the results.
  if (std::filesystem::exists(dir / "summary.json"))
    throw CheckpointError(fmt::format("{}: refused: the run in {} is complete ({} is written as a run ends); "
                                      "there is nothing to resume",
                                      file.string(), dir.string(), (dir / "summary.json").string()));
  const std::string payload = read_checkpoint(file);
  ByteReader in(payload);
  CheckpointHeader h;
  try {
    h = get_header(in);
  } catch (const std::runtime_error& e) {
    throw CheckpointError(fmt::format("{}: refused: {}", file.string(), e.what()));
  }
  if (h.config_hash != config_hash(dir))
    throw CheckpointError(fmt::format("{}: refused: {} is not the configuration the checkpoint was taken with",
                                      file.string(), (dir / "config.toml").string()));
  RunOptions options;
  options.out = dir;
  options.quiet = quiet;
  const std::filesystem::path config = dir / "config.toml";
  try {
    if (h.kind == "scene") {
      Scene scene = load_scene(config, {});
      scene.name = h.name;
      scene.source = h.source;
      return run_scene(scene, options, &in);
    }
    if (h.kind == "shear_box") {
      ShearBoxScene box = load_shear_box(config, {});
      box.scene.name = h.name;
      box.scene.source = h.source;
      return run_shear_box(box, options, &in);
    }
  } catch (const CheckpointError&) {
    throw;
  } catch (const std::out_of_range& e) {
    throw CheckpointError(fmt::format("{}: refused: {}", file.string(), e.what()));
  }
  throw CheckpointError(fmt::format("{}: refused: unknown kind of run \"{}\"", file.string(), h.kind));
}

}  // namespace shearbox
