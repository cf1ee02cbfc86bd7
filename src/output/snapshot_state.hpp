#pragma once
// What a snapshot shows (docs/outputs.md, "Snapshot files"), copied out of a World: every grain in
// id order and every contact in contact, with the values the files give. For the paper's box
// about 0.7 MB, half of what a copy of the World took (with its neighbour lists, colouring and
// step arrays): the failure tracker keeps dozens (the paper run's peak memory 97 -> 54 MB). And
// the two threads that format one snapshot read a state that no step changes.
#include <cstdint>
#include <utility>
#include <vector>

#include "engine/byte_stream.hpp"
#include "engine/world.hpp"

namespace shearbox {

// (x, surface y) per column, m.
using SurfaceProfile = std::vector<std::pair<double, double>>;

struct SnapshotState {
  struct Grain {
    std::int64_t id = 0, layer = 0;  // layer: grains.tag
    double x = 0, y = 0, vx = 0, vy = 0, spin = 0, radius = 0;
  };
  // i and j are grain ids (j the wall's index for a wall contact); the point, normal and force
  // are World::pair_point, the unit normal and World::pair_force (the force on grain i).
  struct Contact {
    std::int64_t i = 0, j = 0;
    double x = 0, y = 0, nx = 0, ny = 0, fn = 0, ft = 0, fx = 0, fy = 0;
  };
  double time = 0.0;  // s
  std::vector<Grain> grains;  // grains[id]: the ids are 0 .. n - 1
  std::vector<Contact> pairs, walls;
  SurfaceProfile surface;  // the free surface: the scenario's to fill in, if it has one
};

// Replaces `state` with the world's, reusing its memory; the surface is left empty.
void capture_snapshot(const World& world, SnapshotState& state);

// Checkpoints (scenarios/checkpoint.hpp).
void save_snapshot_state(ByteWriter& out, const SnapshotState& state);
void load_snapshot_state(ByteReader& in, SnapshotState& state);

}  // namespace shearbox
