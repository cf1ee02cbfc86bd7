#include "output/snapshot_writer.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "output/pvd_collection.hpp"
#include "test_support.hpp"

namespace shearbox {
namespace {

using test::lines_of;
using test::read_text;
using test::split;
using test::ScratchDir;

// Two hexagonal rows of disks resting on a floor, added right to left so that the engine's
// spatial sort reorders them (the writers must still list grains by id).
World small_world() {
  Grains g;
  const double r = 0.005, gap = 2 * r - 1e-4;
  for (int k = 9; k >= 0; --k) g.add({0.1 + k * gap, r - 1e-4}, {0.01 * k, 0.0, 0.5}, r, 2650.0, 0, 0);
  for (int k = 8; k >= 0; --k)
    g.add({0.1 + (k + 0.5) * gap, r - 1e-4 + gap * std::sqrt(3.0) / 2}, {0.0, -0.01, -1.0}, r, 2650.0, 0, 1);
  Walls walls;
  walls.push_back(Wall{.name = "floor", .a = {0, 0}, .b = {1, 0}, .material = 1});
  ContactLawTable laws(2);
  laws.set(0, 0, ContactLaw{2e4, 5e3, 7.1, 3.55, 1.0});
  laws.set(0, 1, ContactLaw{3e4, 7.5e3, 8.7, 4.35, 0.5});
  WorldSettings s;
  World world(std::move(g), std::move(walls), laws, s);
  world.run(200);
  return world;
}

double parse_double(const std::string& s) {
  char* end = nullptr;
  const double d = std::strtod(s.c_str(), &end);
  EXPECT_EQ(*end, '\0') << "not a number: '" << s << "'";
  return d;
}

void expect_same(double a, double b, const std::string& what) {
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a), std::bit_cast<std::uint64_t>(b)) << what << ": " << a << " vs " << b;
}

// Enough XML checking for our own files: every element opened is closed in order, every
// attribute value is quoted, and there is exactly one root.
void expect_well_formed(const std::string& xml) {
  std::vector<std::string> open;
  int roots = 0;
  std::size_t pos = 0;
  while ((pos = xml.find('<', pos)) != std::string::npos) {
    const std::size_t end = xml.find('>', pos);
    ASSERT_NE(end, std::string::npos) << "unterminated tag at " << pos;
    const std::string tag = xml.substr(pos + 1, end - pos - 1);
    pos = end + 1;
    ASSERT_FALSE(tag.empty());
    ASSERT_EQ(std::count(tag.begin(), tag.end(), '"') % 2, 0) << "unbalanced quotes in <" << tag << ">";
    if (tag.front() == '?' || tag.front() == '!') continue;
    if (tag.front() == '/') {
      ASSERT_FALSE(open.empty()) << "</" << tag << "> closes nothing";
      EXPECT_EQ(open.back(), tag.substr(1)) << "mismatched close";
      open.pop_back();
      continue;
    }
    const std::string name = tag.substr(0, tag.find_first_of(" \n/"));
    if (open.empty()) ++roots;
    if (tag.back() != '/') open.push_back(name);
  }
  EXPECT_TRUE(open.empty()) << "unclosed <" << (open.empty() ? "" : open.back()) << ">";
  EXPECT_EQ(roots, 1);
}

std::string attribute(const std::string& xml, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const std::size_t at = xml.find(key);
  if (at == std::string::npos) return "";
  const std::size_t start = at + key.size();
  return xml.substr(start, xml.find('"', start) - start);
}

// Numbers of the DataArray named `name` ("" for the unnamed Points array).
std::vector<std::string> data_array(const std::string& xml, const std::string& name) {
  std::size_t at = 0;
  if (name.empty()) {
    at = xml.find("<DataArray", xml.find("<Points>"));
  } else {
    at = xml.find("<DataArray type=\"");
    while (at != std::string::npos && attribute(xml.substr(at, xml.find('>', at) - at), "Name") != name)
      at = xml.find("<DataArray", at + 1);
  }
  if (at == std::string::npos) return {};
  const std::size_t start = xml.find('>', at) + 1;
  std::istringstream in(xml.substr(start, xml.find("</DataArray>", start) - start));
  std::vector<std::string> tokens;
  for (std::string t; in >> t;) tokens.push_back(t);
  return tokens;
}

