#include "scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <unordered_map>

#include <fmt/format.h>

#include "engine/geometry.hpp"
#include "scene/generators.hpp"

namespace shearbox {
std::optional<std::uint32_t> find_material(const Scene& scene, const std::string& name) {
  for (std::size_t k = 0; k < scene.materials.size(); ++k)
    if (scene.materials[k].name == name) return std::uint32_t(k);
  return std::nullopt;
}

std::uint32_t material_by_name(const Scene& scene, ConfigTable& table, const std::string& key, const std::string& name) {
  if (const auto k = find_material(scene, name)) return *k;
  std::vector<std::string> known;
  for (const Material& m : scene.materials) known.push_back(m.name);
  const std::string near = closest_name(name, known);
  table.error(key, fmt::format("names the material \"{}\", which no [[materials]] table defines{}", name,
                               near.empty() ? "" : fmt::format(" (did you mean \"{}\"?)", near)));
  return 0;
}

namespace {

// Grains from a CSV file: x_m,y_m,radius_m and optionally vx_m_per_s,vy_m_per_s,spin_rad_per_s.
void read_grain_csv(ConfigTable& t, Scene& scene, const std::filesystem::path& file, std::uint32_t material) {
  std::ifstream in(file);
  if (!in) {
    t.error("file", fmt::format("cannot open \"{}\"", file.string()));
    return;
  }
  std::string line;
  std::getline(in, line);
  std::vector<std::string> columns;
  {
    std::stringstream header(line);
    for (std::string c; std::getline(header, c, ',');) columns.push_back(c);
  }
  const std::vector<std::string> known = {"x_m", "y_m", "radius_m", "vx_m_per_s", "vy_m_per_s", "spin_rad_per_s"};
  std::vector<int> where(known.size(), -1);
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const auto it = std::find(known.begin(), known.end(), columns[c]);
    if (it == known.end())
      t.error("file", fmt::format("{}: column \"{}\" is not one of x_m, y_m, radius_m, vx_m_per_s, vy_m_per_s, spin_rad_per_s",
                                  file.string(), columns[c]));
    else
      where[std::size_t(it - known.begin())] = int(c);
  }
  if (where[0] < 0 || where[1] < 0 || where[2] < 0) {
    t.error("file", fmt::format("{}: the header must name x_m, y_m and radius_m", file.string()));
    return;
  }
  const double density = scene.materials[material].density;
  for (std::size_t row = 2; std::getline(in, line); ++row) {
    if (line.empty()) continue;
    std::vector<double> v;
    std::stringstream cells(line);
    bool ok = true;
    for (std::string c; std::getline(cells, c, ',');) {
      char* end = nullptr;
      const double x = std::strtod(c.c_str(), &end);
      if (end == c.c_str() || !std::isfinite(x)) ok = false;
      v.push_back(x);
    }
    auto at = [&](std::size_t k) { return where[k] >= 0 && std::size_t(where[k]) < v.size() ? v[std::size_t(where[k])] : 0.0; };
    if (!ok || v.size() != columns.size()) {
      t.error("file", fmt::format("{}:{}: expected {} numbers, got \"{}\"", file.string(), row, columns.size(), line));
      continue;
    }
    if (!Range::radius().contains(at(2))) {
      t.error("file", fmt::format("{}:{}: radius_m is {:g}, must be {}", file.string(), row, at(2), Range::radius().describe()));
      continue;
    }
    scene.grains.add({at(0), at(1)}, {at(3), at(4), at(5)}, at(2), density, material);
  }
}

}  // namespace

std::uint32_t material_index(const Scene& scene, ConfigTable& table, const std::string& key) {
  return material_by_name(scene, table, key, table.required_text(key));
}

