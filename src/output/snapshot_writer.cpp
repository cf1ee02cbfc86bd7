#include "output/snapshot_writer.hpp"

#include <cmath>
#include <cstdint>
#include <iterator>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "output/atomic_file.hpp"
#include "output/csv_writer.hpp"
#include "output/number_text.hpp"

namespace shearbox {
namespace {

// A CSV built in memory, so that the file appears whole through write_file_atomically. It is
// built into the caller's string, whose capacity a series of snapshots reuses (a fresh megabyte a
// file is a page fault every 4 KB on these VMs).
class CsvText {
 public:
  CsvText(std::string& text, const std::filesystem::path& path, std::vector<std::string> columns)
      : text_(text), file_(path.string()), columns_(std::move(columns)) {
    text_.clear();
    text_ += format_csv_header(columns_, file_);
  }
  void row(std::initializer_list<CsvValue> values) {
    append_csv_row(text_, std::span<const CsvValue>(values.begin(), values.size()), columns_, file_);
  }

 private:
  std::string& text_;
  std::string file_;
  std::vector<std::string> columns_;
};

// ASCII VTK XML, built into the caller's string as CsvText is. A non-finite value would load in
// ParaView as a silent hole, so it is refused. The arrays' values come from functions of their
// index rather than from vectors filled first: the captured state is not copied again.
class VtpText {
 public:
  VtpText(std::string& text, const std::filesystem::path& path) : text_(text), file_(path.string()) { text_.clear(); }

  void open(std::size_t points, std::size_t verts, std::size_t lines) {
    fmt::format_to(out(),
                   "<?xml version=\"1.0\"?>\n"
                   "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                   "  <PolyData>\n"
                   "    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"{}\" "
                   "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
                   points, verts, lines);
  }
  void close() { text_ += "    </Piece>\n  </PolyData>\n</VTKFile>\n"; }
  void section(std::string_view tag) { fmt::format_to(out(), "      <{}>\n", tag); }
  void end_section(std::string_view tag) { fmt::format_to(out(), "      </{}>\n", tag); }

  // `items` tuples of `components` values; value(k) is the k-th value, k < items * components.
  template <class Value>
  void doubles(std::string_view name, int components, std::size_t items, Value&& value) {
    begin_array("Float64", name, components);
    const std::size_t count = items * std::size_t(components);
    for (std::size_t k = 0; k < count; ++k) {
      const double v = value(k);
      if (!std::isfinite(v))
        throw std::runtime_error(fmt::format("{}: array '{}': value {} at {} is not finite", file_, name, v,
                                             k / std::size_t(components)));
      if (k) text_ += ' ';
      append_number(text_, v);  // the shortest exact digits, as the CSVs
    }
    end_array();
  }
  template <class Value>
  void integers(std::string_view name, std::size_t count, Value&& value) {
    begin_array("Int64", name, 1);
    for (std::size_t k = 0; k < count; ++k) {
      if (k) text_ += ' ';
      append_number(text_, std::int64_t(value(k)));
    }
    end_array();
  }

 private:
  std::back_insert_iterator<std::string> out() { return std::back_inserter(text_); }
  void begin_array(std::string_view type, std::string_view name, int components) {
    fmt::format_to(out(), "        <DataArray type=\"{}\"", type);
    if (!name.empty()) fmt::format_to(out(), " Name=\"{}\"", name);
    fmt::format_to(out(), " NumberOfComponents=\"{}\" format=\"ascii\">\n          ", components);
  }
  void end_array() { text_ += "\n        </DataArray>\n"; }