std::size_t active(const ContactSet& set) {
  return static_cast<std::size_t>(std::count(set.active.begin(), set.active.end(), std::uint8_t{1}));
}

TEST(SnapshotPaths, FourDigitZeroPaddedNames) {
  const SnapshotPaths p{"out/snapshots", 7};
  EXPECT_EQ(p.grains_csv(), std::filesystem::path("out/snapshots/grains_0007.csv"));
  EXPECT_EQ(p.contacts_csv().filename(), "contacts_0007.csv");
  EXPECT_EQ(p.surface_csv().filename(), "surface_0007.csv");
  EXPECT_EQ(p.grains_vtp().filename(), "grains_0007.vtp");
  EXPECT_EQ(p.contacts_vtp().filename(), "contacts_0007.vtp");
  EXPECT_EQ((SnapshotPaths{"", 12345}.name("grains", "csv")), "grains_12345.csv");
  EXPECT_THROW((SnapshotPaths{"", -1}.name("grains", "csv")), std::runtime_error);
}

TEST(SnapshotWriter, GrainsCsvInIdOrderWithExactValues) {
  ScratchDir dir;
  const World world = small_world();
  const Grains& g = world.grains();
  ASSERT_FALSE(std::is_sorted(g.id.begin(), g.id.end()))
      << "the engine kept the grains in id order, so this test would not see a missing sort";
  write_grains_csv(world, dir / "grains.csv");

  const auto lines = lines_of(dir / "grains.csv");
  ASSERT_EQ(lines.size(), g.size() + 1);
  EXPECT_EQ(lines[0], "id,x_m,y_m,vx_m_per_s,vy_m_per_s,spin_rad_per_s,radius_m,layer");
  std::vector<std::size_t> index_of(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) index_of[g.id[i]] = i;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const auto c = split(lines[k + 1], ',');
    ASSERT_EQ(c.size(), 8u);
    EXPECT_EQ(c[0], std::to_string(k)) << "grains must be sorted by id";
    const std::size_t i = index_of[k];
    expect_same(parse_double(c[1]), g.pos[i].x, "x");
    expect_same(parse_double(c[2]), g.pos[i].y, "y");
    expect_same(parse_double(c[3]), g.vel[i].vx, "vx");
    expect_same(parse_double(c[4]), g.vel[i].vy, "vy");
    expect_same(parse_double(c[5]), g.vel[i].w, "spin");
    expect_same(parse_double(c[6]), g.radius[i], "radius");
    EXPECT_EQ(c[7], std::to_string(g.tag[i]));
  }
}

