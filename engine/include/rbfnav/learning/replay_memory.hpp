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
// arrivals_within() finds the transitions whose x_t lies near a point (the
// predecessors of a change of V there), through an index by lattice cell
// of x_t rebuilt by index_arrivals().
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

  /// Rebuilds the index of arrivals (after adds, before arrivals_within).
  void index_arrivals();
  /// Calls f(i) for every transition i whose x_t is within `radius` of p
  /// (by lattice cells: those in the cells the disc touches; f checks the
  /// distance if it needs to), as of the last index_arrivals().
  template <class F>
  void arrivals_within(Vec2 p, double radius, F&& f) const;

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
  // Arrivals: (lattice cell of x_t, entry), sorted; O(entries), not O(cells).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> arrivals_;
  bool indexed_ = false;
};

template <class F>
void ReplayMemory::arrivals_within(Vec2 p, double radius, F&& f) const {
  if (!indexed_ || transitions_.empty()) return;
  const double h = lattice_.spacing;
  const auto clampi = [](double v, std::uint32_t n) {
    return static_cast<std::int64_t>(std::min(std::max(v, 0.0), static_cast<double>(n) - 1.0));
  };
  // Cell (i, j) holds the points nearest lattice point (i, j): [i - 1/2, i + 1/2) h.
  const std::int64_t i0 = clampi(std::floor((p.x - radius - lattice_.origin.x) / h + 0.5), lattice_.nx);
  const std::int64_t i1 = clampi(std::floor((p.x + radius - lattice_.origin.x) / h + 0.5), lattice_.nx);
  const std::int64_t j0 = clampi(std::floor((p.y - radius - lattice_.origin.y) / h + 0.5), lattice_.ny);
  const std::int64_t j1 = clampi(std::floor((p.y + radius - lattice_.origin.y) / h + 0.5), lattice_.ny);
  for (std::int64_t j = j0; j <= j1; ++j) {
    // A row's cells are consecutive: one range of the sorted arrivals.
    const auto lo = static_cast<std::uint32_t>(j * lattice_.nx + i0), hi = static_cast<std::uint32_t>(j * lattice_.nx + i1);
    auto it = std::lower_bound(arrivals_.begin(), arrivals_.end(), std::pair<std::uint32_t, std::uint32_t>{lo, 0});
    for (; it != arrivals_.end() && it->first <= hi; ++it) f(it->second);
  }
}

}  // namespace rbfnav
