// Dyna-style planning sweeps: between epochs the learner replays
// what it has seen. It remembers one visited position per neuron cell (the
// positions its epochs passed through), and each sweep backs up V at every
// remembered position, nearest the target first, with the same greedy
// search the robot uses online:
//   V(x) <- r(x) + gamma * max over reachable candidates c of V(c)
//   (r_p + gamma V(target) where the target is within one step)
// clamped to the value of a straight path from x, r_p / (1 - gamma)
// gamma^(|x - target| / R), which no path beats (max backups over
// interpolated values would otherwise drift upward), as a normalized
// semi-gradient update over x's support that moves V(x) by
// learner.planning_step of the difference, no traces. (The online rule's
// eta * delta * phi moves V(x) by only eta sum phi^2 of it, a few percent
// for the default widths: value iteration would crawl.)
// This is value iteration over the visited part of the map, so values
// propagate along the free space without the robot walking every path
// again; the reward r(x) is r_n where x is within robot.reward_radius of an
// obstacle, else 0, as online.
//
// What it knows of each remembered position is what the robot's sensor read
// there when it was remembered (the robot stood there): the proximity behind
// r(x), the rays to the candidates (which are reachable) and to the target
// (in sight). Replays read those, never the map.
//
// Thread safety: one per run (its memory grows with every epoch).
#pragma once

#include <cstdint>
#include <unordered_set>
#include <vector>

#include "rbfnav/learning/candidate_search.hpp"
#include "rbfnav/learning/options.hpp"
#include "rbfnav/network/prbf_network.hpp"

namespace rbfnav {

/// What the Dyna planner takes of an experiment's options.
struct DynaOptions {
  // Every field is filled by from(): the values are the parameter table's,
  // not repeated here.
  int sweeps = 0;  ///< learner.planning_sweeps
  double step = 0;  ///< learner.planning_step
  double gamma = 0;  ///< learner.gamma
  double reward_obstacle = 0;  ///< learner.reward_obstacle (r_n)
  double reward_target = 0;  ///< learner.reward_target (r_p)
  double reward_radius = 0;  ///< robot.reward_radius, map units
  double target_radius = 0;  ///< robot.target_radius, map units
  double search_radius = 0;  ///< R, map units
  // The greedy search's (learner.candidates, reachable candidates, search.*).
  int candidates = 0;
  bool reachable_candidates = false;
  double candidate_reach = 0;  ///< ExperimentOptions::candidate_reach()
  SearchOptions search;

  static DynaOptions from(const ExperimentOptions& options);
};

class DynaPlanner {
 public:
  /// Plans toward `target` with what `sensor` (kept by reference: it must
  /// outlive the planner) reads at the remembered positions.
  DynaPlanner(const RangeSensor& sensor, Vec2 target, const DynaOptions& options);

  /// Remembers the positions (map units) an epoch passed through: the first
  /// of each neuron cell (nearest neuron) of net is kept, with the sensor's
  /// readings there.
  void remember(const std::vector<Vec2>& positions, const PrbfNetwork& net);
  /// Runs options.sweeps sweeps over the memory; returns
  /// the backups made.
  std::size_t sweep(PrbfNetwork& net);

  /// The remembered positions, in the order they were first seen: with the
  /// options, the planner's whole state (checkpoints save it).
  const std::vector<Vec2>& memory() const { return memory_; }
  /// Replaces the memory (a checkpoint's), as remember() would have built it.
  void restore(std::vector<Vec2> memory, const PrbfNetwork& net);

 private:
  const RangeSensor& sensor_;
  Vec2 target_;
  DynaOptions options_;
  CandidateSearch search_;
  std::vector<Vec2> memory_;
  // Per remembered position, what the sensor read there: r(x), the target
  // in sight, and the admissible candidates (candidates_[first_[k] ..
  // first_[k + 1])).
  std::vector<float> reward_;
  std::vector<std::uint8_t> sees_target_;
  std::vector<std::uint32_t> first_{0};
  std::vector<std::int32_t> candidates_;
  std::unordered_set<std::uint32_t> cells_;
  EvalWorkspace ws_;
};

}  // namespace rbfnav
