#include "engine/neighbor.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "engine/geometry.hpp"
#include "engine/parallel.hpp"
#include "engine/partner_search.hpp"
#include "engine/permute.hpp"

namespace shearbox {
namespace {

// Square tiles of cells, kTileCells on a side: the unit of the grains' order in memory and of the
// colouring, so that a tile's colours are visited one after the other while its grains (a few
// thousand) stay in the core's cache. A bed no more than kTileCells cells wide and high is one tile.
constexpr std::size_t kTileCells = 128;

struct Grid {
  double x0 = 0.0, y0 = 0.0, cell = 1.0;
  std::size_t nx = 1, ny = 1;
  LineAlignedVector<std::uint32_t> start;  // CSR over cells
  LineAlignedVector<std::uint32_t> items;  // grain indices, cell by cell, ascending within a cell
  LineAlignedVector<std::uint32_t> cell_of;
  // The items' centres and radii, in item order and padded for a vector loop (partner_search.hpp).
  LineAlignedVector<double> item_x, item_y, item_radius;

  GridItems item_view() const { return {items.data(), item_x.data(), item_y.data(), item_radius.data()}; }

  std::size_t index(double x, double y) const {
    const auto cx = static_cast<std::size_t>(std::clamp((x - x0) / cell, 0.0, double(nx - 1)));
    const auto cy = static_cast<std::size_t>(std::clamp((y - y0) / cell, 0.0, double(ny - 1)));
    return cy * nx + cx;
  }
  std::size_t tiles_x() const { return (nx + kTileCells - 1) / kTileCells; }
  std::uint32_t tile_of_cell(std::size_t c) const {
    const std::size_t cx = c % nx, cy = c / nx;
    return static_cast<std::uint32_t>((cy / kTileCells) * tiles_x() + cx / kTileCells);
  }
  // The grains tile by tile (tiles row by row), within a tile cell row by cell row.
  LineAlignedVector<std::uint32_t> tile_order() const {
    LineAlignedVector<std::uint32_t> order;
    order.reserve(items.size());
    for (std::size_t ty = 0; ty < ny; ty += kTileCells)
      for (std::size_t tx = 0; tx < nx; tx += kTileCells)
        for (std::size_t cy = ty; cy < std::min(ny, ty + kTileCells); ++cy) {
          const std::size_t from = cy * nx + tx, to = cy * nx + std::min(nx, tx + kTileCells);
          order.insert(order.end(), items.begin() + start[from], items.begin() + start[to]);
        }
    return order;
  }
};

Grid build_grid(const Grains& g, double cell) {
  Grid grid;
  const std::size_t n = g.size();
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
  if (n > 0) {
    xmin = xmax = g.pos[0].x;
    ymin = ymax = g.pos[0].y;
  }
  for (const Position& p : g.pos) {
    xmin = std::min(xmin, p.x);
    xmax = std::max(xmax, p.x);
    ymin = std::min(ymin, p.y);
    ymax = std::max(ymax, p.y);
  }
  // Keep the grid no larger than a few cells per grain, whatever the spread of the grains.
  const double max_cells = 4.0 * double(n) + 64.0;
  while (((xmax - xmin) / cell + 1.0) * ((ymax - ymin) / cell + 1.0) > max_cells) cell *= 2.0;
  grid.x0 = xmin;
  grid.y0 = ymin;
  grid.cell = cell;
  grid.nx = static_cast<std::size_t>((xmax - xmin) / cell) + 1;
  grid.ny = static_cast<std::size_t>((ymax - ymin) / cell) + 1;
  grid.start.assign(grid.nx * grid.ny + 1, 0);
  grid.cell_of.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    grid.cell_of[i] = static_cast<std::uint32_t>(grid.index(g.pos[i].x, g.pos[i].y));
    ++grid.start[grid.cell_of[i] + 1];
  }
  std::partial_sum(grid.start.begin(), grid.start.end(), grid.start.begin());
  grid.items.resize(n);
  LineAlignedVector<std::uint32_t> fill(grid.start.begin(), grid.start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) grid.items[fill[grid.cell_of[i]]++] = static_cast<std::uint32_t>(i);
  grid.items.resize(n + kPartnerSearchPadding, 0);  // the padding is in no cell
  for (LineAlignedVector<double>* v : {&grid.item_x, &grid.item_y, &grid.item_radius}) v->assign(n + kPartnerSearchPadding, 0.0);
  for (std::size_t s = 0; s < n; ++s) {
    const std::uint32_t i = grid.items[s];
    grid.item_x[s] = g.pos[i].x;
    grid.item_y[s] = g.pos[i].y;
    grid.item_radius[s] = g.radius[i];
  }
  return grid;
}

// History of the candidates that carry any (in contact, or a stretch kept), to carry over to the
// new list: grouped by first index (a counting sort: the pairs are stored in colour order, and a
// reordering of the grains changes every index), each with its second index.
struct History {
  std::uint32_t second;
  std::uint8_t touching;  // in contact at the last step
  double xi, dash_n, dash_t;
};
struct HistoryIndex {
  LineAlignedVector<std::uint32_t> start;  // first index i holds items[start[i]..start[i+1])
  LineAlignedVector<History> items;
};

HistoryIndex collect_history(const ContactSet& set, std::size_t grains, const LineAlignedVector<std::uint32_t>* new_index,
                             bool second_is_grain) {
  auto keyed = [&](std::size_t k) {
    std::uint32_t a = set.first[k], b = set.second[k];
    if (new_index) {
      a = (*new_index)[a];
      if (second_is_grain) b = (*new_index)[b];
    }
    if (second_is_grain && a > b) std::swap(a, b);
    return std::pair{a, b};
  };
  auto carries = [&](std::size_t k) { return set.active[k] || set.xi[k] != 0.0; };
  // The list in two halves, one a thread: each counts its items by first index, then fills its
  // part of each group, the first half's part first. So a group is in list order, on one thread
  // or two. The counts become each half's fill positions.
  const std::size_t m = set.size(), half = m / 2;
  LineAlignedVector<std::uint32_t> lower(grains, 0), upper(grains, 0);
  auto count = [&](std::size_t from, std::size_t to, LineAlignedVector<std::uint32_t>& counts) {
    for (std::size_t k = from; k < to; ++k)
      if (carries(k)) ++counts[keyed(k).first];
  };
  const bool together = m >= kRebuildForkPairs;
  run_both(together, [&] { count(0, half, lower); }, [&] { count(half, m, upper); });
  HistoryIndex h;
  h.start.assign(grains + 1, 0);
  for (std::size_t i = 0; i < grains; ++i) {
    const std::uint32_t in_lower = lower[i], in_upper = upper[i];
    lower[i] = h.start[i];
    upper[i] = h.start[i] + in_lower;
    h.start[i + 1] = h.start[i] + in_lower + in_upper;
  }
  h.items.resize(h.start.back());
  auto fill = [&](std::size_t from, std::size_t to, LineAlignedVector<std::uint32_t>& at) {
    for (std::size_t k = from; k < to; ++k) {
      if (!carries(k)) continue;
      const auto [a, b] = keyed(k);
      h.items[at[a]++] = {b, set.active[k], set.xi[k], set.dash_n[k], set.dash_t[k]};
    }
  };
  run_both(together, [&] { fill(0, half, lower); }, [&] { fill(half, m, upper); });
  return h;
}

// Also tells, candidate by candidate, which were touching at the last step.
void apply_history(ContactSet& set, const HistoryIndex& h, LineAlignedVector<std::uint8_t>& touching) {
  touching.assign(set.size(), 0);
  parallel_for(set.size(), [&](std::size_t k) {
    const std::uint32_t i = set.first[k], j = set.second[k];
    for (std::uint32_t m = h.start[i]; m < h.start[i + 1]; ++m) {
      if (h.items[m].second != j) continue;
      touching[k] = h.items[m].touching;
      set.xi[k] = h.items[m].xi;
      set.dash_n[k] = h.items[m].dash_n;
      set.dash_t[k] = h.items[m].dash_t;
      break;
    }
  }, kRebuildForkPairs);
}

// Sorts a grain's few partners, which come nearly in order (the grains are stored cell by cell
// after each reordering): an insertion sort, without std::sort's set-up for a long range.
void sort_few(std::uint32_t* first, std::uint32_t* last) {
  if (first == last) return;
  for (std::uint32_t* p = first + 1; p < last; ++p) {
    const std::uint32_t v = *p;
    std::uint32_t* q = p;
    for (; q > first && q[-1] > v; --q) *q = q[-1];
    *q = v;
  }
}

// The candidates' identities (first, second) of `set`, grain by grain in index order, each
// grain's partners ascending, from `partners(i, out)`, which appends grain i's partners to out in
// any order. One search a grain: blocks of grains are searched in parallel, each into a buffer of
// its own, and joined in block order, so the list never depends on the number of threads. The
// other arrays are left for the caller to size (they are set after the colouring).
template <class Partners>
void build_identities(ContactSet& set, std::size_t n, Partners&& partners) {
  constexpr std::size_t kBlock = 256;
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  struct Found {
    LineAlignedVector<std::uint32_t> second;
    std::uint32_t count[kBlock];  // partners of each of the block's grains
  };
  std::vector<Found> found(blocks);
  // A grain's search visits nine cells: worth two threads from a small bed on (4 blocks).
  parallel_for(blocks, [&](std::size_t b) {
    Found& f = found[b];
    const std::size_t begin = b * kBlock, end = std::min(n, begin + kBlock);
    for (std::size_t i = begin; i < end; ++i) {
      const std::size_t from = f.second.size();
      partners(i, f.second);
      sort_few(f.second.data() + from, f.second.data() + f.second.size());
      f.count[i - begin] = static_cast<std::uint32_t>(f.second.size() - from);
    }
  }, 4);
  std::vector<std::size_t> offset(blocks + 1, 0);
  for (std::size_t b = 0; b < blocks; ++b) offset[b + 1] = offset[b] + found[b].second.size();
  set.first.resize(offset.back());
  set.second.resize(offset.back());
  parallel_for(blocks, [&](std::size_t b) {
    const Found& f = found[b];
    std::copy(f.second.begin(), f.second.end(), set.second.begin() + std::ptrdiff_t(offset[b]));
    std::uint32_t* first = set.first.data() + offset[b];
    const std::size_t begin = b * kBlock, end = std::min(n, begin + kBlock);
    for (std::size_t i = begin; i < end; ++i) first = std::fill_n(first, f.count[i - begin], static_cast<std::uint32_t>(i));
  }, 4);
}

// The per-step arrays sized as the identities, all zero: every other array on each of two threads,
// for a big list (at a million grains they are about 210 MB, which a rebuild zeroes and, where the
// allocator hands out new pages, faults in). They are allocated here, on the calling thread: with
// arrays allocated on the other thread (from its own malloc arena) the rebuild at 300 000 grains
// took 2 to 3 times as long, as if each rebuild faulted their pages in afresh.
void zero_step_arrays(ContactSet& set) {
  const std::size_t m = set.size();
  set.for_each_step_array([m](auto& v) {
    v.clear();
    v.reserve(m);
  });
  auto half = [&](int which) {
    int a = 0;
    set.for_each_step_array([&](auto& v) {
      if (a++ % 2 == which) v.assign(m, {});
    });
  };
  run_both(m >= kParallelThreshold, [&] { half(0); }, [&] { half(1); });
}

// The history arrays sized as the identities, zero but for the candidates that persist;
// `touching` tells which of them were in contact at the last step.
void start_history(ContactSet& set, const HistoryIndex& history, LineAlignedVector<std::uint8_t>& touching) {
  const std::size_t n = set.first.size();
  set.for_each_history_array([n](auto& v) { v.assign(n, {}); });
  apply_history(set, history, touching);
}

}  // namespace

