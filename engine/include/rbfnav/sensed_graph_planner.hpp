// Planning on what the robot has sensed (issue 7, learner.graph_planning).
//
// The robot carries a short-range sensor: from every position it has been
// at, it sees, within learner.sensing_radius, which lattice centres of its
// network are blocked, and which free centres it can see (the straight line
// to them is free). The planner keeps that as a graph on the lattice:
//   - nodes: the lattice cells the robot has been in (at the first position
//     it had there) and the free centres it has seen;
//   - edges: between nodes of neighbouring lattice cells (8-neighbourhood)
//     whose straight line is free, worth gamma^(length / R);
//   - walls: the blocked centres it has seen;
//   - the frontier: lattice cells next to a node that it has neither been
//     in nor seen; they keep the network's value, which with optimistic
//     initial values is a straight path's (unexplored space stays inviting).
// After each epoch the planner solves the Bellman equation on that graph,
//   V(a) = r(a) + max( r_p + gamma V_T        (the target within R of a, in sight),
//                      gamma^(|a b| / R) V(b) over a's edges and frontier b )
// exactly, by a best-first (Dijkstra-like) search from the target and the
// frontier (r(a) = r_n within robot.reward_radius of an obstacle, else 0),
// and writes it into the network: y = V(a) for each node's neuron, y = 0
// (no return, and the narrow width of y <= 0) for each wall's. Neurons of
// unseen cells are left to the online TD updates.
//
// Why: the online updates lower the values of a dead end one visit at a
// time, and max backups over the network's smooth interpolation drift
// upward; neurons inside walls keep their optimistic values and leak them
// into the free space beside (docs/learning.md measures both). Set from the
// graph, the network holds each cell's value along the sensed free space,
// and the robot still only ever moves greedily on V.
//
// Thread safety: one per run (it grows with every epoch).
#pragma once

#include <cstdint>
#include <vector>

#include "rbfnav/options.hpp"
#include "rbfnav/prbf_network.hpp"
#include "rbfnav/text_map.hpp"

namespace rbfnav {

class SensedGraphPlanner {
 public:
  /// Plans on `map` (copied; its world is shared) for networks of
  /// `structure` (kept by shared pointer), with options.learner's
  /// sensing_radius, gamma and rewards and options.robot's reward and
  /// target radii.
  SensedGraphPlanner(const MapSpec& map, std::shared_ptr<const NetworkStructure> structure,
                     const ExperimentOptions& options);

  /// Senses from the positions of an epoch (map units): the first position
  /// in each lattice cell not visited before is remembered and sensed from.
  void sense(const std::vector<Vec2>& positions);
  /// Solves the graph and writes it into net (of the planner's structure);
  /// returns the nodes valued.
  std::size_t plan(PrbfNetwork& net);

  /// The positions sensed from, in order: with the options, the planner's
  /// whole state (checkpoints save it).
  const std::vector<Vec2>& memory() const { return memory_; }
  /// Rebuilds the planner from a checkpoint's memory, as sense() built it.
  void restore(const std::vector<Vec2>& memory);

  std::size_t nodes() const { return node_pos_.size(); }
  std::size_t walls() const { return walls_.size(); }

 private:
  static constexpr std::int32_t kNone = -1;
  enum : std::uint8_t { kUnknown = 0, kNode = 1, kWall = 2 };

  std::int64_t slot_of(Vec2 p) const;  // lattice cell of p, or -1 outside
  std::int32_t neuron_of(std::uint32_t slot) const;  // kNone if pruned
  void sense_from(Vec2 x, std::uint32_t slot);
  void add_node(std::uint32_t slot, Vec2 p);

  MapSpec map_;
  std::shared_ptr<const NetworkStructure> structure_;
  double sensing_radius_;
  double gamma_;
  double step_;  // R
  double reward_obstacle_;
  double reward_target_;
  double reward_radius_;
  double target_reach_;  // R + target radius

  std::vector<std::uint8_t> state_;      // per lattice slot
  std::vector<std::int32_t> node_of_;    // per lattice slot: node id or kNone
  std::vector<std::uint8_t> visited_;    // per lattice slot: sensed from
  std::vector<Vec2> memory_;
  // Per node:
  std::vector<Vec2> node_pos_;
  std::vector<std::uint32_t> node_slot_;
  std::vector<float> node_reward_;
  std::vector<std::uint8_t> node_sees_target_;
  std::vector<std::int32_t> edge_to_;    // 8 per node, kNone where no edge
  std::vector<double> edge_factor_;      // 8 per node
  std::vector<std::uint32_t> walls_;     // wall slots
  std::vector<double> value_;            // plan(): per node
};

}  // namespace rbfnav
