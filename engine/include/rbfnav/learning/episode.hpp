// What one episode (a learning epoch, an evaluation rollout, a baseline's
// rollout) did, the path it took, and its limits.
#pragma once

#include <vector>

#include "rbfnav/base/geometry.hpp"

namespace rbfnav {

/// What one epoch (or one evaluation rollout) did. Positions and lengths in
/// map units; steps, reflexes and escapes are counts.
struct EpisodeStats {
  Vec2 start;
  double straight_line = 0.0;     ///< start-to-target distance
  long learning_steps = 0;
  long simulation_steps = 0;
  double path_length = 0.0;
  int reflexes = 0;
  int escapes = 0;                ///< stuck-detector escapes
  std::vector<Vec2> escaped_at;   ///< where each escape began (the robot was stuck there)
  bool reached = false;
  /// The smallest clearance along the path, exact along every segment
  /// (World::segment_clearance): set by evaluation (score_path), 0 in
  /// learning epochs.
  double min_clearance = 0.0;
};

/// Positions of one episode (map units): the start, every learning step,
/// every reflex turn, and the end.
using Trajectory = std::vector<Vec2>;

/// Limits of one episode.
struct EpisodeLimits {
  long max_simulation_steps;
  /// Map units.
  double max_path_length;  ///< infinity: none
};

}  // namespace rbfnav
