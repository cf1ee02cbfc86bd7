#pragma once
// The whole dynamic state of a World, for checkpoints: grains (every array, in their current
// order), walls, both contact sets with their history, the colouring, the neighbour list's state,
// the energy ledger, the solver's counters, time, step count and the rebuild flag. What is
// constant (contact laws, settings) comes from the configuration: load_world_state() overwrites
// a World built from the same configuration, after which it steps bit-identically to the World
// that was saved.
#include "engine/byte_stream.hpp"
#include "engine/world.hpp"

namespace shearbox {

void save_world_state(ByteWriter& out, const World& world);
// Throws std::runtime_error when the data does not fit this world (wall count or names differ).
void load_world_state(ByteReader& in, World& world);

}  // namespace shearbox
