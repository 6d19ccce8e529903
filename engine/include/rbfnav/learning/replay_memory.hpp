// The robot's own transitions, kept for replay (prioritized_replay.hpp): for
// each learning step, where it was (x_{t-1}), the reward it got, where it
// got to (x_t) and whether that was the target. Nothing here is read from
// the map: every entry is a move the robot made.
//
// Bounded by keeping one transition per lattice cell of x_{t-1} and
// direction of the move (`directions` sectors of the circle): a move from
// the same cell in the same direction replaces the one before (the newest
// is kept, in the older one's place). So the memory holds at most
// cells x directions entries however long the run, and grows only where
// the robot goes somewhere new. Each entry carries its replay priority
// (|TD error| when last computed; infinity: never replayed).
//
// raise_arrivals() raises the priority of the transitions whose x_t lies
// within a radius of a point (the predecessors of a change of V there).
// index_arrivals() prepares it by ordering the entries by the lattice cell
// of x_t, the cells numbered tile by tile (tiles of kTile x kTile cells,
// row-major within one: a stable sort; entry numbers change, the contents
// do not), and noting where each cell's entries begin (4 bytes per tile
// and 2 per cell: 20 MB at 10^7 cells). The arrivals in a disc are then a
// run of consecutive entries per row of cells in each tile it meets,
// scanned in order with one test per entry that is rarely true, and the
// lookups of a backup and of the next (nearby) one fall in the same few
// tiles' cache lines (at 10^6 neurons a backup's cutoff disc holds some
// 280 arrivals, found in about 1.2 us: bench/replay_benchmark.cpp).
//
// Thread safety: one per run.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "rbfnav/base/geometry.hpp"
#include "rbfnav/network/neuron_layout.hpp"

namespace rbfnav {

struct Transition {
  Vec2 from;            ///< x_{t-1}, map units
  Vec2 to;              ///< x_t, map units
  double reward = 0.0;  ///< r_t
  bool target = false;  ///< x_t is at the target (r_t = r_p)
};

class ReplayMemory {
 public:
  static constexpr float kNew = std::numeric_limits<float>::infinity();  ///< the priority of an unreplayed entry

  /// Cells of `lattice` (the network's), `directions` sectors (>= 1).
  ReplayMemory(const Lattice& lattice, int directions);

  /// Records one transition (replacing the entry of its cell and direction),
  /// its priority kNew.
  void add(const Transition& t);
  std::size_t size() const { return transitions_.size(); }
  const std::vector<Transition>& transitions() const { return transitions_; }
  std::vector<float>& priorities() { return priority_; }
  const std::vector<float>& priorities() const { return priority_; }

  /// Orders the entries by the lattice cell of x_t (tile by tile) and
  /// indexes them (after adds, before raise_arrivals): entry numbers change.
  void index_arrivals();
  /// For every transition j != skip whose x_t is within `radius` of p
  /// (tested in float) and whose priority is below `value`: sets its
  /// priority to value and calls f(j), in entry order; as of the last
  /// index_arrivals() (nothing before it). Returns the number of
  /// transitions within the radius.
  template <class F>
  std::size_t raise_arrivals(Vec2 p, double radius, float value, std::uint32_t skip, F&& f);
  /// Calls f(j) for every entry j whose x_{t-1} is in the lattice cell of
  /// entry i's (i itself included), in direction order.
  template <class F>
  void for_each_in_cell(std::uint32_t i, F&& f) const {
    const std::uint64_t base = key_of(transitions_[i]) / static_cast<std::uint64_t>(directions_) *
                               static_cast<std::uint64_t>(directions_);
    for (int d = 0; d < directions_; ++d)
      if (const auto it = slot_.find(base + static_cast<std::uint64_t>(d)); it != slot_.end()) f(it->second);
  }

  /// The entries and their priorities as bytes (a checkpoint's), and back:
  /// restore() replaces the memory (std::invalid_argument for bytes that
  /// are not such a record).
  std::string bytes() const;
  void restore(const std::string& bytes);

 private:
  std::int64_t cell_of(Vec2 p) const;  // -1 off the lattice
  std::uint64_t key_of(const Transition& t) const;

