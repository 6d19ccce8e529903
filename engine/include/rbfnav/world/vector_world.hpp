// A world of vector obstacles: axis-aligned rectangles, circles and simple
// polygons (convex or not). Queries are linear in the number of obstacles,
// which suits the hand-drawn maps (tens of obstacles); grid maps have their
// own World. Each obstacle's bounding box is kept beside it, and a query
// skips the obstacles whose box cannot matter (a segment's box apart from
// it, a point outside it, a box farther than the clearance found so far):
// the same answers, most of the exact tests saved.
//
// Thread safety: immutable after construction; const queries are safe concurrently.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <variant>
#include <vector>

#include "rbfnav/world/world.hpp"

namespace rbfnav {

/// An axis-aligned rectangle [lo, hi].
struct RectObstacle {
  Box box;
};
/// A disc of the given radius.
struct CircleObstacle {
  Vec2 centre;
  double radius = 0.0;
};
/// A simple polygon (no self-intersections), vertices in order, at least 3.
/// Its interior is decided by the even-odd rule, so it may be non-convex.
struct PolygonObstacle {
  std::vector<Vec2> vertices;
};

using Obstacle = std::variant<RectObstacle, CircleObstacle, PolygonObstacle>;

class VectorWorld final : public World {
 public:
  /// Bounds in map units. Keeps the obstacles (moved in); does not check
  /// them (parse_text_map does).
  VectorWorld(Box bounds, std::vector<Obstacle> obstacles);

  Box bounds() const override { return bounds_; }
  bool blocked(Vec2 p) const override;
  bool segment_free(Vec2 a, Vec2 b) const override;
  double clearance(Vec2 p) const override;
  /// The first point of the bounds or an obstacle the ray touches, cast
  /// exactly (slabs for rectangles, the quadratic for discs, every edge for
  /// polygons), less 1e-12 max; checked with two segment_free tests (free up
  /// to it, not 2e-9 max beyond), else (a ray grazing an edge, where
  /// rounding decides) World's bisection. The same as the bisection to
  /// within its tolerance, at 1-2 segment tests instead of about 30.
  double ray_length(Vec2 from, Vec2 dir, double max) const override;
  /// The nearest obstacle (exact distances to rectangles, discs and polygon
  /// edges) or bound.
  double segment_clearance(Vec2 a, Vec2 b, double below) const override;
  /// Both points free and joined through free space, as seen on a raster
  /// of 400 nodes along the larger side (built on the first call, once,
  /// thread-safely): nodes are the free raster points, joined to their 8
  /// neighbours by free segments, and a point belongs to the region of a
  /// node of its raster cell it sees. A passage narrower than about two
  /// raster spacings (0.1 units on a 20 x 20 map) may be missed: the two
  /// sides then count as apart, so no start is drawn beyond it, never the
  /// other way round.
  bool same_component(Vec2 a, Vec2 b) const override;

  const std::vector<Obstacle>& obstacles() const { return obstacles_; }

 private:
  struct Regions {
    Vec2 origin;  // node (0, 0)
    double spacing = 1.0;
    int nx = 0, ny = 0;
    std::vector<std::int32_t> label;  // per node, -1: blocked
  };
  const Regions& regions() const;
  std::int32_t region_of(Vec2 p) const;  // -1: blocked, or sees no node of its cell

  Box bounds_;
  std::vector<Obstacle> obstacles_;
  std::vector<Box> boxes_;  // obstacles_[i] lies inside boxes_[i]
  mutable std::once_flag regions_once_;
  mutable std::unique_ptr<Regions> regions_;
};

/// The smallest axis-aligned box holding the obstacle.
Box obstacle_bounding_box(const Obstacle& o);

/// True if p lies inside or on the obstacle.
bool obstacle_contains(const Obstacle& o, Vec2 p);
/// Distance from p to the obstacle (0 inside).
double obstacle_distance(const Obstacle& o, Vec2 p);
/// True if the closed segment [a, b] touches the obstacle.
bool obstacle_meets_segment(const Obstacle& o, Vec2 a, Vec2 b);

}  // namespace rbfnav
