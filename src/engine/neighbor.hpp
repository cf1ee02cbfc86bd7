#pragma once
// Neighbour search whose cost grows linearly with the number of grains: a cell grid finds the
// candidates within (r_i + r_j + skin), kept as a Verlet list until some grain or wall has moved
// far enough that a new contact could be missed. Every `sort_every` rebuilds the grains are
// reordered along the cell grid so that neighbours sit close in memory.
#include <cstdint>
#include <vector>

#include "engine/contacts.hpp"
#include "engine/grains.hpp"
#include "engine/vector_isa.hpp"
#include "engine/walls.hpp"

namespace shearbox {

// The skin adapts to how fast the grains move: a list that went stale in fewer steps than
// `rebuild_interval` is rebuilt with a wider skin, one that lasted longer with a narrower one,
// between `skin` and `skin_max` (and never above the smallest grain's radius). A settled bed keeps
// short lists (a wide list that outlives its aim is rebuilt narrower); a collapsing or boiling one
// is not rebuilt every few steps (docs/performance.md).
// skin_max = skin keeps the skin fixed.
struct NeighborSettings {
  static constexpr double kWidestRatio = 5.0;  // skin_max / skin unless given
  double skin = 1e-4;                   // m, the least extra distance kept in the candidate list
  double skin_max = kWidestRatio * skin;  // m, the most
  int rebuild_interval = 50;  // steps between rebuilds the skin aims at
  int sort_every = 25;        // rebuilds between spatial reorderings of the grains (0: never)
};

class NeighborList {
 public:
  explicit NeighborList(NeighborSettings settings) : settings_(settings), skin_(settings.skin) {}

  // True when a grain may have come within reach of one it was not listed with.
  bool stale(const Grains& grains, const Walls& walls) const;
  // The same verdict from the largest squared distance, m^2, a grain has moved from its position
  // at the last build (reference_positions()), found by whoever moved the grains.
  bool stale_after(std::size_t grains, double max_grain_move2, const Walls& walls) const;
  const LineAlignedVector<Position>& reference_positions() const { return grain_ref_; }
  // True when a list wider than the least skin has lasted four times the steps aimed at: the
  // grains have slowed down (a bed come to rest), and a rebuild narrows the skin.
  bool outlived(std::uint64_t step) const {
    return skin_ > settings_.skin && step - built_at_ >= 4 * std::uint64_t(settings_.rebuild_interval);
  }

  // Builds the candidate lists, carrying the history (xi, dashpot forces) of candidates that
  // persist, and colours them. May reorder the grains; returns true if it did. `step` is the
  // world's step count; `went_stale` says the grains' moves called for the build (rather than a
  // change made by hand), so that the steps the old list lasted set the new skin. The search runs
  // the loops of `isa` (partner_search.hpp), which this processor must have; every kind finds the
  // same list.
  bool rebuild(Grains& grains, const Walls& walls, ContactSet& pairs, ContactSet& wall_contacts,
               Colouring& colouring, std::uint64_t step, bool went_stale, VectorIsa isa);

  std::uint64_t rebuilds() const { return rebuilds_; }
  double skin() const { return skin_; }  // m, of the current list
  double widest_skin() const { return widest_skin_; }  // m, of all lists built so far
  const NeighborSettings& settings() const { return settings_; }

  // Restart support: what decides when the next rebuild and reordering happen, and their skin.
  struct State {
    LineAlignedVector<Position> grain_ref;
    std::vector<Vec2> wall_ref;
    std::uint64_t rebuilds = 0;
    double skin = 0.0;
    double widest_skin = 0.0;
    std::uint64_t built_at = 0;
  };
  State state() const { return {grain_ref_, wall_ref_, rebuilds_, skin_, widest_skin_, built_at_}; }
  void restore(State s) {
    grain_ref_ = std::move(s.grain_ref);
    wall_ref_ = std::move(s.wall_ref);
    rebuilds_ = s.rebuilds;
    skin_ = s.skin;
    widest_skin_ = s.widest_skin;
    built_at_ = s.built_at;
  }

 private:
  void adapt_skin(std::uint64_t steps_lasted, double smallest_radius);
  // The new lists' identities and history (the reordering of the grains first, when it is due),
  // which candidates touched at the last step, and each grain's tile.
  struct Searched {
    bool reordered = false;
    LineAlignedVector<std::uint8_t> pairs_touching, walls_touching;
    LineAlignedVector<std::uint32_t> tile;
  };
  Searched search(Grains& grains, const Walls& walls, ContactSet& pairs, ContactSet& wall_contacts,
                  double r_max, VectorIsa isa) const;

  NeighborSettings settings_;
  LineAlignedVector<Position> grain_ref_;  // grain positions at the last build
  std::vector<Vec2> wall_ref_;       // wall displacements at the last build
  std::uint64_t rebuilds_ = 0;
  double skin_;                      // m, of the current list
  double widest_skin_ = 0.0;         // m
  std::uint64_t built_at_ = 0;       // the world's step count at the last build
};

// Greedy colouring of the candidates (pairs first, then wall contacts) in list order, with the
// regions split at colouring.split, and within a region tile by tile (`tiles`: each grain's tile,
// numbered in the grains' order; none: one tile); the pairs are then stored colour by colour, and
// within a colour those that `lead` marks (by list index) first. For a new list: only the pairs'
// identities and history are reordered, the other arrays must be empty or all zero.
void colour_contacts(std::size_t grain_count, ContactSet& pairs, const ContactSet& wall_contacts,
                     Colouring& colouring, const LineAlignedVector<std::uint8_t>* lead = nullptr,
                     const LineAlignedVector<std::uint32_t>* tiles = nullptr);

// Where to split the grains [0, n) in two regions of about equal contact work: each candidate
// counts 1 for its geometry and 2 more if it touched at the last step (the sweeps' work), on the
// grain it is listed with (its first). Lists are grouped by first grain, ascending.
std::uint32_t balanced_split(std::size_t n, const ContactSet& pairs, const LineAlignedVector<std::uint8_t>& pairs_touching,
                             const ContactSet& walls, const LineAlignedVector<std::uint8_t>& walls_touching);

}  // namespace shearbox