TEST(SnapshotWriter, ContactsCsvListsEveryActiveContact) {
  ScratchDir dir;
  const World world = small_world();
  const Grains& g = world.grains();
  const std::size_t n_pairs = active(world.pairs()), n_walls = active(world.wall_contacts());
  ASSERT_GT(n_pairs, 0u);
  ASSERT_GT(n_walls, 0u);
  ASSERT_LT(n_pairs, world.pairs().size()) << "want some inactive candidates to be skipped";
  write_contacts_csv(world, dir / "contacts.csv");

  const auto lines = lines_of(dir / "contacts.csv");
  ASSERT_EQ(lines.size(), n_pairs + n_walls + 1);
  EXPECT_EQ(lines[0], "kind,i,j,x_m,y_m,nx,ny,fn_N_per_m,ft_N_per_m,fx_N_per_m,fy_N_per_m");
  // Index the world's contacts by (kind, i id, j) to compare whatever the order.
  std::map<std::tuple<std::string, std::int64_t, std::int64_t>, std::pair<const ContactSet*, std::size_t>> expected;
  for (std::size_t k = 0; k < world.pairs().size(); ++k)
    if (world.pairs().active[k])
      expected[{"grain", g.id[world.pairs().first[k]], g.id[world.pairs().second[k]]}] = {&world.pairs(), k};
  for (std::size_t k = 0; k < world.wall_contacts().size(); ++k)
    if (world.wall_contacts().active[k])
      expected[{"wall", g.id[world.wall_contacts().first[k]], world.wall_contacts().second[k]}] = {&world.wall_contacts(), k};
  ASSERT_EQ(expected.size(), n_pairs + n_walls);

  std::size_t grain_rows = 0;
  for (std::size_t l = 1; l < lines.size(); ++l) {
    const auto c = split(lines[l], ',');
    ASSERT_EQ(c.size(), 11u);
    const auto key = std::make_tuple(c[0], std::stoll(c[1]), std::stoll(c[2]));
    const auto it = expected.find(key);
    ASSERT_NE(it, expected.end()) << lines[l];
    const auto [set, k] = it->second;
    const bool is_pair = set == &world.pairs();
    grain_rows += is_pair;
    const Vec2 p = is_pair ? world.pair_point(k) : world.wall_contact_point(k);
    const Vec2 f = is_pair ? world.pair_force(k) : world.wall_contact_force(k);
    expect_same(parse_double(c[3]), p.x, "x");
    expect_same(parse_double(c[4]), p.y, "y");
    expect_same(parse_double(c[5]), set->nx[k], "nx");
    expect_same(parse_double(c[6]), set->ny[k], "ny");
    expect_same(parse_double(c[7]), set->fn(k), "fn");
    expect_same(parse_double(c[8]), set->ft(k), "ft");
    expect_same(parse_double(c[9]), f.x, "fx");
    expect_same(parse_double(c[10]), f.y, "fy");
    // n points from i to j, the force is on i: the contact pushes i away from j.
    EXPECT_LT(parse_double(c[9]) * parse_double(c[5]) + parse_double(c[10]) * parse_double(c[6]), 0.0) << lines[l];
    expected.erase(it);
  }
  EXPECT_EQ(grain_rows, n_pairs);
  EXPECT_TRUE(expected.empty());
}

