// Planning on what the robot has sensed (issue 7, learner.graph_planning).
//
// The robot carries a short-range sensor: from every position it has been
// at, it sees, within learner.sensing_radius, which lattice centres of its
// network are blocked, and which free centres it can see (the straight line
// to them is free). The planner keeps that as a graph on the lattice:
//   - nodes: the lattice cells the robot has been in (at the first position
//     it had there) and the free centres it has seen;
//   - edges: between nodes of neighbouring lattice cells whose straight line
//     is free, worth gamma^(length / R), length between the cells' centres;
//     16 neighbours (the 8 around and the 8 a knight's move away), so that
//     lattice paths are at most 2.7% longer than straight ones (8: 8.2%);
//   - walls: the blocked centres it has seen (the robot never stands there);
//   - the frontier: lattice cells next to a node (8-neighbourhood) that it
//     has neither been in nor seen; they keep the network's value, which
//     with optimistic initial values is a straight path's (unexplored space
//     stays inviting).
// After each epoch the planner solves the Bellman equation on that graph,
//   V(a) = r(a) + max( r_p + gamma V_T = V_T  (the target within R of a, in sight;
//                                              V_T = r_p / (1 - gamma), the fixed
//                                              point of the bootstrap there),
//                      gamma^(|a b| / R) V(b) over a's edges and frontier b )
// exactly, by a best-first (Dijkstra-like) search from the target and the
// frontier (r(a) = r_n within robot.reward_radius of an obstacle, else 0)
// and writes it into the network: y = V(a) for each node's neuron, V_T for
// the target's, and for each wall's the lowest planned value of the nodes
// beside it (0 if none): no longer the optimistic value that would leak
// through the wall, and no hole either (walls at 0 dent V around every
// small obstacle: tb3_sandbox 1.00 -> 0.10, random512 0.60 -> 0.03).
// Neurons of unseen cells are left to the online TD updates.
//
// Re-planning starts from the last plan: each node keeps the seed (the
// node whose own offer, the target in sight or a frontier step, its best
// path starts from) and the offer itself. Nodes whose seed now offers less
// (the frontier moved on, or the network's value there fell) lose their
// values; every other value is still a path's (edges and rewards never
// change, only new ones come) and the search starts only from the new
// nodes, the nodes that lost their values and the seeds that grew. It
// gives what a plan from nothing gives (a test: within 1e-12 relative,
// env1's runs byte for byte), at a fraction of the nodes expanded: 0.37 of
// them over a 200-epoch lak303d run (seed 1), 0.40 over env1's.
//
// When: a plan still reads every node (seeds, values, writing them), so
// the learner plans after an epoch only if it has sensed something new
// since its last plan and the epochs since made at least
// learner.replan_steps_per_node learning steps per node (0: after every
// epoch). With the default 0.1 a plan's cost per learning step stays
// bounded however large the sensed space grows. Once the robot stops
// finding new space (a map it has covered) plans stop. Between plans the
// new cells' neurons are left to the online updates, and the planned ones
// are set back to their planned values after every epoch.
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
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "rbfnav/options.hpp"
#include "rbfnav/prbf_network.hpp"
#include "rbfnav/text_map.hpp"

namespace rbfnav {

namespace detail {
class IndexedMaxHeap;
}

class SensedGraphPlanner {
 public:
  /// Plans on `map` (copied; its world is shared) for networks of
  /// `structure` (kept by shared pointer), with options.learner's
  /// sensing_radius, gamma and rewards and options.robot's reward and
  /// target radii.
  SensedGraphPlanner(const MapSpec& map, std::shared_ptr<const NetworkStructure> structure,
                     const ExperimentOptions& options);
  ~SensedGraphPlanner();

