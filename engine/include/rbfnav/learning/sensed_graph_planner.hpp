// Planning on the map the robot's sensor builds (learner.graph_planning):
// from the first position it has in each square of sensor.scan_spacing the
// robot scans with its range sensor; the planner keeps an occupancy map of
// the lattice cells (free where a ray ran, a wall just past where a ray
// stopped, unknown everywhere else, and a reward of r_n within
// robot.reward_radius of a stopping point), derives a graph (free cells in
// 16 directions, the frontier of unknown cells beside them, the walls and
// the layers of unknown cells behind them out to the network's cutoff),
// solves the Bellman equation on it exactly, and writes the values into the
// network's neurons (nodes, walls, the layers behind walls; V_T at the
// target). Neurons of unknown cells are left to the online TD updates.
// When it plans: after an epoch if the map changed and the epochs since made
// learner.replan_steps_per_node learning steps per node. The design and its
// reasons: docs/design/graph_planner.md.
//
// What it knows: nothing here reads the World, only the sensor's readings.
// Two maps that differ only where no ray has reached give the same map and
// the same plans; every plan starts from nothing, so a plan is a function of
// the map and the network alone (a resumed run plans the same bits).
//
// Thread safety: one per run (it grows with every epoch).
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "rbfnav/learning/options.hpp"
#include "rbfnav/network/prbf_network.hpp"
#include "rbfnav/world/range_sensor.hpp"
#include "rbfnav/learning/scan_schedule.hpp"

namespace rbfnav {

namespace detail {
class IndexedMaxHeap;
}

/// What the planner takes of an experiment's options.
struct GraphPlannerOptions {
  double gamma = 0.9;                 ///< learner.gamma
  double step = 1.0;                  ///< R, map units
  double reward_obstacle = -0.1;      ///< learner.reward_obstacle (r_n)
  double reward_target = 2.5;         ///< learner.reward_target (r_p)
  double reward_radius = 0.3;         ///< robot.reward_radius, map units
  double target_radius = 0.3;         ///< robot.target_radius, map units
  double replan_steps_per_node = 0.1; ///< learner.replan_steps_per_node
  double scan_spacing = 1.0;          ///< sensor.scan_spacing, map units
  bool full_writes = false;           ///< learner.planning_sweeps > 0: Dyna sweeps move planned values anywhere

  /// The values of these keys in `options` (R: options.search_radius()).
  static GraphPlannerOptions from(const ExperimentOptions& options);
};

class SensedGraphPlanner {
 public:
  /// Maps with `sensor` (kept by reference: it must outlive the planner)
  /// and plans toward `target` for networks of `structure` (kept by shared
  /// pointer).
  SensedGraphPlanner(const RangeSensor& sensor, Vec2 target, std::shared_ptr<const NetworkStructure> structure,
                     const GraphPlannerOptions& options);
  ~SensedGraphPlanner();

  /// Scans from the positions of an epoch (map units): from the first
  /// position in each square of the scan schedule not scanned from before.
  void sense(const std::vector<Vec2>& positions);
  /// Solves the graph and writes it into net (of the planner's structure);
  /// returns the nodes valued.
  std::size_t plan(PrbfNetwork& net);
  /// The plan a trained robot follows (Learner::finish_training with
  /// learner.exploit_final_plan): as plan(), but no step onto an unknown
  /// cell is offered (the frontier's optimism sends a learning robot to
  /// explore; in a fixed V it holds the robot against walls it never
  /// sensed), so only paths through cells known free lead to the
  /// target; then every cell within the network's cutoff of the valued ones
  /// (unknown, behind walls, or free without a known path) takes, layer by
  /// layer, the lowest value beside it. Returns the nodes valued.
  std::size_t plan_to_exploit(PrbfNetwork& net);
  /// After an epoch of `learning_steps`: sense(positions), then the last
  /// plan's values are written again where the epoch's online updates moved
  /// them (moved: the neurons they moved (MovedNeurons), if known and each
  /// within the cutoff of one of the positions: the nearest rule, or
  /// supports cut at trace_threshold; else the cutoff windows around the
  /// positions are scanned, as always with learner.planning_sweeps > 0,
  /// whose Dyna sweeps move values elsewhere too), and the walls mapped
  /// since the last plan get theirs; then plan(net) if it is due (above).
  /// Returns the nodes valued by a new plan (0: none).
  std::size_t sense_and_plan(const std::vector<Vec2>& positions, long learning_steps, PrbfNetwork& net,
                             const std::vector<std::uint32_t>* moved = nullptr);

