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
#include <memory>
#include <vector>

#include "rbfnav/learning/options.hpp"
#include "rbfnav/network/prbf_network.hpp"
#include "rbfnav/world/range_sensor.hpp"

namespace rbfnav {

/// What the planner takes of an experiment's options.
struct GraphPlannerOptions {
  // Every field is filled by from(): the values are the parameter table's,
  // not repeated here.
  double gamma = 0;  ///< learner.gamma
  double step = 0;  ///< R, map units
  double reward_obstacle = 0;  ///< learner.reward_obstacle (r_n)
  double reward_target = 0;  ///< learner.reward_target (r_p)
  double reward_radius = 0;  ///< robot.reward_radius, map units
  double target_radius = 0;  ///< robot.target_radius, map units
  double replan_steps_per_node = 0;  ///< learner.replan_steps_per_node
  double scan_spacing = 0;  ///< sensor.scan_spacing, map units
  bool full_writes = false;  ///< learner.planning_sweeps > 0: Dyna sweeps move planned values anywhere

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
  SensedGraphPlanner(SensedGraphPlanner&&) noexcept;
  SensedGraphPlanner& operator=(SensedGraphPlanner&&) noexcept;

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
  Clock clock() const;

  /// The last plan's value per node (nodes numbered in the order their cells
  /// became free; -inf: no value). Nodes mapped since are not in it.
  const std::vector<double>& last_plan() const;

  /// The positions scanned from, in order: with the clock, the last plan and
  /// the options, the planner's whole state (checkpoints save them).
  const std::vector<Vec2>& memory() const;
  /// Rebuilds the planner from a checkpoint's memory, clock and last plan,
  /// as sense() and sense_and_plan() built them. Throws
  /// std::invalid_argument if the plan or clock does not fit the memory's
  /// map.
  void restore(const std::vector<Vec2>& memory, const Clock& clock, std::vector<double> plan);
  /// The same without a plan (none yet).
  void restore(const std::vector<Vec2>& memory, const Clock& clock) { restore(memory, clock, {}); }

  /// What the robot knows of lattice slot s (row-major, the layout's lattice).
  enum class Cell : std::uint8_t { Unknown, Free, Wall };
  Cell cell(std::size_t s) const;
  /// The cell holding p (map units); Unknown outside the lattice.
  Cell cell_at(Vec2 p) const;
  /// Unknown cells behind the walls at the last plan (above).
  std::size_t behind_walls() const;

  /// Free cells (nodes).
  std::size_t nodes() const;
  /// Cells known: free cells plus walls.
  std::size_t sensed() const;
  std::size_t walls() const;
  /// Changes of the map so far (a cell found free or a wall, a free cell
  /// found to be a wall): the plan is due only after one.
  std::size_t changes() const;
  /// Rays cast so far.
  std::size_t rays() const;

 private:
  class Impl;  // sensed_graph_planner_impl.hpp
  std::unique_ptr<Impl> impl_;
};

}  // namespace rbfnav
