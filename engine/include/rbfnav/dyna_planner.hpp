// Dyna-style planning sweeps (issue 7): between epochs the learner replays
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
// Thread safety: one per run (its memory grows with every epoch).
#pragma once

#include <cstdint>
#include <unordered_set>
#include <vector>

#include "rbfnav/candidate_search.hpp"
#include "rbfnav/options.hpp"
#include "rbfnav/prbf_network.hpp"
#include "rbfnav/text_map.hpp"

namespace rbfnav {

class DynaPlanner {
 public:
  /// Plans on `map` (copied; its world is shared) with options.learner's
  /// planning_sweeps, planning_step, candidates, gamma and rewards.
  DynaPlanner(const MapSpec& map, const ExperimentOptions& options);

  /// Remembers the positions (map units) an epoch passed through: the first
  /// of each neuron cell (nearest neuron) of net is kept.
  void remember(const std::vector<Vec2>& positions, const PrbfNetwork& net);
  /// Runs options.learner.planning_sweeps sweeps over the memory; returns
  /// the backups made.
  std::size_t sweep(PrbfNetwork& net);

  /// The remembered positions, in the order they were first seen: with the
  /// options, the planner's whole state (checkpoints save it).
  const std::vector<Vec2>& memory() const { return memory_; }
  /// Replaces the memory (a checkpoint's), as remember() would have built it.
  void restore(std::vector<Vec2> memory, const PrbfNetwork& net);

 private:
  MapSpec map_;
  ExperimentOptions options_;
  CandidateSearch search_;
  std::vector<Vec2> memory_;
  std::unordered_set<std::uint32_t> cells_;
  EvalWorkspace ws_;
};

}  // namespace rbfnav