bool NeighborList::stale(const Grains& grains, const Walls& walls) const {
  if (grain_ref_.size() != grains.size()) return true;
  double max_grain2 = 0.0;
  for (std::size_t i = 0; i < grains.size(); ++i) {
    const double dx = grains.pos[i].x - grain_ref_[i].x, dy = grains.pos[i].y - grain_ref_[i].y;
    max_grain2 = std::max(max_grain2, dx * dx + dy * dy);
  }
  return stale_after(grains.size(), max_grain2, walls);
}

bool NeighborList::stale_after(std::size_t grains, double max_grain2, const Walls& walls) const {
  if (grain_ref_.size() != grains || wall_ref_.size() != walls.size()) return true;
  double max_wall = 0.0;
  for (std::size_t w = 0; w < walls.size(); ++w)
    max_wall = std::max(max_wall, length(walls[w].displacement - wall_ref_[w]));
  const double grain_move = std::sqrt(max_grain2);
  // Two grains closing on each other, or a grain and a wall, must not cover the skin.
  return std::max(2.0 * grain_move, grain_move + max_wall) >= skin_;
}

// The steps a list lasts grow about as its skin (grains at a steady speed), so the skin is scaled
// toward the aim; by the square root of the ratio, so that one short-lived list (a grain kicked
// hard) does not swing it all the way.
void NeighborList::adapt_skin(std::uint64_t steps_lasted, double smallest_radius) {
  const double most = std::max(settings_.skin, std::min(settings_.skin_max, smallest_radius));
  const double ratio = double(settings_.rebuild_interval) / double(std::max<std::uint64_t>(steps_lasted, 1));
  skin_ = std::clamp(skin_ * std::sqrt(ratio), settings_.skin, most);
}

