#include "scenarios/shear_box/shear_box_probes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "measure/free_surface.hpp"
#include "measure/love_weber.hpp"
#include "measure/porosity.hpp"
#include "measure/velocity_profile.hpp"

namespace shearbox {

std::vector<std::pair<double, double>> surface_profile(const World& world, const ShearBoxSpec& spec) {
  std::vector<std::pair<double, double>> out;
  for (const SurfacePoint& p : free_surface(world, 0.0, spec.width, spec.diameter()))
    if (std::isfinite(p.y)) out.emplace_back(p.x, p.y);
  return out;
}

ShearBoxProbes::ShearBoxProbes(const ShearBoxSpec& spec, const ShearBoxWalls& walls, const World& world)
    : spec_(spec), walls_(walls), budget_(world) {
  for (const Wall& w : world.walls()) wall_names_.push_back(w.name);
  interval_.wall_force.assign(world.walls().size(), {});
  upper_.assign(world.grains().size(), 0);
  const Grains& g = world.grains();
  for (std::size_t i = 0; i < g.size(); ++i) upper_[g.id[i]] = g.pos[i].y > spec_.shear_plane;
  interval_.momentum_start = upper_momentum(world);
  budget_.begin_stage(world, kConsolidationStage);
}

void ShearBoxProbes::save(ByteWriter& out) const {
  const Interval& in = interval_;
  out.put(in.steps);
  for (double d : {in.shear_force, in.sum_upper, in.sum_lower, in.kinetic, in.plane, in.left, in.right, in.lips, in.flux,
                   in.plane_y, in.upper_box_x, in.lid_y_force, in.fast_p95, in.fast_centroid.x, in.fast_centroid.y,
                   in.momentum_start})
    out.put(d);
  out.put_vector(in.wall_force);
  out.put(in.crossed_down);
  out.put(in.crossed_up);
  budget_.save(out);
  out.put_vector(upper_);
  for (double d : {upper_window_.x0, upper_window_.y0, upper_window_.x1, upper_window_.y1}) out.put(d);
  out.put(shearing_);
  for (double d : {interval_start_time_, last_upper_sum_, last_fast_.p95, last_fast_.centroid.x, last_fast_.centroid.y,
                   balance_abs_residual_, balance_abs_terms_, lid_start_y_})
    out.put(d);
  out.put(last_stresses_);
}

void ShearBoxProbes::load(ByteReader& in) {
  Interval& v = interval_;
  v.steps = in.get<std::uint64_t>();
  for (double* d : {&v.shear_force, &v.sum_upper, &v.sum_lower, &v.kinetic, &v.plane, &v.left, &v.right, &v.lips, &v.flux,
                    &v.plane_y, &v.upper_box_x, &v.lid_y_force, &v.fast_p95, &v.fast_centroid.x, &v.fast_centroid.y,
                    &v.momentum_start})
    *d = in.get<double>();
  std::vector<Vec2> wall_force = in.get_vector<Vec2>();
  if (wall_force.size() != v.wall_force.size()) throw std::runtime_error("the probes' wall count differs");
  v.wall_force = std::move(wall_force);
  v.crossed_down = in.get<std::int64_t>();
  v.crossed_up = in.get<std::int64_t>();
  budget_.load(in);
  std::vector<std::uint8_t> upper = in.get_vector<std::uint8_t>();
  if (upper.size() != upper_.size()) throw std::runtime_error("the probes' grain count differs");
  upper_ = std::move(upper);
  for (double* d : {&upper_window_.x0, &upper_window_.y0, &upper_window_.x1, &upper_window_.y1}) *d = in.get<double>();
  shearing_ = in.get_bool();
  for (double* d : {&interval_start_time_, &last_upper_sum_, &last_fast_.p95, &last_fast_.centroid.x,
                    &last_fast_.centroid.y, &balance_abs_residual_, &balance_abs_terms_, &lid_start_y_})
    *d = in.get<double>();
  last_stresses_ = in.get<Stresses>();
}

std::vector<std::string> ShearBoxProbes::columns() const {
  std::vector<std::string> c{"time_s", "stage", "shear_displacement_mm", "shear_force_N_per_m",
                             "contact_force_sum_upper_N_per_m", "contact_force_sum_lower_N_per_m", "contacts_upper",
                             "contacts_lower"};
  for (const std::string& w : wall_names_)
    for (const char* s : {"_fx_N_per_m", "_fy_N_per_m", "_contacts"}) c.push_back("wall_" + w + s);
  for (const char* s : {"porosity_upper", "porosity_upper_moving", "porosity_lower", "kinetic_energy_J_per_m",
                        "balance_plane_fx_N_per_m", "balance_left_wall_fx_N_per_m", "balance_right_wall_fx_N_per_m",
                        "balance_lips_fx_N_per_m", "balance_flux_fx_N_per_m", "balance_momentum_rate_fx_N_per_m",
                        "balance_residual_fx_N_per_m", "stress_xx_Pa", "stress_xy_Pa", "stress_yx_Pa", "stress_yy_Pa",
                        "fabric_xx", "fabric_xy", "fabric_yy"})
    c.push_back(s);
  const std::vector<std::string> energy = energy_budget_columns();
  c.insert(c.end(), energy.begin() + 1, energy.end());  // without its time_s
  for (const char* s : {"inertial_number", "shear_zone_width_m", "fast_speed_p95_m_per_s", "fast_centroid_x_m",
                        "fast_centroid_y_m", "crossed_down", "crossed_up", "lid_y_m", "lid_displacement_m", "lid_force_N_per_m",
                        "lid_stress_Pa", "shear_stress_wall_Pa", "shear_stress_upper_box_Pa", "shear_stress_plane_Pa",
                        "normal_stress_plane_Pa"})
    c.push_back(s);
  return c;
}

double ShearBoxProbes::upper_momentum(const World& world) const {
  const Grains& g = world.grains();
  double p = 0.0;
  for (std::size_t i = 0; i < g.size(); ++i)
    if (upper_[g.id[i]]) p += g.vel[i].vx / g.inverse[i].mass;
  return p;
}

void ShearBoxProbes::begin_shear(const World& world) {
  budget_.end_stage(world);
  budget_.begin_stage(world, kShearStage);
  shearing_ = true;
  if (walls_.lid != SIZE_MAX) lid_start_y_ = world.walls()[walls_.lid].a.y;
  const double d = spec_.diameter();
  upper_window_ = {2.0 * d, spec_.shear_plane, spec_.width - 2.0 * d, std::max(spec_.shear_plane, lowest_surface(world) - 2.0 * d)};
}

double ShearBoxProbes::lowest_surface(const World& world) const {
  const double d = spec_.diameter();
  double lowest = spec_.height;
  for (const SurfacePoint& p : free_surface(world, 0.0, spec_.width, d))
    if (std::isfinite(p.y) && p.x > 2.0 * d && p.x < spec_.width - 2.0 * d) lowest = std::min(lowest, p.y);
  return lowest;
}

// The sums of the pairs, the wall contacts and the grains are taken in the engine's parts (its two
// regions and the pairs joining them), each on the thread whose core holds that part after the
// step, and added in part order (after_step): the same bits on one thread or two. (A scan of all
// the grains on one thread would pull the other core's lines across every step.)
void ShearBoxProbes::sum_part(const World& world, int thread, bool team) {
  if (!team) {
    parts_ = {};
    sum_pairs(world, 0), sum_walls(world, 0), sum_pairs(world, 1), sum_walls(world, 1), sum_pairs(world, 2);
    sum_grains(world, 0), sum_grains(world, 1);
    return;
  }
  parts_[std::size_t(thread)] = {};
  const bool joining = thread == world.joining_thread();
  if (joining) parts_[2] = {};
  sum_pairs(world, thread);
  sum_walls(world, thread);
  if (joining) sum_pairs(world, 2);
  part_barrier_.wait(thread);  // every pair and wall contact has read the membership of the step's start
  sum_grains(world, thread);
}

void ShearBoxProbes::sum_pairs(const World& world, int group) {
  Part p = parts_[std::size_t(group)];  // a local copy: the sums stay in registers
  const Grains& g = world.grains();
  const ContactSet& pairs = world.pairs();
  const double plane = spec_.shear_plane;
  const auto [begin, end] = world.group_pairs(group);
  for (std::size_t k = begin; k < end; ++k) {
    if (!pairs.active[k]) continue;
    // Contact forces are far from overflow: std::hypot's care for it cost a tenth of a step here.
    const double fn = pairs.fn(k), ft = pairs.ft(k), f = std::sqrt(fn * fn + ft * ft);
    (world.pair_point(k).y > plane ? p.sum_upper : p.sum_lower) += f;
    // The upper bed's momentum balance: membership as the step began (the forces' step).
    const bool up_i = upper_[g.id[pairs.first[k]]], up_j = upper_[g.id[pairs.second[k]]];
    if (up_i != up_j) {
      const Vec2 f_on_upper = (up_i ? 1.0 : -1.0) * world.pair_force(k);
      p.plane += f_on_upper.x;
      p.plane_y += f_on_upper.y;
    }
  }
  parts_[std::size_t(group)] = p;
}

// The upper bed's wall contacts, before the grains' membership is updated, as for the pairs.
void ShearBoxProbes::sum_walls(const World& world, int region) {
  Part p = parts_[std::size_t(region)];  // a local copy: the sums stay in registers
  const Grains& g = world.grains();
  const ContactSet& wc = world.wall_contacts();
  const auto [begin, end] = world.region_walls(region);
  for (std::size_t k = begin; k < end; ++k) {
    if (!wc.active[k] || !upper_[g.id[wc.first[k]]]) continue;
    const double fx = world.wall_contact_force(k).x;
    const std::size_t w = wc.second[k];
    if (w == walls_.upper_left) p.left += fx;
    else if (w == walls_.upper_right) p.right += fx;
    else p.lips += fx;
  }
  parts_[std::size_t(region)] = p;
}

// Grains crossing the plane carry their momentum across it.
void ShearBoxProbes::sum_grains(const World& world, int region) {
  Part p = parts_[std::size_t(region)];  // a local copy: the sums stay in registers
  const Grains& g = world.grains();
  const double plane = spec_.shear_plane;
  const double dt = world.dt();
  const auto [begin, end] = world.region_grains(region);
  for (std::size_t i = begin; i < end; ++i) {
    p.kinetic += g.kinetic_energy(i);
    const bool now = g.pos[i].y > plane;
    std::uint8_t& was = upper_[g.id[i]];
    if (now == bool(was)) continue;
    p.flux += (now ? 1.0 : -1.0) * g.vel[i].vx / g.inverse[i].mass / dt;
    (now ? p.crossed_up : p.crossed_down) += 1;
    was = now;
  }
  parts_[std::size_t(region)] = p;
}

void ShearBoxProbes::after_step(const World& world) {
  Interval& in = interval_;
  ++in.steps;
  const Walls& walls = world.walls();
  in.shear_force += spec_.direction > 0 ? walls[walls_.upper_right].force.x : -walls[walls_.upper_left].force.x;
  for (std::size_t w = 0; w < walls.size(); ++w) in.wall_force[w] = in.wall_force[w] + walls[w].force;
  // The upper box holds the lid horizontally: its reaction is the box's.
  for (std::size_t w : {walls_.upper_left, walls_.upper_right, walls_.upper_lip, walls_.lid})
    if (w != SIZE_MAX) in.upper_box_x += walls[w].force.x;
  if (walls_.lid != SIZE_MAX) in.lid_y_force += walls[walls_.lid].force.y;
  for (const Part& p : parts_) {
    in.sum_upper += p.sum_upper;
    in.sum_lower += p.sum_lower;
    in.plane += p.plane;
    in.plane_y += p.plane_y;
    in.flux += p.flux;
    in.kinetic += p.kinetic;
    in.left += p.left;
    in.right += p.right;
    in.lips += p.lips;
    in.crossed_up += p.crossed_up;
    in.crossed_down += p.crossed_down;
  }
  if (world.step_count() % spec_.fast_sample_every == 0) sample_fast_grains(world);
}

void ShearBoxProbes::sample_fast_grains(const World& world) {
  const Grains& g = world.grains();
  std::vector<std::pair<double, std::size_t>> speed;
  for (std::size_t i = 0; i < g.size(); ++i)
    if (g.pos[i].y > spec_.shear_plane && g.pos[i].x > 0.0 && g.pos[i].x < spec_.width)
      speed.emplace_back(std::hypot(g.vel[i].vx, g.vel[i].vy), i);
  if (speed.size() < 20) return;
  const std::size_t top = std::max<std::size_t>(1, speed.size() / 20);  // the fastest 5 %
  std::nth_element(speed.begin(), speed.end() - std::ptrdiff_t(top), speed.end());
  const double p95 = (speed.end() - std::ptrdiff_t(top))->first;
  if (p95 <= interval_.fast_p95) return;
  interval_.fast_p95 = p95;
  Vec2 c{};
  for (auto it = speed.end() - std::ptrdiff_t(top); it != speed.end(); ++it)
    c = c + Vec2{g.pos[it->second].x / double(top), g.pos[it->second].y / double(top)};
  interval_.fast_centroid = c;
}

double ShearBoxProbes::inertial_number(const World& world, double& zone_width) const {
  zone_width = 0.0;
  if (!shearing_) return 0.0;
  // Mean vx in bands one diameter high over the middle of the box (2 d from the walls), from the
  // floor to the top of the upper window; the zone is where vx goes from 10 % to 90 % of the
  // box's speed. The pressure at the plane is the upper bed's weight and the lid's load over the
  // width.
  const double d = spec_.diameter(), v = spec_.direction * spec_.shear_speed;
  const auto profile = velocity_profile(world.grains(), 2.0 * d, spec_.width - 2.0 * d, 0.0, upper_window_.y1, d);
  zone_width = std::max(shear_zone_width(profile, v, 0.0), d);
  const Grains& g = world.grains();
  double weight = 0.0, mass = 0.0, area = 0.0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    mass += 1.0 / g.inverse[i].mass;
    area += std::numbers::pi * g.radius[i] * g.radius[i];
    if (g.pos[i].y > spec_.shear_plane) weight += std::abs(world.settings().gravity.y) / g.inverse[i].mass;
  }
  const double lid = walls_.lid != SIZE_MAX ? std::max(0.0, world.walls()[walls_.lid].force.y) : 0.0;
  const double pressure = (weight + lid) / spec_.width, density = mass / area;
  if (pressure <= 0.0) return 0.0;
  return std::abs(v) / zone_width * d * std::sqrt(density / pressure);
}