TEST(SnapshotWriter, SurfaceCsv) {
  ScratchDir dir;
  write_surface_csv({{0.0, 0.02}, {0.01, 0.1 + 0.2}}, dir / "s.csv");
  EXPECT_EQ(read_text(dir / "s.csv"), "x_m,surface_y_m\n0,0.02\n0.01,0.30000000000000004\n");
  EXPECT_THROW(write_surface_csv({{0.0, std::numeric_limits<double>::quiet_NaN()}}, dir / "bad.csv"),
               std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.csv"));
}

TEST(SnapshotWriter, GrainsVtpHasOnePointPerGrain) {
  ScratchDir dir;
  const World world = small_world();
  const std::size_t n = world.grains().size();
  write_grains_vtp(world, dir / "grains.vtp");
  const std::string xml = read_text(dir / "grains.vtp");
  expect_well_formed(xml);
  EXPECT_EQ(attribute(xml, "type"), "PolyData");
  EXPECT_EQ(attribute(xml, "NumberOfPoints"), std::to_string(n));
  EXPECT_EQ(attribute(xml, "NumberOfVerts"), std::to_string(n));
  EXPECT_EQ(data_array(xml, "").size(), 3 * n);
  EXPECT_EQ(data_array(xml, "radius_m").size(), n);
  EXPECT_EQ(data_array(xml, "velocity_m_per_s").size(), 3 * n);
  EXPECT_EQ(data_array(xml, "spin_rad_per_s").size(), n);
  EXPECT_EQ(data_array(xml, "layer").size(), n);
  EXPECT_EQ(data_array(xml, "connectivity").size(), n);
  EXPECT_EQ(data_array(xml, "offsets").size(), n);
  const auto ids = data_array(xml, "id");
  ASSERT_EQ(ids.size(), n);
  for (std::size_t k = 0; k < n; ++k) EXPECT_EQ(ids[k], std::to_string(k));
  const auto points = data_array(xml, "");
  for (std::size_t k = 0; k < n; ++k) EXPECT_EQ(points[3 * k + 2], "0") << "z of point " << k;
}

TEST(SnapshotWriter, ContactsVtpHasOneLinePerGrainContact) {
  ScratchDir dir;
  const World world = small_world();
  const std::size_t lines = active(world.pairs());
  ASSERT_GT(lines, 0u);
  write_contacts_vtp(world, dir / "contacts.vtp");
  const std::string xml = read_text(dir / "contacts.vtp");
  expect_well_formed(xml);
  EXPECT_EQ(attribute(xml, "NumberOfPoints"), std::to_string(2 * lines));
  EXPECT_EQ(attribute(xml, "NumberOfLines"), std::to_string(lines));
  EXPECT_EQ(data_array(xml, "").size(), 6 * lines);
  EXPECT_EQ(data_array(xml, "connectivity").size(), 2 * lines);
  EXPECT_EQ(data_array(xml, "offsets").back(), std::to_string(2 * lines));
  EXPECT_EQ(data_array(xml, "fn_N_per_m").size(), lines);
  EXPECT_EQ(data_array(xml, "ft_N_per_m").size(), lines);
  EXPECT_EQ(data_array(xml, "force_N_per_m").size(), 3 * lines);
  const auto magnitude = data_array(xml, "force_magnitude_N_per_m");
  const auto fn = data_array(xml, "fn_N_per_m");
  ASSERT_EQ(magnitude.size(), lines);
  for (std::size_t k = 0; k < lines; ++k) EXPECT_GE(parse_double(magnitude[k]), parse_double(fn[k]));
}

// The ParaView files hold the CSVs' numbers, digit for digit and in the same order: the grains'
// centres, velocities, spins, radii, layers and ids; each grain-grain contact's forces, and a line
// from the centre of its grain i to that of its grain j.
TEST(SnapshotWriter, VtpFilesHoldTheCsvNumbers) {
  ScratchDir dir;
  const World world = small_world();
  write_grains_csv(world, dir / "grains.csv");
  write_grains_vtp(world, dir / "grains.vtp");
  write_contacts_csv(world, dir / "contacts.csv");
  write_contacts_vtp(world, dir / "contacts.vtp");
  auto rows_of = [](const std::vector<std::string>& lines) {
    std::vector<std::vector<std::string>> rows;
    for (std::size_t k = 1; k < lines.size(); ++k)
      if (!lines[k].empty()) rows.push_back(split(lines[k], ','));
    return rows;
  };
  // grains.csv: id,x_m,y_m,vx_m_per_s,vy_m_per_s,spin_rad_per_s,radius_m,layer
  const auto grains = rows_of(lines_of(dir / "grains.csv"));
  const std::string g = read_text(dir / "grains.vtp");
  const auto points = data_array(g, ""), velocity = data_array(g, "velocity_m_per_s"), spin = data_array(g, "spin_rad_per_s"),
             radius = data_array(g, "radius_m"), layer = data_array(g, "layer"), id = data_array(g, "id");
  ASSERT_EQ(grains.size(), world.grains().size());
  std::map<std::string, std::pair<std::string, std::string>> centre;
  for (std::size_t k = 0; k < grains.size(); ++k) {
    const auto& r = grains[k];
    EXPECT_EQ(id[k], r[0]);
    EXPECT_EQ(points[3 * k], r[1]);
    EXPECT_EQ(points[3 * k + 1], r[2]);
    EXPECT_EQ(velocity[3 * k], r[3]);
    EXPECT_EQ(velocity[3 * k + 1], r[4]);
    EXPECT_EQ(velocity[3 * k + 2], "0");
    EXPECT_EQ(spin[k], r[5]);
    EXPECT_EQ(radius[k], r[6]);
    EXPECT_EQ(layer[k], r[7]);
    centre[r[0]] = {r[1], r[2]};
  }
  // contacts.csv: kind,i,j,x_m,y_m,nx,ny,fn_N_per_m,ft_N_per_m,fx_N_per_m,fy_N_per_m
  std::vector<std::vector<std::string>> pairs;
  for (auto& r : rows_of(lines_of(dir / "contacts.csv")))
    if (r[0] == "grain") pairs.push_back(r);
  const std::string c = read_text(dir / "contacts.vtp");
  const auto ends = data_array(c, ""), fn = data_array(c, "fn_N_per_m"), ft = data_array(c, "ft_N_per_m"),
             force = data_array(c, "force_N_per_m"), magnitude = data_array(c, "force_magnitude_N_per_m"),
             connectivity = data_array(c, "connectivity");
  ASSERT_GT(pairs.size(), 0u);
  ASSERT_EQ(fn.size(), pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto& r = pairs[k];
    EXPECT_EQ(fn[k], r[7]);
    EXPECT_EQ(ft[k], r[8]);
    EXPECT_EQ(force[3 * k], r[9]);
    EXPECT_EQ(force[3 * k + 1], r[10]);
    const double f = std::hypot(parse_double(r[9]), parse_double(r[10]));
    EXPECT_NEAR(parse_double(magnitude[k]), f, 4e-16 * f) << "|F| of contact " << k;  // to an ulp or two
    // The line's two points, by its connectivity: the centres of i and j.
    const std::size_t a = std::stoul(connectivity[2 * k]), b = std::stoul(connectivity[2 * k + 1]);
    EXPECT_EQ(ends[3 * a], centre.at(r[1]).first) << "contact " << k;
    EXPECT_EQ(ends[3 * a + 1], centre.at(r[1]).second) << "contact " << k;
    EXPECT_EQ(ends[3 * b], centre.at(r[2]).first) << "contact " << k;
    EXPECT_EQ(ends[3 * b + 1], centre.at(r[2]).second) << "contact " << k;
  }
}

TEST(SnapshotWriter, NonFiniteGrainStateIsRefused) {
  ScratchDir dir;
  World world = small_world();
  world.grains().vel[3].vx = std::numeric_limits<double>::quiet_NaN();
  try {
    write_grains_csv(world, dir / "grains.csv");
    FAIL() << "NaN accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("vx_m_per_s"), std::string::npos) << e.what();
  }
  try {
    write_grains_vtp(world, dir / "grains.vtp");
    FAIL() << "NaN accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("velocity_m_per_s"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "grains.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "grains.vtp"));
}

