#include "output/snapshot_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <numeric>
#include <stdexcept>

#include <fmt/compile.h>
#include <fmt/format.h>

#include "output/atomic_file.hpp"
#include "output/csv_writer.hpp"

namespace shearbox {
namespace {

std::vector<std::size_t> indices_by_id(const Grains& g) {
  std::vector<std::size_t> order(g.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return g.id[a] < g.id[b]; });
  return order;
}

// Builds a CSV in memory so that the file appears whole through write_file_atomically.
class CsvText {
 public:
  CsvText(const std::filesystem::path& path, std::vector<std::string> columns)
      : file_(path.string()), columns_(std::move(columns)), text_(format_csv_header(columns_, file_)) {}
  void row(std::initializer_list<CsvValue> values) {
    text_ += format_csv_row(std::span<const CsvValue>(values.begin(), values.size()), columns_, file_);
  }
  const std::string& text() const { return text_; }

 private:
  std::string file_;
  std::vector<std::string> columns_;
  std::string text_;
};

// ASCII VTK XML. A non-finite value would load in ParaView as a silent hole, so it is refused.
class VtpText {
 public:
  explicit VtpText(const std::filesystem::path& path) : file_(path.string()) {}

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

  void doubles(std::string_view name, int components, const std::vector<double>& values) {
    begin_array("Float64", name, components);
    for (std::size_t k = 0; k < values.size(); ++k) {
      if (!std::isfinite(values[k]))
        throw std::runtime_error(fmt::format("{}: array '{}': value {} at {} is not finite", file_,
                                             name, values[k], k / std::size_t(components)));
      if (k) text_ += ' ';
      fmt::format_to(out(), FMT_COMPILE("{}"), values[k]);  // the shortest exact digits, as the CSVs
    }
    end_array();
  }
  void integers(std::string_view name, const std::vector<std::int64_t>& values) {
    begin_array("Int64", name, 1);
    for (std::size_t k = 0; k < values.size(); ++k) {
      if (k) text_ += ' ';
      fmt::format_to(out(), FMT_COMPILE("{}"), values[k]);
    }
    end_array();
  }
  const std::string& text() const { return text_; }

 private:
  std::back_insert_iterator<std::string> out() { return std::back_inserter(text_); }
  void begin_array(std::string_view type, std::string_view name, int components) {
    fmt::format_to(out(), "        <DataArray type=\"{}\"", type);
    if (!name.empty()) fmt::format_to(out(), " Name=\"{}\"", name);
    fmt::format_to(out(), " NumberOfComponents=\"{}\" format=\"ascii\">\n          ", components);
  }
  void end_array() { text_ += "\n        </DataArray>\n"; }

  std::string file_;
  std::string text_;
};

}  // namespace

std::string SnapshotPaths::name(std::string_view kind, std::string_view extension) const {
  if (index < 0) throw std::runtime_error(fmt::format("snapshot index {} is negative", index));
  return fmt::format("{}_{:04d}.{}", kind, index, extension);
}

void write_grains_csv(const World& world, const std::filesystem::path& path) {
  const Grains& g = world.grains();
  CsvText csv(path, {"id", "x_m", "y_m", "vx_m_per_s", "vy_m_per_s", "spin_rad_per_s", "radius_m", "layer"});
  for (std::size_t i : indices_by_id(g)) {
    csv.row({std::int64_t{g.id[i]}, g.pos[i].x, g.pos[i].y, g.vel[i].vx, g.vel[i].vy, g.vel[i].w,
             g.radius[i], std::int64_t{g.tag[i]}});
  }
  write_file_atomically(path, csv.text(), Durability::whole);
}

