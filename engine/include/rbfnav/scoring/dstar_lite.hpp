// D* Lite (Koenig and Likhachev 2002, their figure 3, with a lazily
// pruned binary heap) on an 8-connected grid whose cells become blocked
// one by one: the incremental planner a robotics user runs in an unknown
// static map, with the free-space assumption (a cell not known blocked is
// free).
//
// Costs in cell units: 1 along a row or column, sqrt(2) along a diagonal.
// The edge from u to a neighbour v costs infinity if v is blocked, or, for a
// diagonal, if either cell beside it is (no corner cutting). The goal cell
// is never blocked (the robot knows its target is free). Searches run
// backward from the goal, so the start may move between plans (km, the
// paper's key modifier), and only the vertices whose costs a change reaches
// are expanded again.
//
// Thread safety: one per robot; const queries are safe concurrently.
#pragma once

#include <cstdint>
#include <vector>

namespace rbfnav {

class DStarLite {
 public:
  /// An nx x ny grid (row-major cells), every cell free, planning to `goal`.
  /// Throws std::invalid_argument if the grid is empty or goal is off it.
  DStarLite(std::uint32_t nx, std::uint32_t ny, std::uint32_t goal);

  std::uint32_t nx() const { return nx_; }
  std::uint32_t ny() const { return ny_; }
  std::uint32_t goal() const { return goal_; }
  bool blocked(std::uint32_t cell) const { return blocked_[cell] != 0; }

  /// Blocks `cell` for good (a no-op on the goal and on a blocked cell); the
  /// next plan() repairs the costs it changes. Returns whether it changed.
  bool block(std::uint32_t cell);

  /// Makes the cost to the goal exact at `start` (ComputeShortestPath).
  void plan(std::uint32_t start);

  /// The cost to the goal from `cell` (cell units; infinity: no path known).
  /// Exact at the last plan's start; an upper bound elsewhere.
  double cost(std::uint32_t cell) const { return g_[cell]; }

  /// The neighbour of `cell` with the least edge cost + cost to the goal
  /// (ties: the first counter-clockwise from east), or -1 if none is finite.
  std::int64_t next(std::uint32_t cell) const;

  /// Vertices expanded (popped and settled or raised) so far, over every plan.
  std::uint64_t expansions() const { return expansions_; }

 private:
  struct Key {
    double k1, k2;
    bool operator<(const Key& o) const { return k1 < o.k1 || (k1 == o.k1 && k2 < o.k2); }
  };
  struct Entry {
    Key key;
    std::uint32_t cell;
  };

  double heuristic(std::uint32_t a, std::uint32_t b) const;  // octile distance
  double edge_cost(std::uint32_t u, int k) const;  // from u toward direction k (infinity off the grid)
  std::int64_t neighbour(std::uint32_t u, int k) const;
  // f(p, k) for each neighbour p of u on the grid but the goal (whose rhs
  // stays 0): the vertices whose rhs may read u's g; k is the direction
  // from u to p, so p's edge toward u is (k + 4) % 8.
  template <class F>
  void for_each_predecessor(std::uint32_t u, F&& f) const {
    for (int k = 0; k < 8; ++k) {
      const std::int64_t s = neighbour(u, k);
      if (s >= 0 && static_cast<std::uint32_t>(s) != goal_) f(static_cast<std::uint32_t>(s), k);
    }
  }
  Key key_of(std::uint32_t s) const;
  void update_vertex(std::uint32_t u);
  double best_successor_cost(std::uint32_t u) const;  // min over v of c(u, v) + g(v)
  void push(std::uint32_t u, Key k);
  bool top(Entry& e);  // the live entry with the least key; false if the queue is empty

  std::uint32_t nx_, ny_, goal_;
  std::uint32_t last_ = 0;  // the start of the last plan
  bool planned_ = false;
  double km_ = 0.0;
  std::vector<double> g_, rhs_;
  std::vector<Key> queued_key_;        // per cell: its key in the queue
  std::vector<std::uint8_t> in_queue_;
  std::vector<std::uint8_t> blocked_;
  std::vector<Entry> heap_;            // a binary min-heap; entries that no longer match queued_key_ are stale
  std::vector<std::uint32_t> pending_;  // cells blocked since the last plan
  std::uint64_t expansions_ = 0;
};

}  // namespace rbfnav
