// SensedGraphPlanner's state and its phases (the public class holds an Impl
// and forwards to it): the occupancy map, the graph, the last plan and their
// scratch. Private to the engine (sensed_graph_planner.hpp is the contract).
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "learning/indexed_max_heap.hpp"
#include "rbfnav/learning/scan_schedule.hpp"
#include "rbfnav/learning/sensed_graph_planner.hpp"

namespace rbfnav {

class SensedGraphPlanner::Impl {
 public:
  // The public class's calls (sensed_graph_planner.hpp says what each does).
  Impl(const RangeSensor& sensor, Vec2 target, std::shared_ptr<const NetworkStructure> structure,
       const GraphPlannerOptions& options);
  void sense(const std::vector<Vec2>& positions);
  std::size_t plan(PrbfNetwork& net);
  std::size_t plan_to_exploit(PrbfNetwork& net);
  std::size_t sense_and_plan(const std::vector<Vec2>& positions, long learning_steps, PrbfNetwork& net,
                             const std::vector<std::uint32_t>* moved = nullptr);
  Clock clock() const { return clock_; }
  const std::vector<double>& last_plan() const { return value_; }
  const std::vector<Vec2>& memory() const { return memory_; }
  void restore(const std::vector<Vec2>& memory, const Clock& clock, std::vector<double> plan);
  void restore(const std::vector<Vec2>& memory, const Clock& clock) { restore(memory, clock, {}); }
  Cell cell(std::size_t s) const { return state_[s] == kShadow ? Cell::Unknown : static_cast<Cell>(state_[s]); }
  Cell cell_at(Vec2 p) const {
    const std::int64_t s = slot_of(p);
    return s < 0 ? Cell::Unknown : cell(static_cast<std::size_t>(s));
  }
  std::size_t behind_walls() const { return shadows_.size(); }
  std::size_t nodes() const { return free_; }
  std::size_t sensed() const { return free_ + walls_.size(); }
  std::size_t walls() const { return walls_.size(); }
  std::size_t changes() const { return changes_; }
  std::size_t rays() const { return rays_; }

  // The phases and the state.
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
