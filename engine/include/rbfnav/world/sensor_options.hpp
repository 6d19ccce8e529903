// The robot's range sensor: the `sensor.*` parameters (parameters.hpp lists them).
#pragma once

namespace rbfnav {

/// The robot's one range sensor (range_sensor.hpp): rays from the robot
/// that stop at the first obstacle. Every sense of the robot reads it: the
/// reflex's ray ahead (robot.sensor_range), the proximity behind r_n
/// (robot.reward_radius), the rays to the candidates (reachable
/// candidates) and the scans graph planning maps from. Each of those
/// reaches at most `range`.
struct SensorOptions {
  /// How far a ray reaches (map units, > 0). Not in the paper.
  double range = 4.0;
  /// Rays of one scan, evenly spread over the full circle (>= 1): 64 are
  /// 5.6 degrees apart, 0.39 map units between neighbouring rays at range
  /// 4, below the mapping preset's lattice spacing (0.5), so no cell within
  /// range falls between two rays.
  int beams = 64;
  /// Scans are taken from the first position in each square of this side
  /// (map units, > 0; scan_schedule.hpp): 1 is R, one learning step's
  /// travel. Not in the paper.
  double scan_spacing = 1.0;
  /// true: a ray stops at the first obstacle. false, a control only: scans
  /// see through obstacles and report every lattice cell out to `range` as
  /// the map has it (the see-through sensing a result must not depend on);
  /// a run with it is not a learning result.
  bool line_of_sight = true;
};

}  // namespace rbfnav