void read_simulation(ConfigTable& root, Scene& scene) {
  if (auto sim = root.table("simulation")) {
    scene.name = sim->text("name", scene.name);
    // The name is the default results folder, results/<name>/: a path there would write, and with
    // --force empty, another folder.
    if (scene.name.empty() || scene.name == "." || scene.name == ".." ||
        scene.name.find_first_of("/\\") != std::string::npos)
      sim->error("name", fmt::format("is \"{}\": a name must be non-empty, not \".\" or \"..\", and hold no '/' or "
                                     "'\\' (it names the results folder, results/<name>/)",
                                     scene.name));
    scene.settings.dt = sim->required_number("time_step", Range::positive());
    scene.time_step_line = sim->line_of("time_step");
    scene.settings.gravity = sim->vec2("gravity", {0.0, -9.81});
    scene.seed = std::uint64_t(sim->integer("seed", 1, Range::non_negative()));
    scene.threads = int(sim->integer("threads", 0, Range::between(0, 1024)));
    sim->finish();
  }
  if (auto integ = root.table("integrator")) {
    IntegratorSettings& s = scene.settings.integrator;
    const std::string scheme = integ->text("scheme", "implicit", {"implicit", "explicit"});
    s.scheme = scheme == "explicit" ? Scheme::explicit_euler : Scheme::implicit_dashpots;
    s.max_sweeps = int(integ->integer("max_sweeps", s.max_sweeps, Range::between(1, 100000)));
    s.tolerance = integ->number("tolerance", s.tolerance, Range::positive());
    s.warm_start = integ->boolean("warm_start", s.warm_start);
    s.extrapolate_warm_start = integ->boolean("extrapolate_warm_start", s.extrapolate_warm_start);
    s.skip_unchanged = integ->boolean("skip_unchanged", s.skip_unchanged);
    const std::string order = integ->text("sweep_order", "chosen", {"chosen", "tiles", "whole"});
    s.sweep_order = order == "tiles" ? SweepOrderChoice::tiles
                    : order == "whole" ? SweepOrderChoice::whole
                                       : SweepOrderChoice::chosen;
    s.vector_kernel = integ->boolean("vector_kernel", s.vector_kernel);
    scene.run_beyond_stability_limit = integ->text("stability_limit", "refuse", {"refuse", "warn"}) == "warn";
    integ->finish();
  }
  if (auto nb = root.table("neighbor")) {
    NeighborSettings& n = scene.settings.neighbor;
    n.skin = nb->number("skin", n.skin, Range::positive());
    n.skin_max = nb->number("skin_max", NeighborSettings::kWidestRatio * n.skin,
                            Range{n.skin, std::numeric_limits<double>::infinity(), false});
    n.rebuild_interval = int(nb->integer("rebuild_interval", n.rebuild_interval, Range::between(1, 1e9)));
    n.sort_every = int(nb->integer("sort_every", n.sort_every, Range::between(0, 1e9)));
    nb->finish();
  }
  read_guards(root, scene);
}

void read_guards(ConfigTable& root, Scene& scene) {
  auto t = root.table("guards");
  if (!t) return;
  GuardSettings& g = scene.guards;
  g.max_overlap_fraction = t->number("max_overlap_fraction", g.max_overlap_fraction, Range{0.0, 2.0, true});
  g.check_every = std::uint64_t(t->integer("check_every", std::int64_t(g.check_every), Range::between(0, 1e9)));
  const std::vector<double> domain = t->numbers("domain", {});
  if (!domain.empty()) {
    if (domain.size() != 4 || !(domain[2] > domain[0]) || !(domain[3] > domain[1]))
      t->error("domain", fmt::format("has {} numbers, must be [x0, y0, x1, y1] with x1 > x0 and y1 > y0, in m (or [] "
                                     "for the walls' box grown by 10 %)",
                                     domain.size()));
    else {
      g.xmin = domain[0], g.ymin = domain[1], g.xmax = domain[2], g.ymax = domain[3];
      scene.guard_domain_given = true;
    }
  }
  t->finish();
}

GuardSettings resolved_guards(const Scene& scene) {
  GuardSettings g = scene.guards;
  if (scene.guard_domain_given) return g;
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY, r_max = 0.0;
  auto take = [&](double x, double y, double r) {
    x0 = std::min(x0, x - r), y0 = std::min(y0, y - r), x1 = std::max(x1, x + r), y1 = std::max(y1, y + r);
  };
  for (std::size_t i = 0; i < scene.grains.size(); ++i) {
    take(scene.grains.pos[i].x, scene.grains.pos[i].y, scene.grains.radius[i]);
    r_max = std::max(r_max, scene.grains.radius[i]);
  }
  for (std::size_t w = 0; w < scene.walls.size(); ++w) {
    const Wall& wall = scene.walls[w];
    Vec2 shift{};
    take(wall.a.x, wall.a.y, 0.0), take(wall.b.x, wall.b.y, 0.0);
    for (const Stage& stage : scene.stages) {
      const auto it = w < scene.wall_body.size() ? stage.velocity.find(scene.wall_body[w]) : stage.velocity.end();
      shift = shift + stage.duration * (it != stage.velocity.end() ? it->second : wall.velocity);
      take(wall.a.x + shift.x, wall.a.y + shift.y, 0.0), take(wall.b.x + shift.x, wall.b.y + shift.y, 0.0);
    }
  }
  if (!(x1 >= x0) || !(y1 >= y0) || !std::isfinite(x1 - x0) || !std::isfinite(y1 - y0)) return g;  // nothing to bound
  const double margin = std::max(0.1 * std::max(x1 - x0, y1 - y0), 20.0 * r_max);
  g.xmin = x0 - margin, g.ymin = y0 - margin, g.xmax = x1 + margin, g.ymax = y1 + margin;
  return g;
}

