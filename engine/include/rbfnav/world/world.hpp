// The world the robot moves in: a bounded 2D region with obstacles. The
// learner only asks these questions; it never sees a file format.
//
// The bounds are walls: a point outside them is blocked, and clearance counts
// the distance to them. Thread safety: all queries are const and safe to call
// concurrently.
#pragma once

#include <span>
#include <string>

#include "rbfnav/base/geometry.hpp"

namespace rbfnav {

class Rng;

class World {
 public:
  virtual ~World() = default;

  /// The region the robot may move in, in map units.
  virtual Box bounds() const = 0;
  /// True if p is outside the bounds or inside (or on the edge of) an obstacle.
  virtual bool blocked(Vec2 p) const = 0;
  /// True if the whole closed segment [a, b] is inside the bounds and touches
  /// no obstacle.
  virtual bool segment_free(Vec2 a, Vec2 b) const = 0;
  /// Distance from p to the nearest obstacle or bound; 0 if p is blocked.
  virtual double clearance(Vec2 p) const = 0;
  /// A lower bound on clearance(p), cheaper where the world can give one
  /// (grid worlds: O(1) from the distance transform, within 1.7 cells of
  /// the exact value); the default is clearance(p) itself.
  virtual double clearance_lower_bound(Vec2 p) const { return clearance(p); }
  /// A lower bound on the distance from p to free space (0 if p is free).
  /// The default, 0, never claims depth (vector worlds).
  virtual double obstacle_depth_lower_bound(Vec2 /*p*/) const { return 0.0; }
  /// True if a and b are free and a path through free space joins them.
  virtual bool same_component(Vec2 a, Vec2 b) const = 0;
  /// How far a ray from `from` along the unit vector `dir` runs before it
  /// touches an obstacle or a bound, up to `max` (map units, >= 0): the
  /// largest L <= max with segment_free(from, from + L dir), to within
  /// 1e-9 max; 0 if `from` is blocked. The default bisects on
  /// segment_free (about 30 tests for a ray that hits); grid worlds walk
  /// the cells along the ray.
  virtual double ray_length(Vec2 from, Vec2 dir, double max) const;
  /// ray_length(from, dirs[k], max) into out[k] for every k (out must hold
  /// dirs.size()): a scan. Grid worlds read the distance transform once for
  /// all the rays.
  virtual void ray_lengths(Vec2 from, std::span<const Vec2> dirs, double max, std::span<double> out) const;
  /// The smallest clearance along the closed segment [a, b] (map units),
  /// exact (the distance from the segment to the nearest obstacle or
  /// bound, up to rounding), or `below` if that is smaller: a caller after
  /// a minimum passes the best so far, and farther obstacles are not read.
  /// 0 if the segment touches an obstacle.
  virtual double segment_clearance(Vec2 a, Vec2 b, double below) const = 0;

  /// A uniformly drawn free point with clearance >= min_clearance, joined
  /// to `avoid` by free space (same_component) and at least min_distance
  /// from it (min_clearance, min_distance in map units). Throws
  /// std::runtime_error after max_tries failed draws (a map with no such
  /// point).
  Vec2 sample_free(Rng& rng, double min_clearance, Vec2 avoid, double min_distance,
                   int max_tries = 100000) const;
};

}  // namespace rbfnav