  /// When the last plan was: with the memory and the last plan, the
  /// planner's state.
  struct Clock {
    long steps_since_plan = 0;       ///< learning steps since the last plan
    std::size_t changes_at_plan = 0;  ///< changes() at the last plan
    std::size_t walls_at_plan = 0;    ///< walls() at the last plan
  };
  Clock clock() const { return clock_; }

  /// The last plan's value per node (nodes numbered in the order their cells
  /// became free; -inf: no value). Nodes mapped since are not in it.
  const std::vector<double>& last_plan() const { return value_; }

  /// The positions scanned from, in order: with the clock, the last plan and
  /// the options, the planner's whole state (checkpoints save them).
  const std::vector<Vec2>& memory() const { return memory_; }
  /// Rebuilds the planner from a checkpoint's memory, clock and last plan,
  /// as sense() and sense_and_plan() built them. Throws
  /// std::invalid_argument if the plan or clock does not fit the memory's
  /// map.
  void restore(const std::vector<Vec2>& memory, const Clock& clock, std::vector<double> plan);
  /// The same without a plan (none yet).
  void restore(const std::vector<Vec2>& memory, const Clock& clock) { restore(memory, clock, {}); }

  /// What the robot knows of lattice slot s (row-major, the layout's lattice).
  enum class Cell : std::uint8_t { Unknown, Free, Wall };
  Cell cell(std::size_t s) const { return state_[s] == kShadow ? Cell::Unknown : static_cast<Cell>(state_[s]); }
  /// The cell holding p (map units); Unknown outside the lattice.
  Cell cell_at(Vec2 p) const {
    const std::int64_t s = slot_of(p);
    return s < 0 ? Cell::Unknown : cell(static_cast<std::size_t>(s));
  }
  /// Unknown cells behind the walls at the last plan (above).
  std::size_t behind_walls() const { return shadows_.size(); }

  /// Free cells (nodes).
  std::size_t nodes() const { return free_; }
  /// Cells known: free cells plus walls.
  std::size_t sensed() const { return free_ + walls_.size(); }
  std::size_t walls() const { return walls_.size(); }
  /// Changes of the map so far (a cell found free or a wall, a free cell
  /// found to be a wall): the plan is due only after one.
  std::size_t changes() const { return changes_; }
  /// Rays cast so far.
  std::size_t rays() const { return rays_; }

 private:
  static constexpr std::int32_t kNone = -1;
  static constexpr double kNoValue = -std::numeric_limits<double>::infinity();  // a node without a value
  // kShadow: unknown, behind the walls (set by derive_graph(), until the next).
  enum : std::uint8_t { kUnknown = 0, kFree = 1, kWall = 2, kShadow = 3 };

  std::int64_t slot_of(Vec2 p) const;  // lattice cell of p, or -1 outside
  Vec2 slot_centre(std::uint32_t slot) const;  // map units
  std::int32_t neuron_of(std::uint32_t slot) const;  // kNone if pruned
  // The slot in direction k from the slot in column i, row j; -1 off the lattice.
  std::int64_t neighbour_of(int i, int j, int k) const;
  bool is_free(int i, int j) const;  // (off the lattice: no)
  void scan_from(Vec2 x);
  void mark_free(std::uint32_t slot);
  void mark_wall(std::uint32_t slot);
  void mark_hit(Vec2 q);  // a ray stopped at q
  // Calls f(i, j) for the lattice cells the segment [a, b] runs through, in
  // order (cells off the lattice too).
  template <class F>
  void cells_on_segment(Vec2 a, Vec2 b, F&& f) const;
  // The graph of the current map, per node: edges, frontier, reward,
  // target in sight.
  void derive_graph();
  void seed_own_offers(const PrbfNetwork& net, double floor, double target_offer);  // plan: into value_ and the heap
  void propagate_values(double floor);  // plan: the best-first search over the edges
  void rebuild_shadows();  // the layers of unknown cells behind the walls; changed cells into dirty_
  void rederive_nodes(std::int64_t target_slot);  // the nodes near a dirty cell, and the new ones
  void derive_node(std::size_t a, std::int64_t target_slot);  // node a's entries, from the map
  std::size_t write(PrbfNetwork& net);  // every valued node and wall
  void write_pessimistic_fringe(PrbfNetwork& net);  // plan_to_exploit's layers around the valued cells
  double wall_value(std::uint32_t slot) const;  // the lowest planned value beside it, else 0
  double target_value() const { return reward_target_ / (1.0 - gamma_); }  // V_T, the target neuron's
  double shadow_value(std::uint32_t slot) const;  // the lowest of the walls and earlier shadows beside it, else 0
  void restore_slot(std::size_t s, std::int32_t p, double* y) const;  // known slot s, neuron p: its planned value
  void write_near(const std::vector<Vec2>& positions, PrbfNetwork& net);
  void write_moved(const std::vector<std::uint32_t>& moved, PrbfNetwork& net);
  void write_new_walls(PrbfNetwork& net);  // the walls mapped since the last plan