void read_materials(ConfigTable& root, Scene& scene) {
  auto materials = root.tables("materials");
  if (materials.empty() && !root.has("materials"))
    root.error("materials", "is missing: at least one [[materials]] table (name, density) is required");
  for (ConfigTable& m : materials) {
    Material mat;
    mat.name = m.required_text("name");
    mat.density = m.number("density", 0.0, Range::non_negative());
    mat.line = m.line_of("density");
    for (const Material& other : scene.materials)
      if (other.name == mat.name) m.error("name", fmt::format("\"{}\" names two materials", mat.name));
    scene.materials.push_back(mat);
    m.finish();
  }
  scene.laws = ContactLawTable(scene.materials.size());
  for (ConfigTable& t : root.tables("interactions")) {
    const std::vector<std::string> names = t.texts("between", 2);
    const std::uint32_t a = material_by_name(scene, t, "between", names[0]);
    const std::uint32_t b = material_by_name(scene, t, "between", names[1]);
    ContactLaw law;
    law.kn = t.required_number("kn", Range::positive());
    law.ks = t.number("ks", 0.0, Range::non_negative());
    law.eta_n = t.number("eta_n", 0.0, Range::non_negative());
    law.eta_s = t.number("eta_s", 0.0, Range::non_negative());
    law.mu = t.number("mu", 0.0, Range::non_negative());
    if (!scene.materials.empty()) scene.laws.set(a, b, law);
    t.finish();
  }
}