  /// Senses from the positions of an epoch (map units): the first position
  /// in each lattice cell not visited before is remembered and sensed from.
  void sense(const std::vector<Vec2>& positions);
  /// Solves the graph and writes it into net (of the planner's structure,
  /// holding the last plan's values: only what changed since is written,
  /// or everything with learner.planning_sweeps > 0, whose Dyna sweeps move
  /// values anywhere);
  /// returns the nodes valued.
  std::size_t plan(PrbfNetwork& net);
  /// After an epoch of `learning_steps`: sense(positions), then plan(net)
  /// if it is due (above); if not, the last plan's values are written again
  /// (the epoch's online updates moved them). moved: the neurons the epoch's
  /// updates moved (MovedNeurons), if known and each within the cutoff of
  /// one of the positions (the nearest rule, or supports cut at
  /// trace_threshold): only those are set back (and the walls sensed since
  /// the last plan near the positions), the same network as without, where
  /// the whole cutoff windows around the positions are scanned (always with
  /// learner.planning_sweeps > 0: Dyna sweeps move values elsewhere too).
  /// Returns the nodes valued by a new plan (0: none).
  std::size_t sense_and_plan(const std::vector<Vec2>& positions, long learning_steps, PrbfNetwork& net,
                             const std::vector<std::uint32_t>* moved = nullptr);

  /// When the last plan was: with the memory, the planner's state.
  struct Clock {
    long steps_since_plan = 0;     ///< learning steps since the last plan
    std::size_t sensed_at_plan = 0;  ///< sensed() at the last plan
  };
  Clock clock() const { return clock_; }

  /// The last plan, per node (nodes are numbered in the order they were
  /// sensed; nodes sensed since are not in it): what the next plan starts
  /// from. value -inf: no value; root: the node whose own offer (the target
  /// in sight, or the frontier) the best path starts from, -1 with no value;
  /// seed: each node's own offer then (-inf: none).
  /// walls: the walls sensed then (the first ones of walls-in-order).
  struct Plan {
    std::vector<double> value;
    std::vector<std::int32_t> root;
    std::vector<double> seed;
    std::size_t walls = 0;
  };
  Plan last_plan() const { return {g_.value, g_.root, g_.seed, g_.walls_at_plan}; }

  /// The positions sensed from, in order: with the clock, the last plan and
  /// the options, the planner's whole state (checkpoints save them).
  const std::vector<Vec2>& memory() const { return g_.memory; }
  /// Rebuilds the planner from a checkpoint's memory, clock and last plan,
  /// as sense() and sense_and_plan() built them. Throws
  /// std::invalid_argument if the plan does not fit the memory's graph.
  void restore(const std::vector<Vec2>& memory, const Clock& clock, Plan plan);
  /// The same without a plan: the next plan starts from nothing.
  void restore(const std::vector<Vec2>& memory, const Clock& clock);

  /// What the robot knows of lattice slot s (row-major, the layout's lattice).
  enum class Cell : std::uint8_t { Unknown, Free, Wall };
  Cell cell(std::size_t s) const {
    return g_.state[s] == kNode ? Cell::Free : g_.state[s] == kWall ? Cell::Wall : Cell::Unknown;
  }

  std::size_t nodes() const { return g_.node_pos.size(); }
  /// Cells sensed: nodes plus walls.
  std::size_t sensed() const { return g_.node_pos.size() + g_.walls.size(); }
  std::size_t walls() const { return g_.walls.size(); }

 private:
  static constexpr std::int32_t kNone = -1;
  static constexpr double kNoValue = -std::numeric_limits<double>::infinity();  // a node without a value
  static constexpr double kFreeSlack = 1e-9;  // map units: rounding of clearance tests
  enum : std::uint8_t { kUnknown = 0, kNode = 1, kWall = 2 };

