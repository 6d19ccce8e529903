#include "rbfnav/sensed_graph_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

namespace rbfnav {

namespace {

constexpr int kDi[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kDj[8] = {0, 1, 1, 1, 0, -1, -1, -1};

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
      target_reach_(options.search_radius() + options.robot.target_radius) {
  const std::size_t slots = structure_->layout().lattice_size();
  state_.assign(slots, kUnknown);
  node_of_.assign(slots, kNone);
  visited_.assign(slots, 0);
}

std::int64_t SensedGraphPlanner::slot_of(Vec2 p) const {
  const Lattice& l = structure_->layout().lattice();
  const double u = std::round((p.x - l.origin.x) / l.spacing), v = std::round((p.y - l.origin.y) / l.spacing);
  if (!(u >= 0 && v >= 0 && u < l.nx && v < l.ny)) return -1;
  return static_cast<std::int64_t>(v) * l.nx + static_cast<std::int64_t>(u);
}

std::int32_t SensedGraphPlanner::neuron_of(std::uint32_t slot) const {
  const std::uint32_t* rank = structure_->layout().slot_rank();
  if (!rank) return static_cast<std::int32_t>(slot);
  return rank[slot + 1] > rank[slot] ? static_cast<std::int32_t>(rank[slot]) : kNone;
}

void SensedGraphPlanner::add_node(std::uint32_t slot, Vec2 p) {
  const World& world = *map_.world;
  const Lattice& l = structure_->layout().lattice();
  const auto id = static_cast<std::int32_t>(node_pos_.size());
  state_[slot] = kNode;
  node_of_[slot] = id;
  node_pos_.push_back(p);
  node_slot_.push_back(slot);
  node_reward_.push_back(world.clearance(p) < reward_radius_ ? static_cast<float>(reward_obstacle_) : 0.0f);
  node_sees_target_.push_back(distance(p, map_.target) <= target_reach_ && world.segment_free(p, map_.target));
  edge_to_.resize(edge_to_.size() + 8, kNone);
  edge_factor_.resize(edge_factor_.size() + 8, 0.0);
  const int i = static_cast<int>(slot % l.nx), j = static_cast<int>(slot / l.nx);
  for (int k = 0; k < 8; ++k) {
    const int ii = i + kDi[k], jj = j + kDj[k];
    if (ii < 0 || jj < 0 || ii >= static_cast<int>(l.nx) || jj >= static_cast<int>(l.ny)) continue;
    const std::int32_t other = node_of_[static_cast<std::size_t>(jj) * l.nx + ii];
    if (other == kNone) continue;
    const Vec2 q = node_pos_[static_cast<std::size_t>(other)];
    if (!world.segment_free(p, q)) continue;
    const double f = std::pow(gamma_, distance(p, q) / step_);
    edge_to_[8 * static_cast<std::size_t>(id) + k] = other;
    edge_factor_[8 * static_cast<std::size_t>(id) + k] = f;
    const int back = (k + 4) % 8;  // the opposite direction
    edge_to_[8 * static_cast<std::size_t>(other) + back] = id;
    edge_factor_[8 * static_cast<std::size_t>(other) + back] = f;
  }
}

void SensedGraphPlanner::sense_from(Vec2 x, std::uint32_t slot) {
  const World& world = *map_.world;
  const NeuronLayout& layout = structure_->layout();
  const Lattice& l = layout.lattice();
  // The robot stood here, so the cell is free even if its centre touches
  // an obstacle (a wall sensed before becomes a node).
  if (state_[slot] != kNode) add_node(slot, x);
  const int r = static_cast<int>(std::ceil(sensing_radius_ / l.spacing));
  const int i = static_cast<int>(slot % l.nx), j = static_cast<int>(slot / l.nx);
  for (int jj = std::max(0, j - r); jj <= std::min(static_cast<int>(l.ny) - 1, j + r); ++jj)
    for (int ii = std::max(0, i - r); ii <= std::min(static_cast<int>(l.nx) - 1, i + r); ++ii) {
      const std::size_t s = static_cast<std::size_t>(jj) * l.nx + ii;
      if (state_[s] != kUnknown) continue;
      const Vec2 c{l.origin.x + ii * l.spacing, l.origin.y + jj * l.spacing};
      if (distance(c, x) > sensing_radius_) continue;
      if (world.blocked(c)) {
        state_[s] = kWall;
        walls_.push_back(static_cast<std::uint32_t>(s));
      } else if (world.segment_free(x, c)) {
        add_node(static_cast<std::uint32_t>(s), c);
      }
    }
}

void SensedGraphPlanner::sense(const std::vector<Vec2>& positions) {
  for (const Vec2& p : positions) {
    const std::int64_t s = slot_of(p);
    if (s < 0 || visited_[static_cast<std::size_t>(s)] || map_.world->blocked(p)) continue;
    visited_[static_cast<std::size_t>(s)] = 1;
    memory_.push_back(p);
    sense_from(p, static_cast<std::uint32_t>(s));
  }
}

void SensedGraphPlanner::restore(const std::vector<Vec2>& memory) {
  const std::size_t slots = state_.size();
  state_.assign(slots, kUnknown);
  node_of_.assign(slots, kNone);
  visited_.assign(slots, 0);
  memory_.clear();
  node_pos_.clear();
  node_slot_.clear();
  node_reward_.clear();
  node_sees_target_.clear();
  edge_to_.clear();
  edge_factor_.clear();
  walls_.clear();
  sense(memory);
}

std::size_t SensedGraphPlanner::plan(PrbfNetwork& net) {
  const Lattice& l = structure_->layout().lattice();
  const std::size_t n = node_pos_.size();
  // No path returns less than circling near obstacles forever, r_n / (1 -
  // gamma): offers are clamped there, so the search ends even where the
  // network's frontier values are lower.
  const double floor = std::min(0.0, reward_obstacle_) / (1.0 - gamma_);
  EvalWorkspace ws;
  const double target_offer = reward_target_ + gamma_ * net.value(map_.target, ws);
  value_.assign(n, -std::numeric_limits<double>::infinity());
  // Max-heap on value; ties by node id, so the order is deterministic.
  std::priority_queue<std::pair<double, std::int32_t>> open;
  for (std::size_t a = 0; a < n; ++a) {
    double best = node_sees_target_[a] ? target_offer : -std::numeric_limits<double>::infinity();
    const int i = static_cast<int>(node_slot_[a] % l.nx), j = static_cast<int>(node_slot_[a] / l.nx);
    for (int k = 0; k < 8; ++k) {
      const int ii = i + kDi[k], jj = j + kDj[k];
      if (ii < 0 || jj < 0 || ii >= static_cast<int>(l.nx) || jj >= static_cast<int>(l.ny)) continue;
      const std::size_t s = static_cast<std::size_t>(jj) * l.nx + ii;
      if (state_[s] != kUnknown) continue;
      const std::int32_t p = neuron_of(static_cast<std::uint32_t>(s));
      if (p == kNone) continue;
      const Vec2 c{l.origin.x + ii * l.spacing, l.origin.y + jj * l.spacing};
      best = std::max(best, std::pow(gamma_, distance(node_pos_[a], c) / step_) * net.y(static_cast<std::size_t>(p)));
    }
    if (best == -std::numeric_limits<double>::infinity()) continue;
    value_[a] = std::max(floor, node_reward_[a] + best);
    open.emplace(value_[a], static_cast<std::int32_t>(a));
  }
  // Label-correcting best-first search: a node may improve after it was
  // expanded (values below zero can grow along an edge), so stale entries
  // are skipped and improved nodes pushed again.
  while (!open.empty()) {
    const auto [v, b] = open.top();
    open.pop();
    if (v < value_[static_cast<std::size_t>(b)]) continue;
    for (int k = 0; k < 8; ++k) {
      const std::int32_t a = edge_to_[8 * static_cast<std::size_t>(b) + k];
      if (a == kNone) continue;
      const double offer = std::max(floor, node_reward_[static_cast<std::size_t>(a)] +
                                               edge_factor_[8 * static_cast<std::size_t>(b) + k] * v);
      if (offer > value_[static_cast<std::size_t>(a)] + 1e-12 * std::abs(offer)) {
        value_[static_cast<std::size_t>(a)] = offer;
        open.emplace(offer, a);
      }
    }
  }
  std::size_t valued = 0;
  for (std::size_t a = 0; a < n; ++a) {
    if (value_[a] == -std::numeric_limits<double>::infinity()) continue;
    const std::int32_t p = neuron_of(node_slot_[a]);
    if (p == kNone) continue;
    net.set_y(static_cast<std::size_t>(p), value_[a]);
    ++valued;
  }
  for (const std::uint32_t s : walls_) {
    if (state_[s] != kWall) continue;  // since stood in
    const std::int32_t p = neuron_of(s);
    if (p != kNone) net.set_y(static_cast<std::size_t>(p), 0.0);
  }
  return valued;
}

}  // namespace rbfnav
