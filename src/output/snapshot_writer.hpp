#pragma once
// Snapshot files of docs/outputs.md ("Snapshot files"): grains, contacts and the free surface as
// CSV, grains and contacts as VTK XML PolyData for ParaView. Each file is written atomically, so a
// snapshot file that exists is complete.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "engine/world.hpp"
#include "output/snapshot_state.hpp"

namespace shearbox {

// Names of snapshot `index` in `folder`: grains_0007.csv and so on (4 digits, zero padded;
// more digits past 9999 rather than a clash).
struct SnapshotPaths {
  std::filesystem::path folder;
  int index = 0;

  std::string name(std::string_view kind, std::string_view extension) const;
  std::filesystem::path grains_csv() const { return folder / name("grains", "csv"); }
  std::filesystem::path contacts_csv() const { return folder / name("contacts", "csv"); }
  std::filesystem::path surface_csv() const { return folder / name("surface", "csv"); }
  std::filesystem::path grains_vtp() const { return folder / name("grains", "vtp"); }
  std::filesystem::path contacts_vtp() const { return folder / name("contacts", "vtp"); }
};

// Grains in id order, whatever order the engine keeps them in; `layer` is grains.tag.
// grains_csv_columns() is its header (a guard's diagnostic writes the same file by hand when a
// value is not finite).
const std::vector<std::string>& grains_csv_columns();
void write_grains_csv(const World& world, const std::filesystem::path& path);
// Active grain-grain contacts (kind "grain"), then active wall contacts (kind "wall", j the wall
// index); i and j are grain ids, the force is the one on grain i.
void write_contacts_csv(const World& world, const std::filesystem::path& path);
void write_surface_csv(const SurfaceProfile& surface, const std::filesystem::path& path);
// One vertex per grain at its centre (z = 0), in id order.
void write_grains_vtp(const World& world, const std::filesystem::path& path);
// One line per active grain-grain contact, between the two centres.
void write_contacts_vtp(const World& world, const std::filesystem::path& path);

// All five files of one snapshot.
void write_snapshot(const World& world, const SurfaceProfile& surface, const SnapshotPaths& paths);

// The same in parts, so that a state can be kept and written later (output/snapshot_state.hpp),
// and the formatting, most of a snapshot's time, shared by two threads while the writing stays on
// one: format_snapshot() builds the files' text from a captured state (throwing, as the writers
// above, on a value that cannot be written), write_snapshot_text() writes them. A SnapshotText
// kept from one snapshot to the next reuses its strings' memory.
struct SnapshotText {
  std::string grains_csv, contacts_csv, surface_csv, grains_vtp, contacts_vtp;
};
// Which files one call formats or writes: all, or one of two shares of about the same cost (the
// CSVs; the VTP files).
enum class SnapshotShare { all, first, second };
void format_snapshot(const SnapshotState& state, const SnapshotPaths& paths, SnapshotShare share, SnapshotText& text);
void write_snapshot_text(const SnapshotText& text, const SnapshotPaths& paths, SnapshotShare share = SnapshotShare::all);

}  // namespace shearbox
