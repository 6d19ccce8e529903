// A world made of square cells, each free or blocked: MovingAI grid maps and
// ROS occupancy maps load into it. Sized for large maps: a point query is
// O(1), a segment test O(its length in cells), and the clearance comes from
// an exact Euclidean distance transform computed once at construction.
//
// Geometry: cell (i, j), 0 <= i < width, 0 <= j < height, is the closed
// square [origin.x + i s, origin.x + (i + 1) s] x [origin.y + j s,
// origin.y + (j + 1) s], s the cell size. Blocked cells are closed: a point
// or segment that touches one (an edge or a corner) is blocked, so a
// diagonal step between two blocked cells is refused, as in the octile
// benchmarks. Outside the grid is blocked (the bounds are walls).
//
// Thread safety: immutable after construction; all queries are const and
// safe to call concurrently.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "rbfnav/world/world.hpp"

namespace rbfnav {

/// A cell index (column i, row j).
struct Cell {
  int i = 0;
  int j = 0;
  friend bool operator==(Cell, Cell) = default;
};

class GridWorld final : public World {
 public:
  /// width, height in cells; origin: the map point of the grid's lower-left
  /// corner (cell (0, 0)). blocked: width * height flags, cell (i, j) at
  /// j * width + i, nonzero = blocked; the world keeps it (moved in).
  /// cell_size > 0 in map units. Throws std::invalid_argument on a size
  /// mismatch, an empty grid or a cell_size <= 0.
  GridWorld(int width, int height, double cell_size, Vec2 origin, std::vector<std::uint8_t> blocked);

  Box bounds() const override;
  bool blocked(Vec2 p) const override;
  bool segment_free(Vec2 a, Vec2 b) const override;
  /// Exact distance (map units) from p to the nearest blocked cell or bound
  /// (up to rounding); 0 if p is blocked. Cost: O(1) near obstacles, O(d)
  /// cells at distance d cells from the nearest one.
  double clearance(Vec2 p) const override;
  /// O(1): max(0, D - |p - c| - sqrt(2) / 2) cells, D the distance from p's
  /// cell centre c to the nearest blocked centre; returned in map units
  /// (times cell_size()), 0 if p is blocked.
  double clearance_lower_bound(Vec2 p) const override;
  /// Like segment_free, but the segment may run along blocked cells' edges
  /// and through their corners: it may not enter a blocked cell's inside,
  /// run along an edge between two blocked cells, or pass through a corner
  /// between two blocked cells that touch only there. The line of sight of
  /// the any-angle shortest paths, whose bends are cell corners.
  bool segment_clear(Vec2 a, Vec2 b) const;
  /// Walks the cells along the ray, column by column: O(its length in
  /// cells), no bisection. The same answer as World::ray_length's (within
  /// its tolerance).
  double ray_length(Vec2 from, Vec2 dir, double max) const override;
  /// Where the distance transform's bound clears every ray's reach, each
  /// is max without a walk; else each ray walks. The same answers as
  /// ray_length's.
  void ray_lengths(Vec2 from, std::span<const Vec2> dirs, double max, std::span<double> out) const override;
  /// The nearest blocked square or bound, over the blocked cells within
  /// min(below, the ends' clearances) of the segment.
  double segment_clearance(Vec2 a, Vec2 b, double below) const override;
  /// Both points free and joined by free space (4-connected free cells).
  bool same_component(Vec2 a, Vec2 b) const override;

  /// Columns and rows, in cells.
  int width() const { return width_; }
  int height() const { return height_; }
  /// Side of a cell, map units.
  double cell_size() const { return cell_; }
  /// Lower-left corner of cell (0, 0), map units.
  Vec2 origin() const { return origin_; }
  /// True for a blocked cell and for any (i, j) outside the grid.
  bool cell_blocked(int i, int j) const {
    return i < 0 || j < 0 || i >= width_ || j >= height_ ||
           blocked_[static_cast<std::size_t>(j) * width_ + i] != 0;
  }
  /// Number of free cells.
  std::size_t free_cells() const { return free_cells_; }
  /// The occupancy flags as given: width * height, cell (i, j) at
  /// j * width + i, nonzero = blocked. Valid while the grid lives.
  std::span<const std::uint8_t> blocked_cells() const { return blocked_; }
  /// The distance transform: per cell of the grid padded by one blocked
  /// ring ((width + 2) * (height + 2), cell (i, j) at (j + 1) * (width + 2)
  /// + i + 1), the squared distance in cells from its centre to the nearest
  /// blocked cell's centre (0 for blocked cells). Valid while the grid lives.
  std::span<const std::uint32_t> free_distance_squared_padded() const { return free_edt_sq_; }
  /// Map units.
  Vec2 cell_centre(Cell c) const {
    return {origin_.x + (c.i + 0.5) * cell_, origin_.y + (c.j + 0.5) * cell_};
  }
  /// The cell whose half-open square [i, i + 1) x [j, j + 1) (in cell
  /// coordinates (p - origin) / cell size) holds p, if inside the grid.
  std::optional<Cell> cell_of(Vec2 p) const;
  /// Label (0, 1, ...) of the 4-connected free region of a cell (-1 for
  /// blocked cells and cells outside the grid).
  std::int32_t component(Cell c) const;
  /// A lower bound (map units; within 1.5 cells) on the distance from p to
  /// the nearest free cell; 0 for a point in a free cell. Prunes neurons
  /// deep inside obstacles.
  double obstacle_depth_lower_bound(Vec2 p) const override;

  /// Bytes held: occupancy, distance transforms and component labels.
  std::size_t memory_bytes() const;

 private:
  bool nothing_within(Vec2 from, double max) const;  // no blocked square within max, by the bound
  double walk_ray(Vec2 from, Vec2 dir, double max) const;  // ray_length by the cell walk
  // Padded grid: one ring of blocked cells around the map, index
  // (j + 1) * (width + 2) + (i + 1).
  std::size_t padded(int i, int j) const {
    return static_cast<std::size_t>(j + 1) * (width_ + 2) + static_cast<std::size_t>(i + 1);
  }
  double square_distance_cells(double u, double v, int i, int j) const;
  // p in cell coordinates (u, v) and the cell (i, j) holding it, clamped to the grid.
  struct Located {
    double u, v;
    int i, j;
  };
  Located locate(Vec2 p) const;

  int width_;
  int height_;
  double cell_;
  Vec2 origin_;
  std::size_t free_cells_ = 0;
  std::vector<std::uint8_t> blocked_;
  std::vector<std::uint32_t> free_edt_sq_;     // padded; squared centre distance to blocked
  std::vector<std::uint32_t> blocked_edt_sq_;  // per cell; squared centre distance to free
  std::vector<std::int32_t> component_;        // per cell
};

}  // namespace rbfnav
