#include "rbfnav/sensed_graph_planner.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

namespace rbfnav {

namespace {

// Directions 0-7: the 8 around, counter-clockwise; 8-15: the knight's
// moves, counter-clockwise. The opposite of k is kOpposite[k].
constexpr int kDi[16] = {1, 1, 0, -1, -1, -1, 0, 1, 2, 1, -1, -2, -2, -1, 1, 2};
constexpr int kDj[16] = {0, 1, 1, 1, 0, -1, -1, -1, 1, 2, 2, 1, -1, -2, -2, -1};
constexpr int kOpposite[16] = {4, 5, 6, 7, 0, 1, 2, 3, 12, 13, 14, 15, 8, 9, 10, 11};

}  // namespace

SensedGraphPlanner::SensedGraphPlanner(const MapSpec& map, std::shared_ptr<const NetworkStructure> structure,
                                       const ExperimentOptions& options)
    : map_(map),
      structure_(std::move(structure)),
      sensing_radius_(options.learner.sensing_radius),
      gamma_(options.learner.gamma),
      step_(options.search_radius()),
      reward_obstacle_(options.learner.reward_obstacle),
      reward_target_(options.learner.reward_target),
      reward_radius_(options.robot.reward_radius),
      target_reach_(options.search_radius() + options.robot.target_radius),
      replan_steps_per_node_(options.learner.replan_steps_per_node) {
  const double h = structure_->layout().lattice().spacing;
  for (int k = 0; k < 16; ++k) edge_factor_[k] = std::pow(gamma_, h * std::hypot(kDi[k], kDj[k]) / step_);
  const std::size_t slots = structure_->layout().lattice_size();
  g_ = Graph(slots);
  written_.assign(slots, 0);
}

std::int64_t SensedGraphPlanner::slot_of(Vec2 p) const {
  const Lattice& l = structure_->layout().lattice();
  const double u = std::round((p.x - l.origin.x) / l.spacing), v = std::round((p.y - l.origin.y) / l.spacing);
  if (!(u >= 0 && v >= 0 && u < l.nx && v < l.ny)) return -1;
  return static_cast<std::int64_t>(v) * l.nx + static_cast<std::int64_t>(u);
}

std::int64_t SensedGraphPlanner::neighbour(std::uint32_t slot, int k) const {
  const Lattice& l = structure_->layout().lattice();
  const int i = static_cast<int>(slot % l.nx) + kDi[k], j = static_cast<int>(slot / l.nx) + kDj[k];
  if (i < 0 || j < 0 || i >= static_cast<int>(l.nx) || j >= static_cast<int>(l.ny)) return -1;
  return static_cast<std::int64_t>(j) * l.nx + i;
}

std::int32_t SensedGraphPlanner::neuron_of(std::uint32_t slot) const {
  const std::uint32_t* rank = structure_->layout().slot_rank();
  if (!rank) return static_cast<std::int32_t>(slot);
  return rank[slot + 1] > rank[slot] ? static_cast<std::int32_t>(rank[slot]) : kNone;
}

void SensedGraphPlanner::add_node(std::uint32_t slot, Vec2 p) {
  const World& world = *map_.world;
  const auto id = static_cast<std::int32_t>(g_.node_pos.size());
  g_.state[slot] = kNode;
  g_.node_of[slot] = id;
  g_.node_pos.push_back(p);
  g_.node_slot.push_back(slot);
  g_.node_reward.push_back(world.clearance(p) < reward_radius_ ? static_cast<float>(reward_obstacle_) : 0.0f);
  g_.node_sees_target.push_back(distance(p, map_.target) <= target_reach_ && world.segment_free(p, map_.target));
  g_.node_edges.push_back(0);
  g_.node_frontier.push_back(0);
  for (int k = 0; k < 8; ++k) {
    const std::int64_t s = neighbour(slot, k);
    if (s >= 0 && g_.state[static_cast<std::size_t>(s)] == kUnknown && neuron_of(static_cast<std::uint32_t>(s)) != kNone)
      g_.node_frontier.back() |= static_cast<std::uint8_t>(1u << k);
  }
  mark_known(slot);
  for (int k = 0; k < 16; ++k) {
    const std::int64_t s = neighbour(slot, k);
    if (s < 0) continue;
    const std::int32_t other = g_.node_of[static_cast<std::size_t>(s)];
    if (other == kNone || !world.segment_free(p, g_.node_pos[static_cast<std::size_t>(other)])) continue;
    g_.node_edges[static_cast<std::size_t>(id)] |= static_cast<std::uint16_t>(1u << k);
    g_.node_edges[static_cast<std::size_t>(other)] |= static_cast<std::uint16_t>(1u << kOpposite[k]);
  }
}

void SensedGraphPlanner::mark_known(std::uint32_t slot) {
  for (int k = 0; k < 8; ++k) {  // the node in direction k sees this slot in direction opposite k
    const std::int64_t s = neighbour(slot, k);
    if (s < 0) continue;
    const std::int32_t other = g_.node_of[static_cast<std::size_t>(s)];
    if (other != kNone) g_.node_frontier[static_cast<std::size_t>(other)] &= static_cast<std::uint8_t>(~(1u << kOpposite[k]));
  }
}

void SensedGraphPlanner::sense_from(Vec2 x, std::uint32_t slot) {
  const World& world = *map_.world;
  const NeuronLayout& layout = structure_->layout();
  const Lattice& l = layout.lattice();
  // The robot stood here, so the cell is free even if its centre touches
  // an obstacle (a wall sensed before becomes a node).
  if (g_.state[slot] != kNode) add_node(slot, x);
  const int r = static_cast<int>(std::ceil(sensing_radius_ / l.spacing));
  const int i = static_cast<int>(slot % l.nx), j = static_cast<int>(slot / l.nx);
  for (int jj = std::max(0, j - r); jj <= std::min(static_cast<int>(l.ny) - 1, j + r); ++jj)
    for (int ii = std::max(0, i - r); ii <= std::min(static_cast<int>(l.nx) - 1, i + r); ++ii) {
      const std::size_t s = static_cast<std::size_t>(jj) * l.nx + ii;
      if (g_.state[s] != kUnknown) continue;
      const Vec2 c{l.origin.x + ii * l.spacing, l.origin.y + jj * l.spacing};
      if (distance(c, x) > sensing_radius_) continue;
      if (world.blocked(c)) {
        g_.state[s] = kWall;
        g_.walls.push_back(static_cast<std::uint32_t>(s));
        mark_known(static_cast<std::uint32_t>(s));
      } else if (world.segment_free(x, c)) {
        add_node(static_cast<std::uint32_t>(s), c);
      }
    }
}

void SensedGraphPlanner::sense(const std::vector<Vec2>& positions) {
  for (const Vec2& p : positions) {
    const std::int64_t s = slot_of(p);
    if (s < 0 || g_.visited[static_cast<std::size_t>(s)] || map_.world->blocked(p)) continue;
    g_.visited[static_cast<std::size_t>(s)] = 1;
    g_.memory.push_back(p);
    sense_from(p, static_cast<std::uint32_t>(s));
  }
}

void SensedGraphPlanner::restore(const std::vector<Vec2>& memory, const Clock& clock) {
  const std::vector<Vec2> from = memory;  // may be memory() itself
  g_ = Graph(g_.state.size());
  sense(from);
  clock_ = clock;
}

std::size_t SensedGraphPlanner::sense_and_plan(const std::vector<Vec2>& positions, long learning_steps,
                                               PrbfNetwork& net) {
  sense(positions);
  clock_.steps_since_plan += learning_steps;
  const bool news = sensed() > clock_.sensed_at_plan;
  const bool paid = static_cast<double>(clock_.steps_since_plan) >=
                    replan_steps_per_node_ * static_cast<double>(nodes());
  if (!news || !paid) {
    write_near(positions, net);  // undoes the epoch's online updates of the planned values
    return 0;
  }
  clock_ = Clock{0, sensed()};
  return plan(net);
}

std::size_t SensedGraphPlanner::plan(PrbfNetwork& net) {
  const Lattice& l = structure_->layout().lattice();
  const std::size_t n = g_.node_pos.size();
  // No path returns less than circling near obstacles forever, r_n / (1 -
  // gamma): offers are clamped there, so the search ends even where the
  // network's frontier values are lower.
  const double floor = std::min(0.0, reward_obstacle_) / (1.0 - gamma_);
  // The target's value is the fixed point of the literal bootstrap there,
  // V_T = r_p + gamma V_T: a step into it offers r_p + gamma V_T = V_T, and
  // the target's neuron holds it, so V peaks at the target whatever the
  // initial values were (the paper's bump puts 10 there, below what a step
  // into it is worth: a ring of higher values would circle it).
  const double v_target = reward_target_ / (1.0 - gamma_);
  const double target_offer = reward_target_ + gamma_ * v_target;
  net.set_y(structure_->layout().target_index(), v_target);
  g_.value.assign(n, -std::numeric_limits<double>::infinity());
  // Max-heap on value; ties by node id, so the order is deterministic.
  std::priority_queue<std::pair<double, std::int32_t>> open;
  for (std::size_t a = 0; a < n; ++a) {
    if (!g_.node_sees_target[a] && g_.node_frontier[a] == 0) continue;
    double best = g_.node_sees_target[a] ? target_offer : -std::numeric_limits<double>::infinity();
    const std::uint32_t slot = g_.node_slot[a];
    for (std::uint32_t open_dirs = g_.node_frontier[a]; open_dirs != 0; open_dirs &= open_dirs - 1) {
      const int k = std::countr_zero(open_dirs);
      const auto s = static_cast<std::uint32_t>(static_cast<std::int64_t>(slot) + kDj[k] * static_cast<std::int64_t>(l.nx) + kDi[k]);
      best = std::max(best, edge_factor_[k] * net.y(static_cast<std::size_t>(neuron_of(s))));
    }
    if (best == -std::numeric_limits<double>::infinity()) continue;
    g_.value[a] = std::max(floor, g_.node_reward[a] + best);
    open.emplace(g_.value[a], static_cast<std::int32_t>(a));
  }
  // Label-correcting best-first search: a node may improve after it was
  // expanded (values below zero can grow along an edge), so stale entries
  // are skipped and improved nodes pushed again.
  while (!open.empty()) {
    const auto [v, b] = open.top();
    open.pop();
    if (v < g_.value[static_cast<std::size_t>(b)]) continue;
    const std::uint32_t slot = g_.node_slot[static_cast<std::size_t>(b)];
    const int i = static_cast<int>(slot % l.nx), j = static_cast<int>(slot / l.nx);
    for (std::uint32_t edges = g_.node_edges[static_cast<std::size_t>(b)]; edges != 0; edges &= edges - 1) {
      const int k = std::countr_zero(edges);
      const std::int32_t a = g_.node_of[static_cast<std::size_t>(j + kDj[k]) * l.nx + static_cast<std::size_t>(i + kDi[k])];
      const double offer = std::max(floor, g_.node_reward[static_cast<std::size_t>(a)] + edge_factor_[k] * v);
      if (offer > g_.value[static_cast<std::size_t>(a)] + 1e-12 * std::abs(offer)) {
        g_.value[static_cast<std::size_t>(a)] = offer;
        open.emplace(offer, a);
      }
    }
  }
  return write(net);
}

void SensedGraphPlanner::write_near(const std::vector<Vec2>& positions, PrbfNetwork& net) {
  // The online updates changed only neurons within the cutoff of the
  // epoch's positions: the windows around their (distinct) cells.
  std::vector<std::int64_t> cells;
  cells.reserve(positions.size());
  for (const Vec2& p : positions) cells.push_back(slot_of(p));
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  const Lattice& l = structure_->layout().lattice();
  const int r = static_cast<int>(std::ceil(structure_->cutoff() / l.spacing));
  for (const std::int64_t cell : cells) {
    if (cell < 0) continue;
    const int i = static_cast<int>(cell % l.nx), j = static_cast<int>(cell / l.nx);
    for (int jj = std::max(0, j - r); jj <= std::min(static_cast<int>(l.ny) - 1, j + r); ++jj)
      for (int ii = std::max(0, i - r); ii <= std::min(static_cast<int>(l.nx) - 1, i + r); ++ii) {
        const std::size_t s = static_cast<std::size_t>(jj) * l.nx + ii;
        if (g_.state[s] == kUnknown || written_[s]) continue;  // windows overlap: each slot once
        written_[s] = 1;
        written_list_.push_back(static_cast<std::uint32_t>(s));
        const std::int32_t p = neuron_of(static_cast<std::uint32_t>(s));
        if (p == kNone) continue;
        if (g_.state[s] == kWall) {
          net.set_y(static_cast<std::size_t>(p), wall_value(static_cast<std::uint32_t>(s)));
          continue;
        }
        const auto a = static_cast<std::size_t>(g_.node_of[s]);
        if (a < g_.value.size() && g_.value[a] != -std::numeric_limits<double>::infinity())
          net.set_y(static_cast<std::size_t>(p), g_.value[a]);
      }
  }
  for (const std::uint32_t s : written_list_) written_[s] = 0;
  written_list_.clear();
}

std::size_t SensedGraphPlanner::write(PrbfNetwork& net) const {
  std::size_t valued = 0;
  for (std::size_t a = 0; a < g_.value.size(); ++a) {  // the nodes of the last plan
    if (g_.value[a] == -std::numeric_limits<double>::infinity()) continue;
    const std::int32_t p = neuron_of(g_.node_slot[a]);
    if (p == kNone) continue;
    net.set_y(static_cast<std::size_t>(p), g_.value[a]);
    ++valued;
  }
  for (const std::uint32_t s : g_.walls) {
    if (g_.state[s] != kWall) continue;  // since stood in
    const std::int32_t p = neuron_of(s);
    if (p != kNone) net.set_y(static_cast<std::size_t>(p), wall_value(s));
  }
  return valued;
}

double SensedGraphPlanner::wall_value(std::uint32_t slot) const {
  double low = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 8; ++k) {
    const std::int64_t s = neighbour(slot, k);
    if (s < 0) continue;
    const std::int32_t a = g_.node_of[static_cast<std::size_t>(s)];
    if (a == kNone || static_cast<std::size_t>(a) >= g_.value.size()) continue;
    if (g_.value[static_cast<std::size_t>(a)] != -std::numeric_limits<double>::infinity())
      low = std::min(low, g_.value[static_cast<std::size_t>(a)]);
  }
  return low == std::numeric_limits<double>::infinity() ? 0.0 : low;
}

}  // namespace rbfnav