TEST(SnapshotWriter, WriteSnapshotWritesAllFiveFiles) {
  ScratchDir dir;
  const World world = small_world();
  const SnapshotPaths paths{dir.path(), 3};
  write_snapshot(world, {{0.1, 0.02}}, paths);
  for (const auto& p : {paths.grains_csv(), paths.contacts_csv(), paths.surface_csv(), paths.grains_vtp(),
                        paths.contacts_vtp()})
    EXPECT_TRUE(std::filesystem::exists(p)) << p;
}

// The run's two threads each format a share of a snapshot into text kept from the last one; the
// files must be the writers' own, byte for byte.
TEST(SnapshotWriter, SharesFormatTheWritersFilesIntoReusedText) {
  ScratchDir dir;
  const World world = small_world();
  const SurfaceProfile surface{{0.1, 0.02}, {0.11, 0.021}};
  std::filesystem::create_directories(dir / "one");
  write_grains_csv(world, dir / "one" / "grains.csv");
  write_contacts_csv(world, dir / "one" / "contacts.csv");
  write_surface_csv(surface, dir / "one" / "surface.csv");
  write_grains_vtp(world, dir / "one" / "grains.vtp");
  write_contacts_vtp(world, dir / "one" / "contacts.vtp");
  const std::string grains_csv = read_text(dir / "one" / "grains.csv"), contacts_csv = read_text(dir / "one" / "contacts.csv"),
                    surface_csv = read_text(dir / "one" / "surface.csv"), grains_vtp = read_text(dir / "one" / "grains.vtp"),
                    contacts_vtp = read_text(dir / "one" / "contacts.vtp");

  const SnapshotPaths paths{dir.path(), 0};
  SnapshotState state;
  capture_snapshot(world, state);
  state.surface = surface;
  SnapshotText text;
  format_snapshot(state, paths, SnapshotShare::first, text);
  EXPECT_EQ(text.grains_csv, grains_csv);
  EXPECT_EQ(text.contacts_csv, contacts_csv);
  EXPECT_EQ(text.surface_csv, surface_csv);
  EXPECT_TRUE(text.grains_vtp.empty() && text.contacts_vtp.empty()) << "the first share is the CSVs only";
  format_snapshot(state, paths, SnapshotShare::second, text);
  EXPECT_EQ(text.grains_vtp, grains_vtp);
  EXPECT_EQ(text.contacts_vtp, contacts_vtp);
  EXPECT_EQ(text.grains_csv, grains_csv) << "the second share leaves the CSVs alone";

  // Captured and formatted again into the same state and text (the next snapshot): replaced, not
  // appended to; and the state through a checkpoint gives the same files.
  capture_snapshot(world, state);
  state.surface = surface;
  ByteWriter out;
  save_snapshot_state(out, state);
  SnapshotState loaded;
  ByteReader in(out.data());
  load_snapshot_state(in, loaded);
  EXPECT_TRUE(in.done());
  format_snapshot(loaded, paths, SnapshotShare::all, text);
  EXPECT_EQ(text.contacts_csv, contacts_csv);
  EXPECT_EQ(text.contacts_vtp, contacts_vtp);
  write_snapshot_text(text, paths);
  EXPECT_EQ(read_text(paths.grains_csv()), grains_csv);
  EXPECT_EQ(read_text(paths.contacts_csv()), contacts_csv);
  EXPECT_EQ(read_text(paths.surface_csv()), surface_csv);
  EXPECT_EQ(read_text(paths.grains_vtp()), grains_vtp);
  EXPECT_EQ(read_text(paths.contacts_vtp()), contacts_vtp);
}

