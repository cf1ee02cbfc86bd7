#include "engine/world_state.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace shearbox {

struct WorldStateAccess {
  static void save(ByteWriter& out, const World& w);
  static void load(ByteReader& in, World& w);
};

namespace {

void put(ByteWriter& out, Vec2 v) {
  out.put(v.x);
  out.put(v.y);
}
Vec2 get_vec2(ByteReader& in) {
  const double x = in.get<double>();
  return {x, in.get<double>()};
}

void put(ByteWriter& out, const ContactSet& s) {
  s.for_each_array([&](const auto& v) { out.put_vector(v); });
}
void get(ByteReader& in, ContactSet& s) {
  s.for_each_array([&](auto& v) { in.get_vector(v); });
  s.for_each_array([&](const auto& v) {
    if (v.size() != s.size()) throw std::runtime_error("checkpoint: contact set arrays differ in length");
  });
}

void put(ByteWriter& out, const Grains& g) {
  out.put(std::uint64_t(g.size()));
  for (const Position& p : g.pos) out.put(p.x), out.put(p.y);
  for (const Velocity& v : g.vel) out.put(v.vx), out.put(v.vy), out.put(v.w);
  out.put_vector(g.angle);
  out.put_vector(g.radius);
  for (const InverseMass& q : g.inverse) out.put(q.mass), out.put(q.inertia);
  out.put_vector(g.material);
  out.put_vector(g.id);
  out.put_vector(g.tag);
}
void get(ByteReader& in, Grains& g) {
  const auto n = std::size_t(in.get<std::uint64_t>());
  g.pos.resize(n);
  g.vel.resize(n);
  for (Position& p : g.pos) p.x = in.get<double>(), p.y = in.get<double>();
  for (Velocity& v : g.vel) v.vx = in.get<double>(), v.vy = in.get<double>(), v.w = in.get<double>();
  in.get_vector(g.angle);
  in.get_vector(g.radius);
  g.inverse.resize(n);
  for (InverseMass& q : g.inverse) q.mass = in.get<double>(), q.inertia = in.get<double>();
  in.get_vector(g.material);
  in.get_vector(g.id);
  in.get_vector(g.tag);
  for (std::size_t m : {g.angle.size(), g.radius.size(), g.material.size(),
                        g.id.size(), g.tag.size()})
    if (m != n) throw std::runtime_error("checkpoint: grain arrays differ in length");
}

}  // namespace

void WorldStateAccess::save(ByteWriter& out, const World& w) {
  put(out, w.grains_);
  out.put(std::uint64_t(w.walls_.size()));
  for (const Wall& wall : w.walls_) {
    out.put(wall.name);
    put(out, wall.a);
    put(out, wall.b);
    put(out, wall.velocity);
    out.put(wall.material);
    put(out, wall.force);
    out.put(wall.torque);
    put(out, wall.displacement);
  }
  put(out, w.pairs_);
  put(out, w.wall_contacts_);
  out.put_vector(w.colouring_.pair_offsets);
  out.put_vector(w.colouring_.wall_offsets);
  out.put_vector(w.colouring_.wall_order);
  for (std::uint32_t g : w.colouring_.group_begin) out.put(g);
  out.put(w.colouring_.split);
  for (const std::vector<std::uint32_t>& starts : w.colouring_.tile_starts) out.put_vector(starts);
  const SweepOrder::State order = w.sweep_order_.state();
  out.put(order.cost[0]), out.put(order.cost[1]);
  out.put(std::int32_t(order.since_tried)), out.put(std::uint8_t(order.last)), out.put(std::uint8_t(order.second));
  const NeighborList::State ns = w.neighbors_.state();
  out.put(std::uint64_t(ns.grain_ref.size()));
  for (const Position& p : ns.grain_ref) out.put(p.x), out.put(p.y);
  out.put(std::uint64_t(ns.wall_ref.size()));
  for (const Vec2& v : ns.wall_ref) put(out, v);
  out.put(ns.rebuilds);
  out.put(ns.skin);
  out.put(ns.widest_skin);
  out.put(ns.built_at);
  const EnergyLedger& l = w.ledger_;
  for (double d : {l.wall_work, l.dissipated_normal, l.dissipated_tangential, l.dissipated_slip, l.lost_at_opening})
    out.put(d);
  const SolverStats& s = w.stats_;
  out.put(s.steps);
  out.put(s.sweeps);
  out.put(s.last_sweeps);
  out.put(s.max_sweeps_used);
  out.put(s.unconverged_steps);
  out.put(s.last_residual);
  out.put(w.time_);
  out.put(w.step_count_);
  out.put(w.force_rebuild_);
  // The extrapolated warm start's memory of the step before, so that a resumed run's next step
  // starts its sweeps where the uninterrupted run's would.
  out.put_vector(w.dash_before_n_);
  out.put_vector(w.dash_before_t_);
  out.put(w.dash_before_step_);
}