  std::string& text_;
  std::string file_;
};

}  // namespace

const std::vector<std::string>& grains_csv_columns() {
  static const std::vector<std::string> columns{"id", "x_m", "y_m", "vx_m_per_s", "vy_m_per_s", "spin_rad_per_s",
                                                "radius_m", "layer"};
  return columns;
}

namespace {

void format_grains_csv(const SnapshotState& state, const std::filesystem::path& path, std::string& text) {
  CsvText csv(text, path, grains_csv_columns());
  for (const SnapshotState::Grain& g : state.grains) csv.row({g.id, g.x, g.y, g.vx, g.vy, g.spin, g.radius, g.layer});
}

void format_contacts_csv(const SnapshotState& state, const std::filesystem::path& path, std::string& text) {
  CsvText csv(text, path, {"kind", "i", "j", "x_m", "y_m", "nx", "ny", "fn_N_per_m", "ft_N_per_m",
                           "fx_N_per_m", "fy_N_per_m"});
  for (const auto& [contacts, kind] : {std::pair{&state.pairs, "grain"}, std::pair{&state.walls, "wall"}})
    for (const SnapshotState::Contact& c : *contacts)
      csv.row({std::string(kind), c.i, c.j, c.x, c.y, c.nx, c.ny, c.fn, c.ft, c.fx, c.fy});
}

void format_surface_csv(const SurfaceProfile& surface, const std::filesystem::path& path, std::string& text) {
  CsvText csv(text, path, {"x_m", "surface_y_m"});
  for (const auto& [x, y] : surface) csv.row({x, y});
}

// Three components a point or vector, z = 0.
double xyz(std::size_t k, double x, double y) { return k % 3 == 0 ? x : k % 3 == 1 ? y : 0.0; }

void format_grains_vtp(const SnapshotState& state, const std::filesystem::path& path, std::string& text) {
  const std::vector<SnapshotState::Grain>& g = state.grains;
  const std::size_t n = g.size();
  VtpText vtp(text, path);
  vtp.open(n, n, 0);
  vtp.section("PointData Scalars=\"radius_m\" Vectors=\"velocity_m_per_s\"");
  vtp.integers("id", n, [&](std::size_t k) { return g[k].id; });
  vtp.doubles("radius_m", 1, n, [&](std::size_t k) { return g[k].radius; });
  vtp.doubles("velocity_m_per_s", 3, n, [&](std::size_t k) { return xyz(k, g[k / 3].vx, g[k / 3].vy); });
  vtp.doubles("spin_rad_per_s", 1, n, [&](std::size_t k) { return g[k].spin; });
  vtp.integers("layer", n, [&](std::size_t k) { return g[k].layer; });
  vtp.end_section("PointData");
  vtp.section("Points");
  vtp.doubles("", 3, n, [&](std::size_t k) { return xyz(k, g[k / 3].x, g[k / 3].y); });
  vtp.end_section("Points");
  vtp.section("Verts");
  vtp.integers("connectivity", n, [](std::size_t k) { return k; });
  vtp.integers("offsets", n, [](std::size_t k) { return k + 1; });
  vtp.end_section("Verts");
  vtp.close();
}

void format_contacts_vtp(const SnapshotState& state, const std::filesystem::path& path, std::string& text) {
  const std::vector<SnapshotState::Contact>& c = state.pairs;
  const std::size_t lines = c.size();
  VtpText vtp(text, path);
  vtp.open(2 * lines, 0, lines);
  vtp.section("CellData Scalars=\"force_magnitude_N_per_m\" Vectors=\"force_N_per_m\"");
  vtp.doubles("fn_N_per_m", 1, lines, [&](std::size_t k) { return c[k].fn; });
  vtp.doubles("ft_N_per_m", 1, lines, [&](std::size_t k) { return c[k].ft; });
  vtp.doubles("force_N_per_m", 3, lines, [&](std::size_t k) { return xyz(k, c[k / 3].fx, c[k / 3].fy); });
  vtp.doubles("force_magnitude_N_per_m", 1, lines, [&](std::size_t k) { return length(Vec2{c[k].fx, c[k].fy}); });
  vtp.end_section("CellData");
  vtp.section("Points");
  // Each line's two points, its grains' centres.
  vtp.doubles("", 3, 2 * lines, [&](std::size_t k) {
    const SnapshotState::Contact& line = c[k / 6];
    const SnapshotState::Grain& end = state.grains[std::size_t(k % 6 < 3 ? line.i : line.j)];
    return xyz(k, end.x, end.y);
  });
  vtp.end_section("Points");
  vtp.section("Lines");
  vtp.integers("connectivity", 2 * lines, [](std::size_t k) { return k; });
  vtp.integers("offsets", lines, [](std::size_t k) { return 2 * (k + 1); });
  vtp.end_section("Lines");
  vtp.close();
}

}  // namespace

std::string SnapshotPaths::name(std::string_view kind, std::string_view extension) const {
  if (index < 0) throw std::runtime_error(fmt::format("snapshot index {} is negative", index));
  return fmt::format("{}_{:04d}.{}", kind, index, extension);
}

namespace {

// The writers of one file from a World: the state captured, its text formatted, written whole.
template <class Format>
void write_from_world(const World& world, const std::filesystem::path& path, Format&& format) {
  SnapshotState state;
  capture_snapshot(world, state);
  std::string text;
  format(state, path, text);
  write_file_atomically(path, text, Durability::whole);
}

}  // namespace

void write_grains_csv(const World& world, const std::filesystem::path& path) {
  write_from_world(world, path, format_grains_csv);
}
void write_contacts_csv(const World& world, const std::filesystem::path& path) {
  write_from_world(world, path, format_contacts_csv);
}
void write_grains_vtp(const World& world, const std::filesystem::path& path) {
  write_from_world(world, path, format_grains_vtp);
}
void write_contacts_vtp(const World& world, const std::filesystem::path& path) {
  write_from_world(world, path, format_contacts_vtp);
}

void write_surface_csv(const SurfaceProfile& surface, const std::filesystem::path& path) {
  std::string text;
  format_surface_csv(surface, path, text);
  write_file_atomically(path, text, Durability::whole);
}

void format_snapshot(const SnapshotState& state, const SnapshotPaths& paths, SnapshotShare share, SnapshotText& text) {
  if (share != SnapshotShare::second) {
    format_contacts_csv(state, paths.contacts_csv(), text.contacts_csv);
    format_grains_csv(state, paths.grains_csv(), text.grains_csv);
    format_surface_csv(state.surface, paths.surface_csv(), text.surface_csv);
  }
  if (share != SnapshotShare::first) {
    format_contacts_vtp(state, paths.contacts_vtp(), text.contacts_vtp);
    format_grains_vtp(state, paths.grains_vtp(), text.grains_vtp);
  }
}

void write_snapshot_text(const SnapshotText& text, const SnapshotPaths& paths, SnapshotShare share) {
  if (share != SnapshotShare::second) {
    write_file_atomically(paths.grains_csv(), text.grains_csv, Durability::whole);
    write_file_atomically(paths.contacts_csv(), text.contacts_csv, Durability::whole);
    write_file_atomically(paths.surface_csv(), text.surface_csv, Durability::whole);
  }
  if (share != SnapshotShare::first) {
    write_file_atomically(paths.grains_vtp(), text.grains_vtp, Durability::whole);
    write_file_atomically(paths.contacts_vtp(), text.contacts_vtp, Durability::whole);
  }
}

void write_snapshot(const World& world, const SurfaceProfile& surface, const SnapshotPaths& paths) {
  SnapshotState state;
  capture_snapshot(world, state);
  state.surface = surface;
  SnapshotText text;
  format_snapshot(state, paths, SnapshotShare::all, text);
  write_snapshot_text(text, paths);
}

}  // namespace shearbox