bool NeighborList::rebuild(Grains& grains, const Walls& walls, ContactSet& pairs,
                           ContactSet& wall_contacts, Colouring& colouring, std::uint64_t step, bool went_stale,
                           VectorIsa isa) {
  const std::size_t n = grains.size();
  double r_max = 0.0, r_min = n > 0 ? grains.radius[0] : 0.0;
  for (double r : grains.radius) r_max = std::max(r_max, r), r_min = std::min(r_min, r);
  if (went_stale && rebuilds_ > 0) adapt_skin(step - built_at_, r_min);
  built_at_ = step;
  widest_skin_ = std::max(widest_skin_, skin_);
  // Memory at a rebuild: the search's grid and the old lists' history end with search(); the new
  // per-step arrays are made after the colouring's work arrays are gone (the colouring moves only
  // identities and history). So the rebuild's peak stays near the lists' own size.
  const Searched found = search(grains, walls, pairs, wall_contacts, r_max, isa);
  colouring.split = balanced_split(n, pairs, found.pairs_touching, wall_contacts, found.walls_touching);
  colour_contacts(n, pairs, wall_contacts, colouring, &found.pairs_touching, &found.tile);
  for (ContactSet* set : {&pairs, &wall_contacts}) zero_step_arrays(*set);

  grain_ref_ = grains.pos;
  wall_ref_.resize(walls.size());
  for (std::size_t w = 0; w < walls.size(); ++w) wall_ref_[w] = walls[w].displacement;
  ++rebuilds_;
  return found.reordered;
}

