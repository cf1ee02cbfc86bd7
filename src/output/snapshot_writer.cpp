#include "output/snapshot_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

#include "output/atomic_file.hpp"
#include "output/csv_writer.hpp"
#include "output/number_text.hpp"

namespace shearbox {
namespace {

std::vector<std::size_t> indices_by_id(const Grains& g) {
  std::vector<std::size_t> order(g.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return g.id[a] < g.id[b]; });
  return order;
}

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
// index rather than from vectors filled first: no copy of the state is made.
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

// The active entries of a contact set, in its order.
std::vector<std::size_t> active_contacts(const ContactSet& set) {
  std::vector<std::size_t> active;
  for (std::size_t k = 0; k < set.size(); ++k)
    if (set.active[k]) active.push_back(k);
  return active;
}

void format_grains_csv(const World& world, const std::filesystem::path& path, std::string& text) {
  const Grains& g = world.grains();
  CsvText csv(text, path, {"id", "x_m", "y_m", "vx_m_per_s", "vy_m_per_s", "spin_rad_per_s", "radius_m", "layer"});
  for (std::size_t i : indices_by_id(g)) {
    csv.row({std::int64_t{g.id[i]}, g.pos[i].x, g.pos[i].y, g.vel[i].vx, g.vel[i].vy, g.vel[i].w,
             g.radius[i], std::int64_t{g.tag[i]}});
  }
}

void format_contacts_csv(const World& world, const std::filesystem::path& path, std::string& text) {
  const Grains& g = world.grains();
  CsvText csv(text, path, {"kind", "i", "j", "x_m", "y_m", "nx", "ny", "fn_N_per_m", "ft_N_per_m",
                           "fx_N_per_m", "fy_N_per_m"});
  const ContactSet& pairs = world.pairs();
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (!pairs.active[k]) continue;
    const Vec2 p = world.pair_point(k), f = world.pair_force(k);
    csv.row({std::string("grain"), std::int64_t{g.id[pairs.first[k]]}, std::int64_t{g.id[pairs.second[k]]},
             p.x, p.y, pairs.nx[k], pairs.ny[k], pairs.fn(k), pairs.ft(k), f.x, f.y});
  }
  const ContactSet& walls = world.wall_contacts();
  for (std::size_t k = 0; k < walls.size(); ++k) {
    if (!walls.active[k]) continue;
    const Vec2 p = world.wall_contact_point(k), f = world.wall_contact_force(k);
    csv.row({std::string("wall"), std::int64_t{g.id[walls.first[k]]}, std::int64_t{walls.second[k]},
             p.x, p.y, walls.nx[k], walls.ny[k], walls.fn(k), walls.ft(k), f.x, f.y});
  }
}

void format_surface_csv(const SurfaceProfile& surface, const std::filesystem::path& path, std::string& text) {
  CsvText csv(text, path, {"x_m", "surface_y_m"});
  for (const auto& [x, y] : surface) csv.row({x, y});
}

void format_grains_vtp(const World& world, const std::filesystem::path& path, std::string& text) {
  const Grains& g = world.grains();
  const std::vector<std::size_t> order = indices_by_id(g);
  const std::size_t n = order.size();
  // Three components a point or vector, z = 0.
  auto xyz = [&](auto get) {
    return [&, get](std::size_t k) { return k % 3 == 2 ? 0.0 : get(order[k / 3], k % 3); };
  };
  VtpText vtp(text, path);
  vtp.open(n, n, 0);
  vtp.section("PointData Scalars=\"radius_m\" Vectors=\"velocity_m_per_s\"");
  vtp.integers("id", n, [&](std::size_t k) { return g.id[order[k]]; });
  vtp.doubles("radius_m", 1, n, [&](std::size_t k) { return g.radius[order[k]]; });
  vtp.doubles("velocity_m_per_s", 3, n, xyz([&](std::size_t i, std::size_t c) { return c ? g.vel[i].vy : g.vel[i].vx; }));
  vtp.doubles("spin_rad_per_s", 1, n, [&](std::size_t k) { return g.vel[order[k]].w; });
  vtp.integers("layer", n, [&](std::size_t k) { return g.tag[order[k]]; });
  vtp.end_section("PointData");
  vtp.section("Points");
  vtp.doubles("", 3, n, xyz([&](std::size_t i, std::size_t c) { return c ? g.pos[i].y : g.pos[i].x; }));
  vtp.end_section("Points");
  vtp.section("Verts");
  vtp.integers("connectivity", n, [](std::size_t k) { return k; });
  vtp.integers("offsets", n, [](std::size_t k) { return k + 1; });
  vtp.end_section("Verts");
  vtp.close();
}