  std::int64_t slot_of(Vec2 p) const;  // lattice cell of p, or -1 outside
  std::int32_t neuron_of(std::uint32_t slot) const;  // kNone if pruned
  // The slot in direction k from the slot in column i, row j; -1 off the lattice.
  std::int64_t neighbour_of(int i, int j, int k) const;
  // The node across edge k of the node in `slot` (the edge exists).
  std::int32_t node_across(std::uint32_t slot, int k) const;
  void sense_from(Vec2 x, std::uint32_t slot);
  void add_node(std::uint32_t slot, Vec2 p);
  void mark_known(int i, int j);  // the slot in column i, row j: no longer frontier for its neighbours
  std::size_t write(PrbfNetwork& net);  // what the plan changed, and the walls beside and new
  void mark_changed(std::size_t node);   // before its value changes
  double wall_value(std::uint32_t slot) const;  // the lowest planned value beside it, else 0
  void write_near(const std::vector<Vec2>& positions, PrbfNetwork& net);  // the same, near positions
  // The same for the `moved` neurons and the unwritten walls near positions.
  void write_moved(const std::vector<Vec2>& positions, const std::vector<std::uint32_t>& moved, PrbfNetwork& net);
  void epoch_cells(const std::vector<Vec2>& positions);  // cells_: the positions' cells, sorted, distinct
  int window_radius() const;  // lattice cells: a neuron within the cutoff of p is that near p's cell
  bool near_epoch_cells(std::uint32_t slot, int r) const;  // within r cells of one of cells_ (each axis)
  // Slot s (known, with a neuron p) set back to its planned value.
  void restore_slot(std::size_t s, std::int32_t p, double* y) const;

  MapSpec map_;
  std::shared_ptr<const NetworkStructure> structure_;
  double sensing_radius_;
  double gamma_;
  double step_;  // R
  double reward_obstacle_;
  double reward_target_;
  double reward_radius_;
  double target_reach_;  // R + target radius
  double line_reach_;    // the longest straight line add_node tests (an edge, the target in sight)
  double replan_steps_per_node_;
  bool full_writes_;  // learner.planning_sweeps > 0: Dyna sweeps move planned values anywhere
  Clock clock_;
  double edge_factor_[16];  // gamma^(length / R) per direction
  std::int64_t slot_step_[16];  // the slot across direction k: slot + slot_step_[k]

  // What the robot has sensed, and the last plan: everything restore()
  // rebuilds, reset at once by assigning a fresh Graph.
  struct Graph {
    explicit Graph(std::size_t slots = 0) : state(slots, kUnknown), node_of(slots, kNone), visited(slots, 0) {}
    std::vector<std::uint8_t> state;      // per lattice slot
    std::vector<std::int32_t> node_of;    // per lattice slot: node id or kNone
    std::vector<std::uint8_t> visited;    // per lattice slot: sensed from
    std::vector<Vec2> memory;
    // Per node:
    std::vector<Vec2> node_pos;
    std::vector<std::uint32_t> node_slot;
    std::vector<float> node_reward;
    std::vector<std::uint8_t> node_sees_target;
    std::vector<std::uint16_t> node_edges;     // bit k: an edge in direction k
    std::vector<std::uint8_t> node_frontier;   // bit k < 8: the neighbour in direction k is unknown
    std::vector<std::uint32_t> walls;          // wall slots
    std::vector<std::uint32_t> unwritten;      // wall slots sensed since the last plan, not yet written by write_moved()
    // The last plan, per node (plan() extends them to new nodes):
    std::vector<double> value;                 // its value (-inf: none)
    std::vector<std::int32_t> root;            // the seed node its best path starts from
    std::vector<double> seed;                  // what it offered on its own (target, frontier)
    std::vector<std::uint32_t> seed_nodes;     // the nodes that may offer something on their own, by id
    std::size_t walls_at_plan = 0;             // walls written by the last plan
    std::size_t valued = 0;                    // nodes (with neurons) valued by it
  };
  Graph g_;
  // plan() scratch: nodes whose seed fell, seeds that grew.
  std::vector<std::uint8_t> dead_;           // per node, cleared through dead_list_
  std::vector<std::uint32_t> dead_list_;
  std::vector<std::uint32_t> todo_;
  std::vector<std::uint32_t> lost_;          // nodes without a value: lost, then new
  std::unique_ptr<detail::IndexedMaxHeap> heap_;  // kept: a fresh one's per-node positions cost every plan
  std::vector<std::uint8_t> changed_flag_;   // per node, cleared by write()
  std::vector<std::uint32_t> changed_;
  // write_near() scratch: the epoch's cells, a row's window spans.
  std::vector<std::uint32_t> cells_;
  std::vector<std::pair<int, int>> spans_;
};

}  // namespace rbfnav