  Lattice lattice_;
  int directions_;
  std::vector<Transition> transitions_;
  std::vector<float> priority_;
  std::unordered_map<std::uint64_t, std::uint32_t> slot_;  // (cell, direction) -> entry
  // As of index_arrivals(): cell (i, j) has the number
  // ((j / kTile) tiles_x_ + i / kTile) kTile^2 + (j % kTile) kTile + i % kTile;
  // the first entry of cell number c is tile_start_[c / kTile^2] +
  // cell_offset_[c] (one more number at the end: the arrivals off the
  // lattice follow); the x_t of each entry (float, from the lattice's
  // origin: within 2.5e-4 at 4096 map units). A tile holds at most 64 x 256
  // entries (directions <= 256): the offsets fit 16 bits.
  static constexpr std::uint32_t kTile = 8, kTileCells = kTile * kTile;
  std::uint64_t cell_number(std::uint64_t i, std::uint64_t j) const {
    return ((j / kTile) * tiles_x_ + i / kTile) * kTileCells + (j % kTile) * kTile + i % kTile;
  }
  std::uint32_t first_in(std::uint64_t c) const { return tile_start_[c / kTileCells] + cell_offset_[c]; }
  std::uint64_t tiles_x_ = 0, numbers_ = 0;  // numbers_: the cell numbers (tiles x 64)
  std::vector<std::uint32_t> tile_start_;
  std::vector<std::uint16_t> cell_offset_;
  std::vector<float> to_x_, to_y_;  // relative to the lattice's origin
  bool indexed_ = false;
};

template <class F>
std::size_t ReplayMemory::raise_arrivals(Vec2 p, double radius, float value, std::uint32_t skip, F&& f) {
  if (!indexed_ || transitions_.empty()) return 0;
  const double h = lattice_.spacing;
  const auto clampi = [](double v, std::uint32_t n) {
    return static_cast<std::int64_t>(std::min(std::max(std::floor(v), 0.0), static_cast<double>(n) - 1.0));
  };
  // Cell (i, j) holds the points nearest lattice point (i, j): [i - 1/2, i + 1/2) h.
  // Row j's cells span y in [yj - h/2, yj + h/2): the disc meets them within
  // its chord at the y of that band nearest p.
  const std::int64_t j0 = clampi((p.y - radius - lattice_.origin.y) / h + 0.5, lattice_.ny);
  const std::int64_t j1 = clampi((p.y + radius - lattice_.origin.y) / h + 0.5, lattice_.ny);
  const double r2 = radius * radius;
  // The test in float, relative to the lattice's origin (a loop the
  // compiler vectorizes); the rare run with an entry to raise, again
  // entry by entry.
  const auto px = static_cast<float>(p.x - lattice_.origin.x), py = static_cast<float>(p.y - lattice_.origin.y);
  const auto r2f = static_cast<float>(r2);
  const float* __restrict tx = to_x_.data();
  const float* __restrict ty = to_y_.data();
  float* __restrict pr = priority_.data();
  std::size_t within = 0;
  const auto scan = [&](std::uint32_t first, std::uint32_t last) {
    std::uint32_t in = 0, raise = 0;
    for (std::uint32_t k = first; k < last; ++k) {
      const float dx = tx[k] - px, dy = ty[k] - py;
      const bool near = dx * dx + dy * dy <= r2f;
      in += near;
      raise += near & (pr[k] < value);
    }
    within += in;
    if (raise == 0) return;
    for (std::uint32_t k = first; k < last; ++k) {
      const float dx = tx[k] - px, dy = ty[k] - py;
      if (dx * dx + dy * dy <= r2f && pr[k] < value && k != skip) {
        pr[k] = value;
        f(k);
      }
    }
  };
  for (std::int64_t j = j0; j <= j1; ++j) {
    const double dy_band = std::max(0.0, std::abs(p.y - (lattice_.origin.y + static_cast<double>(j) * h)) - 0.5 * h);
    const double half = std::sqrt(std::max(0.0, r2 - dy_band * dy_band));
    const std::int64_t i0 = clampi((p.x - half - lattice_.origin.x) / h + 0.5, lattice_.nx);
    const std::int64_t i1 = clampi((p.x + half - lattice_.origin.x) / h + 0.5, lattice_.nx);
    // The row's cells i0 .. i1, one run per tile.
    const auto jj = static_cast<std::uint64_t>(j);
    for (auto a = static_cast<std::uint64_t>(i0); a <= static_cast<std::uint64_t>(i1);) {
      const std::uint64_t b = std::min<std::uint64_t>(static_cast<std::uint64_t>(i1), (a / kTile + 1) * kTile - 1);
      scan(first_in(cell_number(a, jj)), first_in(cell_number(b, jj) + 1));
      a = b + 1;
    }
  }
  return within;
}

}  // namespace rbfnav