void format_contacts_vtp(const World& world, const std::filesystem::path& path, std::string& text) {
  const Grains& g = world.grains();
  const ContactSet& pairs = world.pairs();
  const std::vector<std::size_t> active = active_contacts(pairs);
  const std::size_t lines = active.size();
  auto vector3 = [&](std::size_t k, Vec2 v) { return k % 3 == 0 ? v.x : k % 3 == 1 ? v.y : 0.0; };
  VtpText vtp(text, path);
  vtp.open(2 * lines, 0, lines);
  vtp.section("CellData Scalars=\"force_magnitude_N_per_m\" Vectors=\"force_N_per_m\"");
  vtp.doubles("fn_N_per_m", 1, lines, [&](std::size_t k) { return pairs.fn(active[k]); });
  vtp.doubles("ft_N_per_m", 1, lines, [&](std::size_t k) { return pairs.ft(active[k]); });
  vtp.doubles("force_N_per_m", 3, lines, [&](std::size_t k) { return vector3(k, world.pair_force(active[k / 3])); });
  vtp.doubles("force_magnitude_N_per_m", 1, lines, [&](std::size_t k) { return length(world.pair_force(active[k])); });
  vtp.end_section("CellData");
  vtp.section("Points");
  // Each line's two points, its grains' centres.
  vtp.doubles("", 3, 2 * lines, [&](std::size_t k) {
    const std::size_t c = active[k / 6];
    const Position& p = g.pos[k % 6 < 3 ? pairs.first[c] : pairs.second[c]];
    return vector3(k % 3, {p.x, p.y});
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

void write_grains_csv(const World& world, const std::filesystem::path& path) {
  std::string text;
  format_grains_csv(world, path, text);
  write_file_atomically(path, text, Durability::whole);
}

void write_contacts_csv(const World& world, const std::filesystem::path& path) {
  std::string text;
  format_contacts_csv(world, path, text);
  write_file_atomically(path, text, Durability::whole);
}

void write_surface_csv(const SurfaceProfile& surface, const std::filesystem::path& path) {
  std::string text;
  format_surface_csv(surface, path, text);
  write_file_atomically(path, text, Durability::whole);
}

void write_grains_vtp(const World& world, const std::filesystem::path& path) {
  std::string text;
  format_grains_vtp(world, path, text);
  write_file_atomically(path, text, Durability::whole);
}

void write_contacts_vtp(const World& world, const std::filesystem::path& path) {
  std::string text;
  format_contacts_vtp(world, path, text);
  write_file_atomically(path, text, Durability::whole);
}

void format_snapshot(const World& world, const SurfaceProfile& surface, const SnapshotPaths& paths, SnapshotShare share,
                     SnapshotText& text) {
  if (share != SnapshotShare::second) {
    format_contacts_csv(world, paths.contacts_csv(), text.contacts_csv);
    format_grains_csv(world, paths.grains_csv(), text.grains_csv);
    format_surface_csv(surface, paths.surface_csv(), text.surface_csv);
  }
  if (share != SnapshotShare::first) {
    format_contacts_vtp(world, paths.contacts_vtp(), text.contacts_vtp);
    format_grains_vtp(world, paths.grains_vtp(), text.grains_vtp);
  }
}

void write_snapshot_text(const SnapshotText& text, const SnapshotPaths& paths) {
  write_file_atomically(paths.grains_csv(), text.grains_csv, Durability::whole);
  write_file_atomically(paths.contacts_csv(), text.contacts_csv, Durability::whole);
  write_file_atomically(paths.surface_csv(), text.surface_csv, Durability::whole);
  write_file_atomically(paths.grains_vtp(), text.grains_vtp, Durability::whole);
  write_file_atomically(paths.contacts_vtp(), text.contacts_vtp, Durability::whole);
}

void write_snapshot(const World& world, const SurfaceProfile& surface, const SnapshotPaths& paths) {
  SnapshotText text;
  format_snapshot(world, surface, paths, SnapshotShare::all, text);
  write_snapshot_text(text, paths);
}

}  // namespace shearbox
