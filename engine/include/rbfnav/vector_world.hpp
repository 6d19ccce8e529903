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

#include <variant>
#include <vector>

#include "rbfnav/world.hpp"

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

  const std::vector<Obstacle>& obstacles() const { return obstacles_; }

 private:
  Box bounds_;
  std::vector<Obstacle> obstacles_;
  std::vector<Box> boxes_;  // obstacles_[i] lies inside boxes_[i]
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