std::vector<CsvValue> ShearBoxProbes::row(const World& world, const std::string& stage, double shear_displacement) {
  Interval& in = interval_;
  const double n = in.steps ? double(in.steps) : 1.0;
  const double elapsed = world.time() - interval_start_time_;
  const double momentum_now = upper_momentum(world);
  const double rate = elapsed > 0.0 ? (momentum_now - in.momentum_start) / elapsed : 0.0;
  const double plane = in.plane / n, left = in.left / n, right = in.right / n, lips = in.lips / n, flux = in.flux / n;
  const double residual = rate - (plane + left + right + lips + flux);
  if (shearing_) {
    balance_abs_residual_ += std::abs(residual);
    balance_abs_terms_ += std::abs(plane) + std::abs(left) + std::abs(right) + std::abs(lips) + std::abs(flux) + std::abs(rate);
  }

  const Grains& g = world.grains();
  const ContactSet& pairs = world.pairs();
  std::int64_t contacts_upper = 0, contacts_lower = 0;
  for (std::size_t k = 0; k < pairs.size(); ++k)
    if (pairs.active[k]) ++(world.pair_point(k).y > spec_.shear_plane ? contacts_upper : contacts_lower);
  std::vector<std::int64_t> wall_contacts(world.walls().size(), 0);
  for (std::size_t k = 0; k < world.wall_contacts().size(); ++k)
    if (world.wall_contacts().active[k]) ++wall_contacts[world.wall_contacts().second[k]];

  const double d = spec_.diameter();
  const Wall& lower_left = world.walls()[walls_.lower_left];
  const Wall& lower_right = world.walls()[walls_.lower_right];
  const Rect lower_window{lower_left.a.x + 2.0 * d, 2.0 * d, lower_right.a.x - 2.0 * d, spec_.shear_plane};
  double porosity_upper = 0.0, porosity_moving = 0.0;
  Tensor2 stress{}, fab{};
  if (shearing_ && upper_window_.y1 > upper_window_.y0) {
    porosity_upper = porosity(g, upper_window_);
    stress = love_weber_stress(world, upper_window_);
    fab = fabric(world, upper_window_);
    const Rect moving{upper_window_.x0, spec_.shear_plane, upper_window_.x1,
                      std::max(spec_.shear_plane + d, lowest_surface(world) - 2.0 * d)};
    porosity_moving = porosity(g, moving);
  }
  double zone_width = 0.0;
  const double inertial = inertial_number(world, zone_width);

  std::vector<CsvValue> r{world.time(), stage, shear_displacement * 1e3, in.shear_force / n, in.sum_upper / n, in.sum_lower / n,
                          contacts_upper, contacts_lower};
  for (std::size_t w = 0; w < world.walls().size(); ++w) {
    r.emplace_back(in.wall_force[w].x / n);
    r.emplace_back(in.wall_force[w].y / n);
    r.emplace_back(wall_contacts[w]);
  }
  for (double v : {porosity_upper, porosity_moving, porosity(g, lower_window), in.kinetic / n, plane, left, right, lips, flux,
                   rate, residual, stress.xx, stress.xy, stress.yx, stress.yy, fab.xx, fab.xy, fab.yy})
    r.emplace_back(v);
  const std::vector<CsvValue> energy = budget_.row(world);
  r.insert(r.end(), energy.begin() + 1, energy.end());
  for (double v : {inertial, zone_width, in.fast_p95, in.fast_centroid.x, in.fast_centroid.y}) r.emplace_back(v);
  r.emplace_back(in.crossed_down);
  r.emplace_back(in.crossed_up);
  const double W = spec_.width, dir = spec_.direction;
  Stresses& st = last_stresses_;
  const double lid_y = walls_.lid != SIZE_MAX ? world.walls()[walls_.lid].a.y : 0.0;
  st.lid_displacement = walls_.lid != SIZE_MAX && shearing_ ? lid_y - lid_start_y_ : 0.0;
  st.lid = in.lid_y_force / n / W;
  st.wall = in.shear_force / n / W;
  st.upper_box = dir * in.upper_box_x / n / W;
  st.plane = dir * plane / W;
  st.normal_plane = in.plane_y / n / W;
  st.inertial = inertial;
  for (double v : {lid_y, st.lid_displacement, in.lid_y_force / n, st.lid, st.wall, st.upper_box, st.plane, st.normal_plane})
    r.emplace_back(v);

  last_upper_sum_ = in.sum_upper / n;
  last_fast_ = {in.fast_p95, in.fast_centroid};
  interval_ = Interval{};
  interval_.wall_force.assign(world.walls().size(), {});
  interval_.momentum_start = momentum_now;
  interval_start_time_ = world.time();
  return r;
}

}  // namespace shearbox
