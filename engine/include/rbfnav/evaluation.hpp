// Greedy evaluation of a network, without learning, from seeded random free
// starts. A rollout succeeds only if it reaches the target within a path
// budget: budget_factor * straight line + budget_extra_steps * R (options.eval),
// so a robot that wanders and arrives late counts as a failure.
#pragma once

#include <cstdint>
#include <vector>

#include "rbfnav/learner.hpp"

namespace rbfnav {

/// One rollout of an evaluation.
struct Rollout {
  EpisodeStats stats;
  double budget = 0.0;   ///< the path budget it had
  bool success = false;  ///< reached the target within the budget
};

struct EvalSummary {
  int starts = 0;
  double success_rate = 0.0;
  double mean_path_length = 0.0;    ///< over successful rollouts
  double mean_straight_line = 0.0;  ///< over successful rollouts
  double mean_path_ratio = 0.0;     ///< path / straight line, over successful rollouts
  double mean_reflexes = 0.0;       ///< over all rollouts
  double min_clearance = 0.0;       ///< smallest clearance along any rollout
  double mean_min_clearance = 0.0;  ///< each rollout's smallest clearance, averaged over all
  double mean_learning_steps = 0.0; ///< over successful rollouts
  std::vector<Rollout> rollouts;    ///< each one, in start order
};

/// Evaluates `net` (left unchanged) from options.eval.starts starts drawn with
/// `seed`; rollout i draws its reflex turns from its own stream of `seed`.
EvalSummary evaluate(const PrbfNetwork& net, const MapSpec& map, const ExperimentOptions& options,
                     std::uint64_t seed);

}  // namespace rbfnav