NeighborList::Searched NeighborList::search(Grains& grains, const Walls& walls, ContactSet& pairs,
                                            ContactSet& wall_contacts, double r_max, VectorIsa isa) const {
  const std::size_t n = grains.size();
  const double skin = skin_;
  Searched found;
  // The old lists' per-step arrays are given back first, before the grid and the reordering's
  // copies of the grains' arrays are made (with them still held, the grid set the peak at a
  // million grains), the rest once their history is taken: only the history lives beside the new
  // lists while they are searched.
  auto release = [](auto& v) {
    v.clear();
    v.shrink_to_fit();
  };
  for (ContactSet* set : {&pairs, &wall_contacts})  // all but what the history is taken from
    set->for_each_step_array([&](auto& v) {
      if (static_cast<const void*>(&v) != static_cast<const void*>(&set->active)) release(v);
    });
  Grid grid = build_grid(grains, 2.0 * r_max + skin);

  // Spatial reordering: grains sorted by cell, so that a cell's grains are neighbours in memory.
  LineAlignedVector<std::uint32_t> new_index;
  if (settings_.sort_every > 0 && rebuilds_ % std::uint64_t(settings_.sort_every) == 0 && n > 0) {
    const LineAlignedVector<std::uint32_t> order = grid.tile_order();  // old index of new index k
    grains.permute(order);
    new_index.resize(n);
    for (std::size_t k = 0; k < n; ++k) new_index[order[k]] = static_cast<std::uint32_t>(k);
    grid = build_grid(grains, grid.cell);
    found.reordered = true;
  }
  const LineAlignedVector<std::uint32_t>* remap = found.reordered ? &new_index : nullptr;
  const HistoryIndex pair_history = collect_history(pairs, n, remap, true);
  const HistoryIndex wall_history = collect_history(wall_contacts, n, remap, false);
  for (ContactSet* set : {&pairs, &wall_contacts}) {
    set->for_each_history_array(release);
    release(set->active);
  }

  // Grain pairs: each grain lists its partners of higher index, ascending.
  const PartnerSearch partners_in_runs = partner_search(isa);
  const GridItems items = grid.item_view();
  auto pairs_of = [&](std::size_t i, LineAlignedVector<std::uint32_t>& out) {
    const std::size_t c = grid.cell_of[i];
    const std::size_t cx = c % grid.nx, cy = c / grid.nx;
    const std::size_t x0 = cx > 0 ? cx - 1 : 0, x1 = std::min(cx + 1, grid.nx - 1);
    // A row's three cells are one run of items (the cells are stored row by row).
    std::uint32_t begin[3], end[3];
    std::size_t runs = 0, length = 0;
    for (std::size_t yy = (cy > 0 ? cy - 1 : 0); yy <= std::min(cy + 1, grid.ny - 1); ++yy, ++runs) {
      begin[runs] = grid.start[yy * grid.nx + x0];
      end[runs] = grid.start[yy * grid.nx + x1 + 1];
      length += end[runs] - begin[runs];
    }
    const std::size_t from = out.size();
    out.resize(from + length + kPartnerSearchPadding);
    const PartnerQuery query{static_cast<std::uint32_t>(i), grains.pos[i].x, grains.pos[i].y, grains.radius[i], skin};
    out.resize(from + partners_in_runs(query, items, begin, end, runs, out.data() + from));
  };
  build_identities(pairs, n, pairs_of);
  // Given back at once: held to the end of the search, they raised the peak at a million grains
  // from 517 to 549 bytes a grain.
  for (LineAlignedVector<double>* v : {&grid.item_x, &grid.item_y, &grid.item_radius}) LineAlignedVector<double>().swap(*v);

  // Grain-wall candidates: every grain against every wall (walls are few), the segment's distance
  // computed only inside its bounding box grown by the largest reach.
  struct Box {
    double x0, y0, x1, y1;
  };
  std::vector<Box> boxes(walls.size());
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const Wall& wall = walls[w];
    const double grow = r_max + skin;
    boxes[w] = {std::min(wall.a.x, wall.b.x) - grow, std::min(wall.a.y, wall.b.y) - grow,
                std::max(wall.a.x, wall.b.x) + grow, std::max(wall.a.y, wall.b.y) + grow};
  }
  auto walls_of = [&](std::size_t i, LineAlignedVector<std::uint32_t>& out) {
    const Vec2 p{grains.pos[i].x, grains.pos[i].y};
    const double reach = grains.radius[i] + skin;
    for (std::size_t w = 0; w < walls.size(); ++w) {
      const Box& b = boxes[w];
      if (p.x < b.x0 || p.x > b.x1 || p.y < b.y0 || p.y > b.y1) continue;
      if (closest_on_segment(p, walls[w].a, walls[w].b).distance2 < reach * reach) out.push_back(static_cast<std::uint32_t>(w));
    }
  };
  build_identities(wall_contacts, n, walls_of);

  start_history(wall_contacts, wall_history, found.walls_touching);
  start_history(pairs, pair_history, found.pairs_touching);
  if (grid.nx <= kTileCells && grid.ny <= kTileCells) {
    found.tile.assign(n, 0);  // one tile
  } else {
    found.tile.resize(n);
    parallel_for(n, [&](std::size_t i) { found.tile[i] = grid.tile_of_cell(grid.cell_of[i]); });
  }
  return found;
}