TEST(PvdCollection, ListsEveryFileAddedSoFar) {
  ScratchDir dir;
  std::filesystem::create_directories(dir / "snapshots");
  const World world = small_world();
  PvdCollection pvd(dir / "grains.pvd");
  std::vector<std::string> names;
  for (int k = 0; k < 3; ++k) {
    const SnapshotPaths paths{dir / "snapshots", k};
    write_grains_vtp(world, paths.grains_vtp());
    pvd.add(0.5 * k + 0.1, paths.grains_vtp());
    names.push_back("snapshots/" + paths.name("grains", "vtp"));

    const std::string xml = read_text(dir / "grains.pvd");
    expect_well_formed(xml);
    EXPECT_EQ(attribute(xml, "type"), "Collection");
    std::size_t count = 0, at = 0;
    while ((at = xml.find("<DataSet ", at)) != std::string::npos) {
      const std::string tag = xml.substr(at, xml.find('>', at) - at);
      ASSERT_LT(count, names.size()) << xml;
      EXPECT_EQ(attribute(tag, "file"), names[count]) << "relative to the .pvd's folder";
      expect_same(parse_double(attribute(tag, "timestep")), 0.5 * double(count) + 0.1, "timestep");
      EXPECT_TRUE(std::filesystem::exists(dir.path() / attribute(tag, "file")));
      ++count;
      ++at;
    }
    EXPECT_EQ(count, names.size()) << xml;
  }
  EXPECT_EQ(pvd.entries().size(), 3u);
  EXPECT_THROW(pvd.add(std::numeric_limits<double>::quiet_NaN(), dir / "x.vtp"), std::runtime_error);
  EXPECT_EQ(pvd.entries().size(), 3u);
}

// ParaView plays the datasets by timestep and keeps one a timestep: a shear box adds its failure
// snapshots after the run, one of them at the instant of a regular snapshot.
TEST(PvdCollection, ListsItsDatasetsInTimeOrderOneATimestep) {
  ScratchDir dir;
  PvdCollection pvd(dir / "grains.pvd");
  for (const auto& [time, name] : std::vector<std::pair<double, std::string>>{
           {0.1, "a.vtp"}, {0.3, "c.vtp"}, {0.2, "b.vtp"}, {0.3, "c_again.vtp"}, {0.25, "b2.vtp"}})
    pvd.add(time, dir / name);
  const std::string xml = read_text(dir / "grains.pvd");
  expect_well_formed(xml);
  std::vector<std::string> files;
  for (std::size_t at = 0; (at = xml.find("<DataSet ", at)) != std::string::npos; ++at)
    files.push_back(attribute(xml.substr(at, xml.find('>', at) - at), "file"));
  EXPECT_EQ(files, (std::vector<std::string>{"a.vtp", "b.vtp", "b2.vtp", "c.vtp"})) << xml;
  EXPECT_EQ(pvd.entries().size(), 5u);  // what was added, for a checkpoint
}

}  // namespace
}  // namespace shearbox