void write_contacts_csv(const World& world, const std::filesystem::path& path) {
  const Grains& g = world.grains();
  CsvText csv(path, {"kind", "i", "j", "x_m", "y_m", "nx", "ny", "fn_N_per_m", "ft_N_per_m",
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
  write_file_atomically(path, csv.text(), Durability::whole);
}

void write_surface_csv(const SurfaceProfile& surface, const std::filesystem::path& path) {
  CsvText csv(path, {"x_m", "surface_y_m"});
  for (const auto& [x, y] : surface) csv.row({x, y});
  write_file_atomically(path, csv.text(), Durability::whole);
}

void write_grains_vtp(const World& world, const std::filesystem::path& path) {
  const Grains& g = world.grains();
  const std::vector<std::size_t> order = indices_by_id(g);
  const std::size_t n = order.size();
  std::vector<std::int64_t> id, layer, connectivity, offsets;
  std::vector<double> radius, velocity, spin, points;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = order[k];
    id.push_back(g.id[i]);
    layer.push_back(g.tag[i]);
    radius.push_back(g.radius[i]);
    velocity.insert(velocity.end(), {g.vel[i].vx, g.vel[i].vy, 0.0});
    spin.push_back(g.vel[i].w);
    points.insert(points.end(), {g.pos[i].x, g.pos[i].y, 0.0});
    connectivity.push_back(static_cast<std::int64_t>(k));
    offsets.push_back(static_cast<std::int64_t>(k + 1));
  }
  VtpText vtp(path);
  vtp.open(n, n, 0);
  vtp.section("PointData Scalars=\"radius_m\" Vectors=\"velocity_m_per_s\"");
  vtp.integers("id", id);
  vtp.doubles("radius_m", 1, radius);
  vtp.doubles("velocity_m_per_s", 3, velocity);
  vtp.doubles("spin_rad_per_s", 1, spin);
  vtp.integers("layer", layer);
  vtp.end_section("PointData");
  vtp.section("Points");
  vtp.doubles("", 3, points);
  vtp.end_section("Points");
  vtp.section("Verts");
  vtp.integers("connectivity", connectivity);
  vtp.integers("offsets", offsets);
  vtp.end_section("Verts");
  vtp.close();
  write_file_atomically(path, vtp.text(), Durability::whole);
}

void write_contacts_vtp(const World& world, const std::filesystem::path& path) {
  const Grains& g = world.grains();
  const ContactSet& pairs = world.pairs();
  std::vector<std::int64_t> connectivity, offsets;
  std::vector<double> points, fn, ft, force, magnitude;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (!pairs.active[k]) continue;
    const Position& a = g.pos[pairs.first[k]];
    const Position& b = g.pos[pairs.second[k]];
    const Vec2 f = world.pair_force(k);
    const auto first_point = static_cast<std::int64_t>(points.size() / 3);
    points.insert(points.end(), {a.x, a.y, 0.0, b.x, b.y, 0.0});
    connectivity.insert(connectivity.end(), {first_point, first_point + 1});
    offsets.push_back(first_point + 2);
    fn.push_back(pairs.fn(k));
    ft.push_back(pairs.ft(k));
    force.insert(force.end(), {f.x, f.y, 0.0});
    magnitude.push_back(length(f));
  }
  const std::size_t lines = offsets.size();
  VtpText vtp(path);
  vtp.open(2 * lines, 0, lines);
  vtp.section("CellData Scalars=\"force_magnitude_N_per_m\" Vectors=\"force_N_per_m\"");
  vtp.doubles("fn_N_per_m", 1, fn);
  vtp.doubles("ft_N_per_m", 1, ft);
  vtp.doubles("force_N_per_m", 3, force);
  vtp.doubles("force_magnitude_N_per_m", 1, magnitude);
  vtp.end_section("CellData");
  vtp.section("Points");
  vtp.doubles("", 3, points);
  vtp.end_section("Points");
  vtp.section("Lines");
  vtp.integers("connectivity", connectivity);
  vtp.integers("offsets", offsets);
  vtp.end_section("Lines");
  vtp.close();
  write_file_atomically(path, vtp.text(), Durability::whole);
}

void write_snapshot(const World& world, const SurfaceProfile& surface, const SnapshotPaths& paths) {
  write_grains_csv(world, paths.grains_csv());
  write_contacts_csv(world, paths.contacts_csv());
  write_surface_csv(surface, paths.surface_csv());
  write_grains_vtp(world, paths.grains_vtp());
  write_contacts_vtp(world, paths.contacts_vtp());
}

}  // namespace shearbox