  const RangeSensor& sensor_;
  Vec2 target_;
  std::shared_ptr<const NetworkStructure> structure_;
  double gamma_;
  double step_;  // R
  double reward_obstacle_;
  double reward_target_;
  double reward_radius_;
  double target_radius_;
  double target_reach_;  // R + target radius
  double replan_steps_per_node_;
  bool full_writes_;  // learner.planning_sweeps > 0: Dyna sweeps move planned values anywhere
  bool exploit_ = false;  // inside plan_to_exploit: no frontier offers
  Clock clock_;
  double edge_factor_[16];      // gamma^(length / R) per direction
  std::int64_t slot_step_[16];  // the slot across direction k: slot + slot_step_[k]

  // The map: everything restore() rebuilds from the memory.
  std::vector<std::uint8_t> state_;     // per lattice slot
  ScanSchedule scans_;  // where it scanned from
  std::vector<std::uint8_t> near_hit_;  // per lattice slot: a ray stopped within the reward radius of its centre
  std::vector<std::int32_t> node_of_;   // per lattice slot: node id (kept when the cell became a wall), or kNone
  std::vector<std::uint32_t> node_slot_;  // per node id (a node whose cell became a wall is dead)
  std::vector<std::uint32_t> walls_;      // wall slots, in the order they were found
  std::vector<std::uint32_t> shadows_;    // the cells behind the walls at the last plan, layer by layer
  std::vector<std::int32_t> shadow_at_;   // per lattice slot: its index in shadows_, or kNone
  std::vector<double> shadow_y_;          // per shadow: the value the last write gave it
  int shadow_layers_ = 1;                 // layers behind a wall's face: the cutoff in cells
  std::vector<Vec2> memory_;
  std::size_t free_ = 0;
  std::size_t changes_ = 0;
  std::size_t rays_ = 0;
  std::vector<double> scan_;  // one scan's ray lengths

  // The graph (derive_graph()) and the last plan, per node id.
  std::vector<std::uint16_t> edges_;    // bit k: an edge in direction k
  std::vector<std::uint8_t> frontier_;  // bit k < 8: the neighbour in direction k is unknown (with a neuron)
  std::vector<float> reward_;
  std::vector<std::uint8_t> sees_target_;
  std::vector<double> value_;  // the last plan
  // What changed since the last derivation (slots: a cell found free or a
  // wall, a reward radius hit, a shadow gained or lost); the nodes it covered.
  std::vector<std::uint32_t> dirty_;
  std::size_t derived_nodes_ = 0;  // 0: derive every node next time
  std::vector<std::uint32_t> node_stamp_;  // per node: stamp_ when derived this time
  std::uint32_t stamp_ = 0;
  std::vector<std::uint32_t> old_shadows_;  // derive_graph() scratch
  std::vector<std::uint8_t> was_shadow_;    // per slot, derive_graph() scratch
  std::unique_ptr<detail::IndexedMaxHeap> heap_;  // kept: a fresh one's per-node positions cost every plan
  // write_near() scratch: the epoch's cells, a row's window spans.
  std::vector<std::uint32_t> cells_;
  std::vector<std::pair<int, int>> spans_;
};

}  // namespace rbfnav
