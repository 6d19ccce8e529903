// The robot's one sensor, and the only way anything that learns sees the
// world. A 2D range sensor: a ray from the robot's position runs straight
// until it touches an obstacle or the map's bounds, or reaches the range;
// what it reports is how far it ran. Along the ray the space is free; where
// it stopped short of the range there is an obstacle; behind that point
// nothing is known. Every sense of the robot is a reading of it:
//   - the reflex: the ray straight ahead, robot.sensor_range long (the
//     paper's "sensors see an obstacle on the way");
//   - the proximity behind r_n: the distance to the nearest obstacle when
//     it is within reach (the shortest ray of a dense scan: the nearest
//     obstacle point is always in sight, since anything on the way to it
//     would be nearer);
//   - reachable candidates: the ray toward each candidate of the greedy
//     search;
//   - a scan (graph planning's mapping): sensor.beams rays evenly spread
//     over the circle, each up to sensor.range.
// No reading reaches past `range` (validate() checks every length asked of
// it), so two maps that differ only farther than that from everywhere the
// robot has been give the robot the same readings.
//
// The ground-truth World stays inside: the learner holds a RangeSensor,
// never the World. Thread safety: immutable; const queries are safe
// concurrently (the World's are).
#pragma once

#include <memory>
#include <vector>

#include "rbfnav/base/geometry.hpp"
#include "rbfnav/world/sensor_options.hpp"
#include "rbfnav/world/world.hpp"

namespace rbfnav {

class RangeSensor {
 public:
  /// Reads `world` (shared) with options' range and beams.
  RangeSensor(std::shared_ptr<const World> world, const SensorOptions& options);

  /// Map units.
  double range() const { return range_; }
  int beams() const { return static_cast<int>(beam_dirs_.size()); }
  /// Unit vector of beam k of a scan, at angle 2 pi k / beams().
  Vec2 beam_direction(int k) const { return beam_dirs_[static_cast<std::size_t>(k)]; }
  /// The map's extent (the network's lattice covers it: the robot knows
  /// where the map ends, not what is in it).
  Box bounds() const { return bounds_; }

  /// How far the ray from p along the unit vector dir runs free, up to
  /// min(max, range()) (map units).
  double ray(Vec2 p, Vec2 dir, double max) const;
  /// True if the ray from p toward q reaches q: the segment [p, q] is free.
  /// Needs |q - p| <= range() (throws std::logic_error otherwise: a reading
  /// the sensor cannot make).
  bool reaches(Vec2 p, Vec2 q) const;
  /// The distance from p to the nearest obstacle if that is below `reach`,
  /// else a value >= reach (map units; reach <= range(), else
  /// std::logic_error).
  double proximity(Vec2 p, double reach) const;
  /// A cheap lower bound on proximity(p, range()) (map units), for skipping
  /// readings whose outcome it already decides; never more than range().
  double proximity_lower_bound(Vec2 p) const;
  /// One scan from p: lengths[k] is beam k's ray length (resized to beams()).
  void scan(Vec2 p, std::vector<double>& lengths) const;

  /// sensor.line_of_sight: false makes scans see through obstacles (a
  /// control, never a learning result).
  bool line_of_sight() const { return line_of_sight_; }
  /// Without line of sight only (else std::logic_error): whether p is
  /// blocked, wherever it is, as the see-through control reads the map.
  bool see_through_blocked(Vec2 p) const;

 private:
  std::shared_ptr<const World> world_;
  bool line_of_sight_;
  double range_;
  Box bounds_;
  std::vector<Vec2> beam_dirs_;
};

}  // namespace rbfnav