void WorldStateAccess::load(ByteReader& in, World& w) {
  get(in, w.grains_);
  const auto walls = std::size_t(in.get<std::uint64_t>());
  if (walls != w.walls_.size())
    throw std::runtime_error("checkpoint holds " + std::to_string(walls) + " walls, the configuration " +
                             std::to_string(w.walls_.size()));
  for (Wall& wall : w.walls_) {
    const std::string name = in.get_string();
    if (name != wall.name)
      throw std::runtime_error("checkpoint names wall \"" + name + "\" where the configuration has \"" + wall.name + "\"");
    wall.a = get_vec2(in);
    wall.b = get_vec2(in);
    wall.velocity = get_vec2(in);
    wall.material = in.get<std::uint32_t>();
    wall.force = get_vec2(in);
    wall.torque = in.get<double>();
    wall.displacement = get_vec2(in);
  }
  get(in, w.pairs_);
  get(in, w.wall_contacts_);
  in.get_vector(w.colouring_.pair_offsets);
  in.get_vector(w.colouring_.wall_offsets);
  in.get_vector(w.colouring_.wall_order);
  for (std::uint32_t& g : w.colouring_.group_begin) g = in.get<std::uint32_t>();
  w.colouring_.split = in.get<std::uint32_t>();
  for (std::size_t r = 0; r < 2; ++r) {
    std::vector<std::uint32_t>& starts = w.colouring_.tile_starts[r];
    in.get_vector(starts);
    const std::uint32_t begin = w.colouring_.group_begin[r], end = w.colouring_.group_begin[r + 1];
    const bool no_list = starts.empty() && begin == end;  // not built yet
    if (!no_list && (starts.empty() || starts.front() < begin || starts.back() != end ||
                     !std::is_sorted(starts.begin(), starts.end())))
      throw std::runtime_error("checkpoint: a region's tiles do not cover its colours");
  }
  SweepOrder::State order;
  order.cost[0] = in.get<double>(), order.cost[1] = in.get<double>();
  order.since_tried = in.get<std::int32_t>();
  order.last = in.get<std::uint8_t>() != 0, order.second = in.get<std::uint8_t>() != 0;
  w.sweep_order_.restore(order);
  NeighborList::State ns;
  ns.grain_ref.resize(std::size_t(in.get<std::uint64_t>()));
  for (Position& p : ns.grain_ref) p.x = in.get<double>(), p.y = in.get<double>();
  ns.wall_ref.resize(std::size_t(in.get<std::uint64_t>()));
  for (Vec2& v : ns.wall_ref) v = get_vec2(in);
  ns.rebuilds = in.get<std::uint64_t>();
  ns.skin = in.get<double>();
  ns.widest_skin = in.get<double>();
  ns.built_at = in.get<std::uint64_t>();
  w.neighbors_.restore(std::move(ns));
  EnergyLedger& l = w.ledger_;
  for (double* d : {&l.wall_work, &l.dissipated_normal, &l.dissipated_tangential, &l.dissipated_slip, &l.lost_at_opening})
    *d = in.get<double>();
  SolverStats& s = w.stats_;
  s.steps = in.get<std::uint64_t>();
  s.sweeps = in.get<std::uint64_t>();
  s.last_sweeps = in.get<int>();
  s.max_sweeps_used = in.get<int>();
  s.unconverged_steps = in.get<std::uint64_t>();
  s.last_residual = in.get<double>();
  w.time_ = in.get<double>();
  w.step_count_ = in.get<std::uint64_t>();
  w.force_rebuild_ = in.get_bool();
  w.moves_measured_ = false;
  in.get_vector(w.dash_before_n_);
  in.get_vector(w.dash_before_t_);
  w.dash_before_step_ = in.get<std::uint64_t>();
  if (w.dash_before_t_.size() != w.dash_before_n_.size() ||
      (w.dash_before_step_ != World::kNoStep && w.dash_before_n_.size() != w.pairs_.size()))
    throw std::runtime_error("checkpoint: the kept dashpot forces' arrays differ in length from the pairs'");
}

void save_world_state(ByteWriter& out, const World& world) {
  if (!world.step_complete())
    throw std::logic_error("save_world_state: the last step's finish is pending (call World::complete_step first)");
  WorldStateAccess::save(out, world);
}
void load_world_state(ByteReader& in, World& world) { WorldStateAccess::load(in, world); }

}  // namespace shearbox