void read_grains(ConfigTable& root, Scene& scene) {
  std::size_t set_index = 0;
  for (ConfigTable& t : root.tables("grains")) {
    const std::string kind = t.required_text("kind", {"single", "lattice", "random", "csv"});
    const std::uint32_t material = scene.materials.empty() ? 0 : material_index(scene, t, "material");
    const double density = scene.materials.empty() ? 0.0 : scene.materials[material].density;
    if (!scene.materials.empty() && !(density > 0.0))
      t.error("material", fmt::format("material \"{}\" has density {:g} (materials[{}].density, line {}): grains need a "
                                      "density greater than 0",
                                      scene.materials[material].name, density, material, scene.materials[material].line));
    scene.grain_sources.push_back({scene.grains.size(), t.path(), t.line_of(kind == "single" ? "position" : "kind")});
    // Each generated set draws from its own stream, so adding a set does not move the others.
    Random rng(scene.seed * 1000003ull + set_index++);
    if (kind == "single") {
      const Vec2 p = t.required_vec2("position");
      const Vec2 v = t.vec2("velocity", {});
      const double spin = t.number("spin", 0.0);
      const double r = t.required_number("radius", Range::radius());
      scene.grains.add({p.x, p.y}, {v.x, v.y, spin}, r, density, material);
    } else if (kind == "csv") {
      const std::string file = t.required_text("file");
      if (!file.empty()) read_grain_csv(t, scene, scene.source.parent_path() / file, material);
    } else {
      RadiusSpec radius;
      radius.radius = t.required_number("radius", Range::radius());
      // A refused radius has been said; no grains of it are placed, nor their fit judged.
      const bool radius_ok = Range::radius().contains(radius.radius);
      radius.spread = t.number("radius_spread", 0.0, Range{0.0, 1.0, false});
      if (radius.spread >= 1.0) t.error("radius_spread", "must be below 1");
      if (kind == "lattice") {
        const std::string lattice = t.text("lattice", "square", {"square", "hex"});
        const Vec2 origin = t.required_vec2("origin");
        const double spacing = t.required_number("spacing", Range::positive());
        const auto nx = std::size_t(t.required_integer("nx", Range{0, 1e8, true}));
        const auto ny = std::size_t(t.required_integer("ny", Range{0, 1e8, true}));
        if (double(nx) * double(ny) > 1e8)
          t.error("ny", fmt::format("nx * ny is {:g} grains, must be at most 1e8", double(nx) * double(ny)));
        else if (radius_ok && spacing < 2.0 * radius.radius * (1.0 + radius.spread))
          t.error("spacing", fmt::format("is {:g} m, must be at least the largest diameter, {:g} m, or grains overlap",
                                         spacing, 2.0 * radius.radius * (1.0 + radius.spread)));
        add_lattice_grains(scene.grains, lattice == "hex" ? LatticeKind::hex : LatticeKind::square, origin, spacing, nx,
                           ny, radius, density, material, rng);
      } else {
        const std::vector<double> region = t.numbers("region", {});
        const auto count = std::size_t(t.required_integer("count", Range{0, 1e9, true}));
        const auto attempts = std::size_t(t.integer("max_attempts", 10000, Range{0, 1e9, true}));
        if (region.size() != 4 || !(region[2] > region[0]) || !(region[3] > region[1])) {
          t.error("region", "must be [x0, y0, x1, y1] with x1 > x0 and y1 > y0, in m");
          continue;
        }
        if (!radius_ok) continue;
        const double fill = double(count) * std::numbers::pi * radius.radius * radius.radius /
                            ((region[2] - region[0]) * (region[3] - region[1]));
        const std::size_t placed = add_random_grains(scene.grains, scene.walls, {region[0], region[1], region[2], region[3]},
                                                     count, radius, density, material, rng, attempts);
        if (placed == 0 && count > 0)
          t.error("count", fmt::format("is {}, but no grain of radius {:g} m (radius, line {}) fits in the region "
                                       "[{:g}, {:g}, {:g}, {:g}] m: enlarge the region or lower the radius",
                                       count, radius.radius, t.line_of("radius"), region[0], region[1], region[2],
                                       region[3]));
        else if (placed < count)
          t.error("count", fmt::format("is {}, but only {} grains fit in the region without overlap (area fraction asked "
                                       "{:.3f}; random placement jams near 0.55): enlarge the region or lower count",
                                       count, placed, fill));
      }
    }
    t.finish();
  }
}

void read_walls(ConfigTable& root, Scene& scene) {
  for (ConfigTable& t : root.tables("walls")) {
    Wall w;
    w.name = t.required_text("name");
    w.a = t.required_vec2("from");
    w.b = t.required_vec2("to");
    w.velocity = t.vec2("velocity", {});
    if (!scene.materials.empty()) w.material = material_index(scene, t, "material");
    if (length(w.b - w.a) <= 0.0)
      t.error("to", fmt::format("equals 'from' ([{:g}, {:g}]): a wall must have a length greater than 0", w.a.x, w.a.y));
    for (const Wall& other : scene.walls)
      if (other.name == w.name) t.error("name", fmt::format("\"{}\" names two walls", w.name));
    scene.wall_body.push_back(t.text("body", w.name));
    scene.walls.push_back(w);
    t.finish();
  }
}

void read_stages(ConfigTable& root, Scene& scene) {
  for (ConfigTable& t : root.tables("stages")) {
    Stage stage;
    stage.name = t.text("name", fmt::format("stage {}", scene.stages.size() + 1));
    stage.duration = t.required_number("duration", Range::positive());
    if (t.has("velocities"))
      if (auto v = t.table("velocities")) {
        for (const std::string& body : v->keys()) {
          stage.velocity[body] = v->vec2(body, {});
          if (std::find(scene.wall_body.begin(), scene.wall_body.end(), body) == scene.wall_body.end()) {
            const std::string near = closest_name(body, scene.wall_body);
            v->error(body, fmt::format("names the body \"{}\", which no wall belongs to{}", body,
                                       near.empty() ? "" : fmt::format(" (did you mean \"{}\"?)", near)));
          }
        }
        v->finish();
      }
    scene.stages.push_back(stage);
    t.finish();
  }
}