std::uint32_t balanced_split(std::size_t n, const ContactSet& pairs, const LineAlignedVector<std::uint8_t>& pairs_touching,
                             const ContactSet& walls, const LineAlignedVector<std::uint8_t>& walls_touching) {
  LineAlignedVector<std::uint64_t> work(n + 1, 0);  // work[i + 1]: grain i's, then summed up to i
  for (std::size_t k = 0; k < pairs.size(); ++k) work[pairs.first[k] + 1] += 1 + 2 * std::uint64_t(pairs_touching[k]);
  for (std::size_t k = 0; k < walls.size(); ++k) work[walls.first[k] + 1] += 1 + 2 * std::uint64_t(walls_touching[k]);
  std::partial_sum(work.begin(), work.end(), work.begin());
  if (work.back() == 0) return std::uint32_t(n / 2);
  // The first grain at which region 0 holds half the work.
  const auto at = std::lower_bound(work.begin(), work.end(), (work.back() + 1) / 2);
  return std::uint32_t(std::min<std::ptrdiff_t>(at - work.begin(), std::ptrdiff_t(n)));
}

namespace {

// A region's tiles, made of runs of whole tiles that each hold at least a quarter as many pairs as
// its fullest tile. A thin tile (the last of a row of tiles, or one the regions' split cuts) is
// strongly coupled to its neighbour: swept on its own it converges with it only a sweep at a
// time (IntegratorSettings::sweep_order; a 300 000-grain bed's last tile of 1 424 pairs beside
// one of 34 176 took 5.4 sweeps a step, against 2.1 at a million grains).
void join_thin_tiles(std::vector<std::uint32_t>& starts, const LineAlignedVector<std::uint32_t>& pair_offsets) {
  if (starts.size() < 3) return;
  auto pairs = [&](std::uint32_t from, std::uint32_t to) { return pair_offsets[to] - pair_offsets[from]; };
  std::uint32_t fullest = 0;
  for (std::size_t b = 0; b + 1 < starts.size(); ++b) fullest = std::max(fullest, pairs(starts[b], starts[b + 1]));
  std::vector<std::uint32_t> joined{starts.front()};
  for (std::size_t b = 1; b + 1 < starts.size(); ++b)
    if (4 * pairs(joined.back(), starts[b]) >= fullest) joined.push_back(starts[b]);
  // A thin last run joins the one before.
  if (joined.size() > 1 && 4 * pairs(joined.back(), starts.back()) < fullest) joined.pop_back();
  joined.push_back(starts.back());
  starts = std::move(joined);
}

}  // namespace

