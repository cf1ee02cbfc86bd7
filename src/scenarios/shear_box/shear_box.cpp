#include "scenarios/shear_box/shear_box.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <fmt/format.h>

#include "scene/generators.hpp"

namespace shearbox {

ShearBoxSpec read_shear_box(ConfigTable& t) {
  ShearBoxSpec s;
  s.width = t.number("width", s.width, Range::positive());
  s.shear_plane = t.number("shear_plane", s.shear_plane, Range::positive());
  s.height = t.number("height", s.height, Range::positive());
  s.lip_length = t.number("lip_length", s.lip_length, Range::positive());
  s.direction = t.text("direction", "+x", {"+x", "-x"}) == "-x" ? -1 : +1;
  s.grain_count = std::size_t(t.integer("grain_count", std::int64_t(s.grain_count), Range{0, 1e8, true}));
  s.radius = t.number("radius", s.radius, Range::radius());
  s.radius_spread = t.number("radius_spread", s.radius_spread, Range::between(0.0, 0.9));
  s.fill_top = t.number("fill_top", s.height, Range::positive());
  s.grain_material = t.text("grain_material", s.grain_material);
  s.wall_material = t.text("wall_material", s.wall_material);
  s.consolidation = t.number("consolidation", s.consolidation, Range::non_negative());
  s.shear_speed = t.number("shear_speed", s.shear_speed, Range::positive());
  s.shear_distance = t.number("shear_distance", s.shear_distance, Range::non_negative());
  s.layer_thickness = t.number("layer_thickness", s.layer_thickness, Range::positive());
  if (auto lid = t.table("lid")) {
    const std::string mode = lid->text("mode", "none", {"none", "stress", "height"});
    s.lid.mode = mode == "stress" ? LidSpec::Mode::stress : mode == "height" ? LidSpec::Mode::height : LidSpec::Mode::none;
    // A lid that loads needs its stress, above 0. Without one a stress would be unused: a stress
    // given with no mode is a lid forgotten, not a value to ignore.
    s.lid.normal_stress = s.lid.mode == LidSpec::Mode::none ? lid->number("normal_stress", 0.0, Range::non_negative())
                                                            : lid->required_number("normal_stress", Range::positive());
    if (s.lid.mode == LidSpec::Mode::none && s.lid.normal_stress > 0.0)
      lid->error("normal_stress", fmt::format("is {:g} Pa, but no lid loads the bed (shear_box.lid.mode is \"none\"): "
                                              "set mode = \"stress\" or \"height\", or leave the stress out",
                                              s.lid.normal_stress));
    s.lid.loading_time = lid->number("loading_time", s.lid.loading_time, Range::positive());
    s.lid.stiffness_number = lid->number("stiffness_number", s.lid.stiffness_number, Range::positive());
    s.lid.scale_stiffness = lid->boolean("scale_stiffness", s.lid.scale_stiffness);
    s.lid.servo_gain = lid->number("servo_gain", s.lid.servo_gain, Range{0.0, 1.0, true});
    s.lid.max_speed = lid->number("max_speed", s.lid.max_speed, Range::positive());
    lid->finish();
  }
  if (auto r = t.table("record")) {
    s.record_displacement = r->number("displacement_interval", s.record_displacement, Range::positive());
    s.record_time = r->number("time_interval", s.record_time, Range::positive());
    s.snapshot_at = r->numbers("snapshots_at", s.snapshot_at, Range::non_negative());
    s.snapshot_every = r->number("snapshot_every", s.snapshot_every, Range::positive());
    s.failure_halfwidth = r->number("failure_halfwidth", s.failure_halfwidth, Range::non_negative());
    s.failure_every = r->number("failure_every", s.failure_every, Range::positive());
    s.failure_window = r->number("failure_window", s.failure_window, Range::positive());
    s.fast_sample_every = std::size_t(r->integer("fast_sample_every", std::int64_t(s.fast_sample_every), Range{1, 1e6}));
    s.checkpoint_every =
        std::uint64_t(r->integer("checkpoint_every", std::int64_t(s.checkpoint_every), Range::non_negative()));
    r->finish();
  }
  // Relations between the dimensions.
  const double d = s.diameter() * (1.0 + s.radius_spread);
  if (s.shear_plane >= s.height)
    t.error("shear_plane", fmt::format("is {:g} m, must be below the box's height, {:g} m", s.shear_plane, s.height));
  if (s.width < 10.0 * d)
    t.error("width", fmt::format("is {:g} m, must be at least 10 of the largest grain diameters, {:g} m", s.width, 10.0 * d));
  if (s.shear_distance >= s.lip_length)
    t.error("shear_distance", fmt::format("is {:g} m, must be below lip_length, {:g} m, or grains escape under the lips",
                                          s.shear_distance, s.lip_length));
  if (s.fill_top > s.height)
    t.error("fill_top", fmt::format("is {:g} m, must be at most the box's height, {:g} m", s.fill_top, s.height));
  const double area = s.width * s.fill_top;
  const double grain_area = double(s.grain_count) * std::numbers::pi * s.radius * s.radius * (1.0 + s.radius_spread * s.radius_spread / 3.0);
  if (grain_area > 0.5 * area)
    t.error("grain_count", fmt::format("is {}: the grains would cover {:.2f} of the {:g} m x {:g} m fill region, more than "
                                       "the 0.5 that random placement reaches (jamming near 0.55); lower it or enlarge the box",
                                       s.grain_count, grain_area / area, s.width, s.fill_top));
  return s;
}

ShearBoxWalls build_shear_box(const ShearBoxSpec& s, Scene& scene, ConfigTable& table) {
  // Both names were checked by load_shear_box().
  const std::uint32_t wall_mat = find_material(scene, s.wall_material).value_or(0);
  const std::uint32_t grain_mat = find_material(scene, s.grain_material).value_or(0);
  auto add = [&](const char* name, Vec2 a, Vec2 b, const char* body) {
    scene.walls.push_back(Wall{.name = name, .a = a, .b = b, .material = wall_mat});
    scene.wall_body.push_back(body);
    return scene.walls.size() - 1;
  };
  const double W = s.width, P = s.shear_plane, H = s.height, L = s.lip_length;
  ShearBoxWalls w{};
  w.floor = add("lower_floor", {0, 0}, {W, 0}, "lower_box");
  w.lower_left = add("lower_left", {0, 0}, {0, P}, "lower_box");
  w.lower_right = add("lower_right", {W, 0}, {W, P}, "lower_box");
  // The lower box's lip trails it (covers the strip opening under the upper box's trailing
  // wall); the upper box's lip leads (covers the lower box's part that slides out).
  if (s.direction > 0) {
    w.lower_lip = add("lower_lip", {0, P}, {-L, P}, "lower_box");
    w.upper_lip = add("upper_lip", {W, P}, {W + L, P}, "upper_box");
  } else {
    w.lower_lip = add("lower_lip", {W, P}, {W + L, P}, "lower_box");
    w.upper_lip = add("upper_lip", {0, P}, {-L, P}, "upper_box");
  }
  w.upper_left = add("upper_left", {0, P}, {0, H}, "upper_box");
  w.upper_right = add("upper_right", {W, P}, {W, H}, "upper_box");
  // The lid waits at the top of the box; the run lowers it onto the bed after consolidation.
  if (s.lid.mode != LidSpec::Mode::none) w.lid = add("lid", {0, H}, {W, H}, "lid");

  if (!scene.materials.empty()) {
    Random rng(scene.seed);
    const double density = scene.materials[grain_mat].density;
    const std::size_t placed = add_random_grains(scene.grains, scene.walls, {0.0, 0.0, W, s.fill_top}, s.grain_count,
                                                 {s.radius, s.radius_spread}, density, grain_mat, rng);
    if (placed < s.grain_count)
      table.error("grain_count", fmt::format("is {}, but only {} grains could be placed at random without overlap", s.grain_count, placed));
  }
  scene.stages.push_back(Stage{kConsolidationStage, s.consolidation, {}});
  if (s.lid.mode != LidSpec::Mode::none) scene.stages.push_back(Stage{kLoadingStage, s.lid.loading_time, {}});
  if (s.shear_distance > 0.0)
    scene.stages.push_back(Stage{kShearStage, s.shear_distance / s.shear_speed, {{"lower_box", {s.direction * s.shear_speed, 0.0}}}});
  return w;
}

double softest_contact(const Scene& scene) {
  double kn = INFINITY;
  for (std::size_t a = 0; a < scene.materials.size(); ++a)
    for (std::size_t b = 0; b < scene.materials.size(); ++b)
      if (scene.laws.has(a, b) && scene.laws.get(a, b).kn > 0.0) kn = std::min(kn, scene.laws.get(a, b).kn);
  return kn;
}

void scale_for_load(ShearBoxSpec& spec, Scene& scene) {
  // A stress sigma overlaps grains by about sigma L / kn of their diameter (L = 1 m deep): keep
  // kn/(sigma L) >= stiffness_number by one factor on every stiffness, the dashpots by its square
  // root (same damping ratios) and the step by its inverse square root (same omega dt).
  const double kn_min = softest_contact(scene);
  const double factor = std::max(1.0, spec.lid.stiffness_number * spec.lid.normal_stress * 1.0 / kn_min);
  spec.lid.stiffness_scale = factor;
  if (factor == 1.0) return;
  for (std::size_t a = 0; a < scene.materials.size(); ++a)
    for (std::size_t b = a; b < scene.materials.size(); ++b)
      if (scene.laws.has(a, b)) {
        ContactLaw law = scene.laws.get(a, b);
        law.kn *= factor;
        law.ks *= factor;
        law.eta_n *= std::sqrt(factor);
        law.eta_s *= std::sqrt(factor);
        scene.laws.set(a, b, law);
      }
  scene.settings.dt /= std::sqrt(factor);
}

void print_warnings(const ShearBoxScene& box) {
  for (const std::string& w : box.warnings) std::fprintf(stderr, "%s\n", w.c_str());
}

}  // namespace shearbox