void read_record(ConfigTable& root, Scene& scene) {
  if (auto out = root.table("output")) {
    scene.record.interval = out->number("interval", scene.record.interval, Range::positive());
    scene.record.checkpoint_every =
        std::uint64_t(out->integer("checkpoint_every", std::int64_t(scene.record.checkpoint_every), Range::non_negative()));
    for (std::int64_t id : out->integers("track", {}, Range::non_negative())) {
      if (std::size_t(id) >= scene.grains.size())
        out->error("track", fmt::format("names grain {}, but the scene has {} grains (ids 0 to {})", id,
                                        scene.grains.size(), scene.grains.size() == 0 ? 0 : scene.grains.size() - 1));
      else
        scene.record.track.push_back(std::uint32_t(id));
    }
    out->finish();
  }
}

void check_scene(const Scene& scene, Diagnostics& d) {
  const std::string file = scene.source.string();
  // Overlaps among the grains as given: a hash grid over the largest diameter.
  const Grains& g = scene.grains;
  const GrainSource unknown{0, "grains", 0};
  auto source_of = [&](std::uint32_t i) -> const GrainSource& {
    const auto it = std::upper_bound(scene.grain_sources.begin(), scene.grain_sources.end(), std::size_t(i),
                                     [](std::size_t k, const GrainSource& s) { return k < s.first; });
    return it == scene.grain_sources.begin() ? unknown : *(it - 1);
  };
  // Grains need a mass: a material they are made of must have a density greater than 0.
  std::vector<bool> reported_material(scene.materials.size(), false);
  for (std::uint32_t m : g.material)
    if (m < scene.materials.size() && !(scene.materials[m].density > 0.0) && !reported_material[m]) {
      reported_material[m] = true;
      d.add({file, scene.materials[m].line, fmt::format("materials[{}].density", m),
             fmt::format("is {:g} for \"{}\", which grains are made of: must be greater than 0", scene.materials[m].density,
                         scene.materials[m].name)});
    }
  double r_max = 0.0;
  for (double r : g.radius) r_max = std::max(r_max, r);
  if (g.size() > 0) {
    const double cell = 2.0 * r_max;
    std::unordered_multimap<std::int64_t, std::uint32_t> grid;
    auto key = [&](std::int64_t cx, std::int64_t cy) { return (cx << 32) ^ (cy & 0xffffffff); };
    std::size_t reported = 0;
    for (std::uint32_t i = 0; i < g.size(); ++i) {
      const auto cx = std::int64_t(std::floor(g.pos[i].x / cell)), cy = std::int64_t(std::floor(g.pos[i].y / cell));
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          const auto range = grid.equal_range(key(cx + dx, cy + dy));
          for (auto it = range.first; it != range.second; ++it) {
            const std::uint32_t j = it->second;
            const double ex = g.pos[j].x - g.pos[i].x, ey = g.pos[j].y - g.pos[i].y;
            const double overlap = g.radius[i] + g.radius[j] - std::sqrt(ex * ex + ey * ey);
            if (overlap > 1e-9 * (g.radius[i] + g.radius[j]) && reported++ < 10) {
              // Named by the later grain's [[grains]] table, with the line of the other's.
              const GrainSource& a = source_of(j);
              const GrainSource& b = source_of(i);
              d.add({file, b.line, b.key,
                     fmt::format("grains {} ({}, line {}) and {} overlap by {:.3g} m, {:.3g} % of the smaller radius: "
                                 "grains given by hand must not overlap (limit 0 m)",
                                 j, a.key, a.line, i, overlap, 100.0 * overlap / std::min(g.radius[i], g.radius[j]))});
            }
          }
        }
      grid.emplace(key(cx, cy), i);
    }
  }
  // Every grain material must have a law with every grain material and every wall material.
  std::vector<std::size_t> grain_material(scene.materials.size(), 0);
  std::vector<bool> wall_material(scene.materials.size(), false);
  for (std::uint32_t m : g.material) ++grain_material[m];
  for (const Wall& w : scene.walls) wall_material[w.material] = true;
  for (std::size_t a = 0; a < scene.materials.size(); ++a)
    for (std::size_t b = a; b < scene.materials.size(); ++b) {
      const bool grains_meet = a == b ? grain_material[a] > 1 : grain_material[a] > 0 && grain_material[b] > 0;
      const bool needed = grains_meet || (grain_material[a] > 0 && wall_material[b]) ||
                          (grain_material[b] > 0 && wall_material[a]);
      if (needed && !scene.laws.has(a, b))
        d.add({file, 0, "interactions",
               fmt::format("no [[interactions]] table gives the contact law between \"{}\" and \"{}\"",
                           scene.materials[a].name, scene.materials[b].name)});
    }
}

}  // namespace shearbox