void colour_contacts(std::size_t grain_count, ContactSet& pairs, const ContactSet& wall_contacts,
                     Colouring& colouring, const LineAlignedVector<std::uint8_t>* lead,
                     const LineAlignedVector<std::uint32_t>* tiles) {
  const std::uint32_t split = colouring.split;
  auto region = [&](std::uint32_t i) { return i < split ? 0u : 1u; };
  std::uint32_t tile_count = 1;
  if (tiles)
    for (std::uint32_t t : *tiles) tile_count = std::max(tile_count, t + 1);
  auto tile = [&](std::uint32_t i) { return tiles ? (*tiles)[i] : 0u; };
  // Colouring groups, in visiting order: within each region, tile by tile, the pairs within the
  // tile (and its grains' wall contacts) then the pairs joining it to a tile before it; then the
  // pairs joining the two regions.
  const std::uint32_t per_region = 2 * tile_count, joining = 2 * per_region, groups = joining + 1;
  auto pair_group = [&](std::size_t k) {
    const std::uint32_t i = pairs.first[k], j = pairs.second[k];
    if (region(i) != region(j)) return joining;
    const std::uint32_t ti = tile(i), tj = tile(j);
    return region(i) * per_region + (ti == tj ? 2 * ti : 2 * std::max(ti, tj) + 1);
  };
  auto wall_group = [&](std::size_t k) {
    const std::uint32_t i = wall_contacts.first[k];
    return region(i) * per_region + 2 * tile(i);
  };
  // A counting sort of the candidates by key (0 .. keys - 1), list order within a key.
  auto bucket = [](const LineAlignedVector<std::uint32_t>& key, std::uint32_t keys, LineAlignedVector<std::uint32_t>& offsets,
                   LineAlignedVector<std::uint32_t>& order) {
    offsets.assign(std::size_t(keys) + 1, 0);
    for (std::uint32_t c : key) ++offsets[std::size_t(c) + 1];
    std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
    order.resize(key.size());
    LineAlignedVector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
    for (std::size_t k = 0; k < key.size(); ++k) order[fill[key[k]]++] = static_cast<std::uint32_t>(k);
  };
  LineAlignedVector<std::uint32_t> pair_key(pairs.size()), wall_key(wall_contacts.size());
  parallel_for(pairs.size(), [&](std::size_t k) { pair_key[k] = pair_group(k); }, kRebuildForkPairs);
  for (std::size_t k = 0; k < wall_contacts.size(); ++k) wall_key[k] = wall_group(k);
  LineAlignedVector<std::uint32_t> pair_groups, pairs_by_group, wall_groups, walls_by_group;
  bucket(pair_key, groups, pair_groups, pairs_by_group);
  bucket(wall_key, groups, wall_groups, walls_by_group);

  // Greedy colouring, group by group; colours are numbered across the groups. The groups of the
  // two regions share no grain (nor `used` entry), so the regions are coloured at once, each
  // numbering its colours from 0, and region 1's are then moved past region 0's; the joining
  // group follows. The colours are those of a colouring of all the groups in turn.
  LineAlignedVector<std::uint64_t> used(grain_count, 0);
  LineAlignedVector<std::uint32_t> pair_colour(pairs.size()), wall_colour(wall_contacts.size());
  // Colours the groups [from, to), numbering from 0; returns the colours they used. With `tiles`
  // set, adds the colour at which each tile (two groups: its own pairs, those joining it to the
  // tiles before) starts, and at the end the colours used.
  auto colour_groups = [&](std::uint32_t from, std::uint32_t to, std::vector<std::uint32_t>* tile_starts) {
    std::uint32_t first = 0;
    auto mark_tile = [&] {
      if (tile_starts && (tile_starts->empty() || tile_starts->back() < first)) tile_starts->push_back(first);
    };
    for (std::uint32_t group = from; group < to; ++group) {
      if ((group - from) % 2 == 0) mark_tile();
      std::uint32_t colours = 0;
      auto pick = [&](std::uint64_t mask) -> std::uint32_t {
        if (~mask == 0) throw std::runtime_error("neighbour list: a grain has more than 64 candidate contacts; "
                                                 "reduce neighbor.skin_max or the size ratio of the grains");
        const auto c = static_cast<std::uint32_t>(std::countr_one(mask));
        colours = std::max(colours, c + 1);
        return c;
      };
      for (std::uint32_t m = pair_groups[group]; m < pair_groups[group + 1]; ++m) {
        const std::uint32_t k = pairs_by_group[m], i = pairs.first[k], j = pairs.second[k];
        const std::uint32_t c = pick(used[i] | used[j]);
        pair_colour[k] = first + c;
        used[i] |= std::uint64_t(1) << c;
        used[j] |= std::uint64_t(1) << c;
      }
      for (std::uint32_t m = wall_groups[group]; m < wall_groups[group + 1]; ++m) {
        const std::uint32_t k = walls_by_group[m], i = wall_contacts.first[k];
        const std::uint32_t c = pick(used[i]);
        wall_colour[k] = first + c;
        used[i] |= std::uint64_t(1) << c;
      }
      // The next group starts with no colour used: clear only the grains this one touched.
      for (std::uint32_t m = pair_groups[group]; m < pair_groups[group + 1]; ++m)
        used[pairs.first[pairs_by_group[m]]] = used[pairs.second[pairs_by_group[m]]] = 0;
      for (std::uint32_t m = wall_groups[group]; m < wall_groups[group + 1]; ++m)
        used[wall_contacts.first[walls_by_group[m]]] = 0;
      first += colours;
    }
    mark_tile();
    return first;
  };
  // Moves the colours of the groups [from, to) up by `by`.
  auto shift_groups = [&](std::uint32_t from, std::uint32_t to, std::uint32_t by) {
    for (std::uint32_t m = pair_groups[from]; m < pair_groups[to]; ++m) pair_colour[pairs_by_group[m]] += by;
    for (std::uint32_t m = wall_groups[from]; m < wall_groups[to]; ++m) wall_colour[walls_by_group[m]] += by;
  };
  std::uint32_t region_colours[2] = {0, 0};
  for (std::vector<std::uint32_t>& starts : colouring.tile_starts) starts.clear();
  run_both(pairs.size() >= kRebuildForkPairs,
           [&] { region_colours[0] = colour_groups(0, per_region, &colouring.tile_starts[0]); },
           [&] { region_colours[1] = colour_groups(per_region, joining, &colouring.tile_starts[1]); });
  const std::uint32_t joining_colours = colour_groups(joining, groups, nullptr);
  colouring.group_begin[0] = 0;
  colouring.group_begin[1] = region_colours[0];
  colouring.group_begin[2] = region_colours[0] + region_colours[1];
  colouring.group_begin[3] = colouring.group_begin[2] + joining_colours;
  shift_groups(per_region, joining, colouring.group_begin[1]);
  for (std::uint32_t& c : colouring.tile_starts[1]) c += colouring.group_begin[1];
  shift_groups(joining, groups, colouring.group_begin[2]);
  const std::uint32_t first = colouring.group_begin[Colouring::kGroups];
  // Stored colour by colour; within a colour the pairs that `lead` marks first, then the others,
  // each part in list order. The order within a colour changes no velocity (no grain is twice in
  // a colour); the kernels skip eight pairs at once where none touches, so the pairs touching
  // when the list is built go first.
  LineAlignedVector<std::uint32_t> key_offsets, pair_order;
  parallel_for(pairs.size(), [&](std::size_t k) {
    pair_key[k] = 2 * pair_colour[k] + (lead && !(*lead)[k] ? 1u : 0u);
  }, kRebuildForkPairs);
  bucket(pair_key, 2 * first, key_offsets, pair_order);
  colouring.pair_offsets.resize(std::size_t(first) + 1);
  for (std::size_t c = 0; c <= first; ++c) colouring.pair_offsets[c] = key_offsets[2 * c];
  for (std::vector<std::uint32_t>& starts : colouring.tile_starts) join_thin_tiles(starts, colouring.pair_offsets);
  // A new list holds only its identities and history (NeighborList::rebuild): only those move.
  // On this thread only: arrays the other thread allocated come from its own malloc arena, and
  // moving half of them there made the million-grain bed's explicit steps 46 % dearer (37.5
  // against 25.7 ns a grain-step) and its peak 602 against 549 bytes a grain.
  permute_by(pairs.first, pair_order);
  permute_by(pairs.second, pair_order);
  pairs.for_each_history_array([&](auto& v) { permute_by(v, pair_order); });
  bucket(wall_colour, first, colouring.wall_offsets, colouring.wall_order);
}

}  // namespace shearbox
