#include "output/snapshot_state.hpp"

#include <stdexcept>

namespace shearbox {

void capture_snapshot(const World& world, SnapshotState& state) {
  const Grains& g = world.grains();
  state.time = world.time();
  state.surface.clear();
  // In id order, each grain into its place: the ids are 0 .. n - 1 (Grains::add numbers them).
  const std::size_t n = g.size();
  state.grains.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto id = std::size_t(g.id[i]);
    if (id >= n) throw std::logic_error("grain ids are not 0 .. n - 1");
    state.grains[id] = {g.id[i], g.tag[i], g.pos[i].x, g.pos[i].y, g.vel[i].vx, g.vel[i].vy, g.vel[i].w, g.radius[i]};
  }

  const ContactSet& pairs = world.pairs();
  state.pairs.clear();
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (!pairs.active[k]) continue;
    const Vec2 p = world.pair_point(k), f = world.pair_force(k);
    state.pairs.push_back({g.id[pairs.first[k]], g.id[pairs.second[k]], p.x, p.y, pairs.nx[k], pairs.ny[k], pairs.fn(k),
                           pairs.ft(k), f.x, f.y});
  }
  const ContactSet& walls = world.wall_contacts();
  state.walls.clear();
  for (std::size_t k = 0; k < walls.size(); ++k) {
    if (!walls.active[k]) continue;
    const Vec2 p = world.wall_contact_point(k), f = world.wall_contact_force(k);
    state.walls.push_back({g.id[walls.first[k]], std::int64_t{walls.second[k]}, p.x, p.y, walls.nx[k], walls.ny[k],
                           walls.fn(k), walls.ft(k), f.x, f.y});
  }
}

// The surface as two vectors of doubles (a pair is not a plain value for ByteWriter).
void save_snapshot_state(ByteWriter& out, const SnapshotState& state) {
  out.put(state.time);
  out.put_vector(state.grains);
  out.put_vector(state.pairs);
  out.put_vector(state.walls);
  std::vector<double> xs, ys;
  for (const auto& [x, y] : state.surface) xs.push_back(x), ys.push_back(y);
  out.put_vector(xs);
  out.put_vector(ys);
}

void load_snapshot_state(ByteReader& in, SnapshotState& state) {
  state.time = in.get<double>();
  in.get_vector(state.grains);
  in.get_vector(state.pairs);
  in.get_vector(state.walls);
  const std::vector<double> xs = in.get_vector<double>(), ys = in.get_vector<double>();
  if (xs.size() != ys.size()) throw std::runtime_error("a snapshot's surface columns differ in length");
  state.surface.clear();
  for (std::size_t k = 0; k < xs.size(); ++k) state.surface.emplace_back(xs[k], ys[k]);
}

}  // namespace shearbox
