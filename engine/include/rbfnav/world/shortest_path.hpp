// Shortest paths, for scoring learned ones.
//
// OctileSearch: the MovingAI benchmarks' metric. 8-connected moves between
// cell centres, cost 1 straight and sqrt(2) diagonal, no corner cutting (a
// diagonal move needs both side cells free). Jump point search (Harabor and
// Grastien, AAAI 2011), in its no-corner-cutting form, with the octile
// heuristic; plain A* as its reference. Both reproduce every optimal length
// of the shipped scenario files (tests/shortest_path_test); jump points
// make the 512 x 512 maze about 30 times faster than A*.
//
// AnyAngleField: any-angle shortest distances from every point to one
// target, by Lazy Theta* (Nash, Koenig and Tovey, AAAI 2010) run as a
// one-to-all search from the target over a raster of nodes. On a grid map
// the nodes are the cell corners, where shortest paths bend, and the line
// of sight is GridWorld::segment_clear (paths may graze blocked cells, not
// enter them or squeeze between two touching at a corner): the distances
// are those of Theta* paths, typically within 0.1-1% above the true
// Euclidean shortest path (tests compare it with hand-computed geodesics).
// On other maps the nodes are the centres of a raster of 400 cells along
// the larger side and the line of sight is World::segment_free, so each
// bend may also add up to about a node spacing. Learned paths are scored against it:
// path_ratio = learned length / (distance - target_radius), the least any
// path must travel to enter the target disc, so 1 is a perfect path.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "rbfnav/world/grid_world.hpp"
#include "rbfnav/world/text_map.hpp"

namespace rbfnav {

class OctileSearch {
 public:
  /// The grid must outlive the search (it keeps a reference). Not thread
  /// safe: one per thread. Buffers: O(width * height) of the grid.
  explicit OctileSearch(const GridWorld& grid);
  /// Octile shortest path length in cells (times cell_size() for map units;
  /// infinity if unreachable or either cell blocked), by jump point search.
  /// Reuses its buffers.
  double distance(Cell start, Cell goal);
  /// The same by plain A* over all 8 neighbours: the reference.
  double distance_reference(Cell start, Cell goal);
  /// Cells expanded by the last call.
  std::size_t expanded() const { return expanded_; }

 private:
  bool begin(Cell start, Cell goal);
  bool free(int i, int j) const { return !grid_.cell_blocked(i, j); }
  bool jump(int& i, int& j, int di, int dj, Cell goal) const;
  template <class Successors>
  double best_first(Cell start, Cell goal, Successors&& successors);

  const GridWorld& grid_;
  std::vector<double> g_;
  std::vector<std::uint32_t> seen_;    // generation stamp: g_ valid
  std::vector<std::uint32_t> closed_;  // generation stamp: expanded
  std::vector<std::pair<std::int8_t, std::int8_t>> dir_;  // direction of arrival
  std::uint32_t generation_ = 0;
  std::size_t expanded_ = 0;
};

/// Nodes of an AnyAngleField: node (i, j), 0 <= i < nx, 0 <= j < ny, at
/// origin + (i h, j h), h the spacing; origin and spacing in map units.
struct Raster {
  Vec2 origin;
  double spacing = 1.0;
  int nx = 0;
  int ny = 0;
};

class AnyAngleField {
 public:
  static constexpr double kUnreachable = std::numeric_limits<double>::infinity();
  /// True if a path may bend at node (i, j).
  using NodeTest = std::function<bool(int, int)>;
  /// True if the straight segment between two points is passable.
  using LineOfSight = std::function<bool(Vec2, Vec2)>;

  /// One-to-all Lazy Theta* from `target` over the usable nodes of
  /// `raster`. world (for blocked queries) must outlive the field. usable is
  /// called during construction only; line_of_sight is kept (a copy) and
  /// called by distance(), so what it refers to must outlive the field too,
  /// and be safe to query concurrently if distance() is.
  AnyAngleField(const World& world, Vec2 target, const Raster& raster, NodeTest usable, LineOfSight line_of_sight);

  /// The field a map is scored with (see the top of this file). It refers to
  /// *map.world: keep the world alive as long as the field.
  static AnyAngleField for_map(const MapSpec& map);

  /// Shortest any-angle distance (map units) from p to the target
  /// (kUnreachable if p is blocked or sees no reached node nearby). Thread
  /// safe (const) when line_of_sight is.
  double distance(Vec2 p) const;

  const Raster& raster() const { return raster_; }
  /// Distance (map units) of node (i, j), i < nx, j < ny; kUnreachable if not reached.
  double node_distance(int i, int j) const { return g_[static_cast<std::size_t>(j) * raster_.nx + i]; }
  /// Every node's distance (map units; kUnreachable where not reached),
  /// node (i, j) at j * nx + i. Valid while the field lives.
  std::span<const double> node_distances() const { return g_; }
  /// Nodes reached from the target.
  std::size_t reached() const { return reached_; }
  /// Line-of-sight checks the search made.
  std::size_t line_of_sight_checks() const { return los_checks_; }
  /// Bytes held.
  std::size_t memory_bytes() const { return g_.capacity() * sizeof(double) + parent_.capacity() * sizeof(std::uint32_t); }

 private:
  Vec2 point(std::uint32_t node) const;
  std::uint32_t target_node() const { return static_cast<std::uint32_t>(g_.size()); }
  // Nodes of the 4 x 4 block around p's raster cell, inside the raster.
  template <class F>
  void for_block_around(Vec2 p, F&& f) const;

  const World& world_;
  Vec2 target_;
  Raster raster_;
  LineOfSight line_of_sight_;
  std::vector<double> g_;
  std::vector<std::uint32_t> parent_;  // node index, or target_node() for the target
  std::size_t reached_ = 0;
  std::size_t los_checks_ = 0;
};

}  // namespace rbfnav
