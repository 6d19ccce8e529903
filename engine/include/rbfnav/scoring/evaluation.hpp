// Evaluation of a policy, without learning, from seeded random free starts:
// the learned greedy policy on V, the potential field baseline or the D*
// Lite baseline, on the same starts. Each start is scored against the any-angle shortest path to
// the target (shortest_path.hpp). A rollout succeeds only if it reaches the
// target within a path budget: budget_factor * shortest + budget_extra_steps
// * R (options.eval), so a robot that wanders and arrives late counts as a
// failure.
//
// Thread safety: evaluate() copies the network and only reads the map, so calls on
// distinct threads (same network and map, any seeds) are safe.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rbfnav/learning/learner.hpp"
#include "rbfnav/world/shortest_path.hpp"

namespace rbfnav {

/// One rollout of an evaluation. Lengths in map units.
struct Rollout {
  EpisodeStats stats;
  /// The path driven: the robot moves straight between these points (its
  /// start, every learning step or heading change, every reflex, its end).
  Trajectory path;
  double shortest = 0.0;    ///< any-angle shortest path length from the start
  double budget = 0.0;      ///< the path budget it had
  double path_ratio = 0.0;  ///< path length / (shortest - target radius), if reached
  bool success = false;     ///< reached the target within the budget
};

/// Lengths and clearances in map units; reflexes and learning steps are counts.
struct EvalSummary {
  /// Rollouts: options.eval.starts.
  int starts = 0;
  /// Rollouts that reached the target within the budget. The figures "over
  /// successful rollouts" mean nothing without one (0 here, null in JSON).
  int successes = 0;
  /// Successes / starts, in [0, 1].
  double success_rate = 0.0;
  double mean_path_length = 0.0;     ///< over successful rollouts
  double mean_straight_line = 0.0;   ///< over successful rollouts
  double mean_shortest_path = 0.0;   ///< over successful rollouts
  double mean_straight_ratio = 0.0;  ///< path / straight line, over successful rollouts
  /// path / (shortest path - target radius), over successful rollouts: 1 is
  /// a perfect path (the least any path travels to enter the target disc).
  double mean_path_ratio = 0.0;
  double worst_path_ratio = 0.0;     ///< the largest, over successful rollouts
  double mean_reflexes = 0.0;        ///< over all rollouts
  /// Smallest clearance along any rollout, exact along every segment of
  /// its path (path_min_clearance).
  double min_clearance = 0.0;
  double mean_min_clearance = 0.0;   ///< each rollout's smallest clearance, averaged over all
  double mean_learning_steps = 0.0;  ///< over successful rollouts
  /// `starts` entries.
  std::vector<Rollout> rollouts;     ///< each one, in start order
};

/// Evaluates `net` (left unchanged) from options.eval.starts starts drawn with
/// `seed`; rollout i draws its reflex turns from its own stream of `seed`.
/// field: the map's AnyAngleField (computed here if null), only read during
/// the call. Throws std::runtime_error if the starts cannot be drawn
/// (World::sample_free).
EvalSummary evaluate(const PrbfNetwork& net, const MapSpec& map, const ExperimentOptions& options,
                     std::uint64_t seed, const AnyAngleField* field = nullptr);

/// The same starts and scoring, under the potential field baseline.
EvalSummary evaluate_potential_field(const MapSpec& map, const ExperimentOptions& options, std::uint64_t seed,
                                     const AnyAngleField* field = nullptr);

class DStarLiteRobot;

/// The same starts and scoring, under the D* Lite baseline
/// (dstar_lite_robot.hpp). mapped: null, every rollout is a first traversal
/// (a robot that knows nothing of the map); else every rollout starts from
/// a copy of *mapped (what it mapped before: for instance over the training
/// starts), which is left unchanged. *mapped must read map's world.
EvalSummary evaluate_dstar_lite(const MapSpec& map, const ExperimentOptions& options, std::uint64_t seed,
                                const AnyAngleField* field = nullptr, const DStarLiteRobot* mapped = nullptr);

/// The smallest clearance along the polyline (map units), exact to 1e-7
/// along every segment (World::segment_clearance); the clearance of its one
/// point if it has one, infinity if empty.
double path_min_clearance(const World& world, const Trajectory& path);

}  // namespace rbfnav
