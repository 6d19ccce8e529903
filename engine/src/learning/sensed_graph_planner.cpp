#include "rbfnav/learning/sensed_graph_planner.hpp"

#include "learning/sensed_graph_planner_impl.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "rbfnav/base/grid_walk.hpp"

namespace rbfnav {

namespace {

// Directions 0-7: the 8 around, counter-clockwise; 8-15: the knight's
// moves, counter-clockwise.
constexpr int kDi[16] = {1, 1, 0, -1, -1, -1, 0, 1, 2, 1, -1, -2, -2, -1, 1, 2};
constexpr int kDj[16] = {0, 1, 1, 1, 0, -1, -1, -1, 1, 2, 2, 1, -1, -2, -2, -1};

int sign(int v) { return (v > 0) - (v < 0); }

}  // namespace

GraphPlannerOptions GraphPlannerOptions::from(const ExperimentOptions& o) {
  GraphPlannerOptions g;
  g.gamma = o.learner.gamma;
  g.step = o.search_radius();
  g.reward_obstacle = o.learner.reward_obstacle;
  g.reward_target = o.learner.reward_target;
  g.reward_radius = o.robot.reward_radius;
  g.target_radius = o.robot.target_radius;
  g.replan_steps_per_node = o.learner.replan_steps_per_node;
  g.scan_spacing = o.sensor.scan_spacing;
  g.full_writes = o.learner.planning_sweeps > 0;
  return g;
}

SensedGraphPlanner::Impl::Impl(const RangeSensor& sensor, Vec2 target,
                               std::shared_ptr<const NetworkStructure> structure, const GraphPlannerOptions& options)
    : sensor_(sensor),
      target_(target),
      structure_(std::move(structure)),
      gamma_(options.gamma),
      step_(options.step),
      reward_obstacle_(options.reward_obstacle),
      reward_target_(options.reward_target),
      reward_radius_(options.reward_radius),
      target_radius_(options.target_radius),
      target_reach_(options.step + options.target_radius),
      replan_steps_per_node_(options.replan_steps_per_node),
      full_writes_(options.full_writes),
      scans_(sensor.bounds(), options.scan_spacing) {
  const double h = structure_->layout().lattice().spacing;
  const auto nx = static_cast<std::int64_t>(structure_->layout().lattice().nx);
  for (int k = 0; k < 16; ++k) {
    edge_factor_[k] = std::pow(gamma_, h * std::hypot(kDi[k], kDj[k]) / step_);
    slot_step_[k] = kDj[k] * nx + kDi[k];
  }
  const std::size_t slots = structure_->layout().lattice_size();
  state_.assign(slots, kUnknown);
  was_shadow_.assign(slots, 0);
  near_hit_.assign(slots, 0);
  node_of_.assign(slots, kNone);
  shadow_at_.assign(slots, kNone);
  shadow_layers_ = std::max(1, static_cast<int>(std::ceil(structure_->cutoff() / h)));
  heap_ = std::make_unique<detail::IndexedMaxHeap>();
}


Vec2 SensedGraphPlanner::Impl::slot_centre(std::uint32_t slot) const {
  const Lattice& l = structure_->layout().lattice();
  return {l.origin.x + static_cast<double>(slot % l.nx) * l.spacing,
          l.origin.y + static_cast<double>(slot / l.nx) * l.spacing};
}

std::int64_t SensedGraphPlanner::Impl::slot_of(Vec2 p) const {
  const Lattice& l = structure_->layout().lattice();
  const double u = std::round((p.x - l.origin.x) / l.spacing), v = std::round((p.y - l.origin.y) / l.spacing);
  if (!(u >= 0 && v >= 0 && u < l.nx && v < l.ny)) return -1;
  return static_cast<std::int64_t>(v) * l.nx + static_cast<std::int64_t>(u);
}

inline std::int64_t SensedGraphPlanner::Impl::neighbour_of(int i, int j, int k) const {
  const Lattice& l = structure_->layout().lattice();
  i += kDi[k];
  j += kDj[k];
  if (i < 0 || j < 0 || i >= static_cast<int>(l.nx) || j >= static_cast<int>(l.ny)) return -1;
  return static_cast<std::int64_t>(j) * l.nx + i;
}

inline bool SensedGraphPlanner::Impl::is_free(int i, int j) const {
  const Lattice& l = structure_->layout().lattice();
  if (i < 0 || j < 0 || i >= static_cast<int>(l.nx) || j >= static_cast<int>(l.ny)) return false;
  return state_[static_cast<std::size_t>(j) * l.nx + static_cast<std::size_t>(i)] == kFree;
}

std::int32_t SensedGraphPlanner::Impl::neuron_of(std::uint32_t slot) const {
  const std::uint32_t* rank = structure_->layout().slot_rank();
  if (!rank) return static_cast<std::int32_t>(slot);
  return rank[slot + 1] > rank[slot] ? static_cast<std::int32_t>(rank[slot]) : kNone;
}

template <class F>
void SensedGraphPlanner::Impl::cells_on_segment(Vec2 a, Vec2 b, F&& f) const {
  const Lattice& l = structure_->layout().lattice();
  for_each_cell_on_segment(l.origin, l.spacing, a, b, std::forward<F>(f));
}

void SensedGraphPlanner::Impl::mark_free(std::uint32_t s) {
  if (state_[s] == kFree || state_[s] == kWall) return;
  state_[s] = kFree;
  dirty_.push_back(s);
  node_of_[s] = static_cast<std::int32_t>(node_slot_.size());
  node_slot_.push_back(s);
  ++free_;
  ++changes_;
}

void SensedGraphPlanner::Impl::mark_wall(std::uint32_t s) {
  if (state_[s] == kWall) return;
  // A free cell found to hold an obstacle: its node dies (node_of_ keeps
  // its id: walls beside it take their values from the last plan's until
  // the next plan, which leaves the dead node out).
  if (state_[s] == kFree) --free_;
  state_[s] = kWall;
  dirty_.push_back(s);
  walls_.push_back(s);
  ++changes_;
}

void SensedGraphPlanner::Impl::mark_hit(Vec2 q) {
  if (reward_radius_ <= 0.0) return;
  const Lattice& l = structure_->layout().lattice();
  const int r = static_cast<int>(std::ceil(reward_radius_ / l.spacing));
  const int ci = static_cast<int>(std::round((q.x - l.origin.x) / l.spacing));
  const int cj = static_cast<int>(std::round((q.y - l.origin.y) / l.spacing));
  for (int j = std::max(0, cj - r); j <= std::min(static_cast<int>(l.ny) - 1, cj + r); ++j)
    for (int i = std::max(0, ci - r); i <= std::min(static_cast<int>(l.nx) - 1, ci + r); ++i) {
      const Vec2 c{l.origin.x + i * l.spacing, l.origin.y + j * l.spacing};
      const std::size_t s = static_cast<std::size_t>(j) * l.nx + static_cast<std::size_t>(i);
      if (distance(c, q) < reward_radius_ && !near_hit_[s]) {
        near_hit_[s] = 1;
        dirty_.push_back(static_cast<std::uint32_t>(s));
      }
    }
}

void SensedGraphPlanner::Impl::scan_from(Vec2 x) {
  const Lattice& l = structure_->layout().lattice();
  const auto nx = static_cast<int>(l.nx), ny = static_cast<int>(l.ny);
  // The robot stands here: its cell is free, unless a wall was found in it.
  if (const std::int64_t s = slot_of(x); s >= 0) mark_free(static_cast<std::uint32_t>(s));
  const double range = sensor_.range();
  if (!sensor_.line_of_sight()) {  // the see-through control: every cell out to the range, as the map has it
    for (int k = 0; k < sensor_.beams(); ++k) {
      cells_on_segment(x, x + range * sensor_.beam_direction(k), [&](int i, int j) {
        if (i < 0 || j < 0 || i >= nx || j >= ny) return;
        const auto s = static_cast<std::uint32_t>(j * nx + i);
        const Vec2 c{l.origin.x + i * l.spacing, l.origin.y + j * l.spacing};
        if (sensor_.see_through_blocked(c)) {
          mark_wall(s);
          mark_hit(c);
        } else {
          mark_free(s);
        }
      });
    }
    rays_ += static_cast<std::size_t>(sensor_.beams());
    return;
  }
  sensor_.scan(x, scan_);
  rays_ += scan_.size();
  // A ray that stops at q: the obstacle is just past q (a hair along the
  // ray, so that a stop on a cell's edge marks the cell beyond it).
  const double hair = 1e-7 * l.spacing;
  for (int k = 0; k < static_cast<int>(scan_.size()); ++k) {
    const double length = scan_[static_cast<std::size_t>(k)];
    const Vec2 d = sensor_.beam_direction(k);
    const bool hit = length < range;
    const Vec2 end = x + (hit ? length + hair : length) * d;
    std::int64_t last = -1;
    cells_on_segment(x, end, [&](int i, int j) {
      // (Most cells a ray crosses are known already: tested here, inline.)
      if (last >= 0 && state_[static_cast<std::size_t>(last)] != kFree && state_[static_cast<std::size_t>(last)] != kWall)
        mark_free(static_cast<std::uint32_t>(last));
      last = i < 0 || j < 0 || i >= nx || j >= ny ? -1 : static_cast<std::int64_t>(j) * nx + i;
    });
    if (last >= 0) {
      if (hit)
        mark_wall(static_cast<std::uint32_t>(last));
      else
        mark_free(static_cast<std::uint32_t>(last));
    }
    if (hit) mark_hit(x + length * d);
  }
}

void SensedGraphPlanner::Impl::sense(const std::vector<Vec2>& positions) {
  for (const Vec2& p : positions) {
    if (!scans_.first_visit(p)) continue;
    memory_.push_back(p);
    scan_from(p);
  }
}

void SensedGraphPlanner::Impl::restore(const std::vector<Vec2>& memory, const Clock& clock, std::vector<double> plan) {
  const std::vector<Vec2> from = memory;  // may be memory() itself
  std::fill(state_.begin(), state_.end(), kUnknown);
  scans_.clear();
  std::fill(near_hit_.begin(), near_hit_.end(), 0);
  std::fill(node_of_.begin(), node_of_.end(), kNone);
  node_slot_.clear();
  walls_.clear();
  shadows_.clear();
  shadow_y_.clear();
  std::fill(shadow_at_.begin(), shadow_at_.end(), kNone);
  memory_.clear();
  free_ = changes_ = rays_ = 0;
  value_.clear();
  dirty_.clear();
  derived_nodes_ = 0;  // the next derivation visits every node
  sense(from);
  bool fits = plan.size() <= node_slot_.size() && clock.changes_at_plan <= changes_ &&
              clock.walls_at_plan <= walls_.size() && clock.steps_since_plan >= 0;
  for (std::size_t a = 0; fits && a < plan.size(); ++a) fits = std::isfinite(plan[a]) || plan[a] == kNoValue;
  if (!fits)
    throw std::invalid_argument("a graph plan of " + std::to_string(plan.size()) + " nodes (clock: " +
                                std::to_string(clock.changes_at_plan) + " changes, " +
                                std::to_string(clock.walls_at_plan) + " walls) does not fit the " +
                                std::to_string(node_slot_.size()) + " nodes, " + std::to_string(changes_) +
                                " changes and " + std::to_string(walls_.size()) +
                                " walls mapped from the memory (or holds a value that cannot be)");
  value_ = std::move(plan);
  clock_ = clock;
}

std::size_t SensedGraphPlanner::Impl::sense_and_plan(const std::vector<Vec2>& positions, long learning_steps,
                                               PrbfNetwork& net, const std::vector<std::uint32_t>* moved) {
  sense(positions);
  clock_.steps_since_plan += learning_steps;
  const bool news = changes_ > clock_.changes_at_plan;
  const bool paid = static_cast<double>(clock_.steps_since_plan) >=
                    replan_steps_per_node_ * static_cast<double>(nodes());
  // Undo the epoch's online updates of the planned values.
  if (moved && !full_writes_)
    write_moved(*moved, net);
  else
    write_near(positions, net);
  write_new_walls(net);
  // The target's neuron too: the online update of the step into the target
  // bootstraps from V there, which the neurons around it pull below V_T
  // (against a wall, well below), and repeated every epoch that sank it
  // (den312d: 169 against V_T = 250, V's peak 1.2 units off the target).
  if (!value_.empty()) net.set_y(structure_->layout().target_index(), target_value());
  if (!news || !paid) return 0;
  return plan(net);
}

void SensedGraphPlanner::Impl::derive_graph() {
  const std::size_t n = node_slot_.size();
  rebuild_shadows();
  // Per node: its edges and frontier read the cells within 2 of it, its
  // reward its own, its sight of the target the cells on the way. A node
  // none of whose cells changed since the last derivation keeps what it had.
  const std::int64_t target_slot = slot_of(target_);
  if (derived_nodes_ == 0) {
    edges_.assign(n, 0);
    frontier_.assign(n, 0);
    reward_.assign(n, 0.0f);
    sees_target_.assign(n, 0);
    for (std::size_t a = 0; a < n; ++a) derive_node(a, target_slot);
  } else {
    rederive_nodes(target_slot);
  }
  dirty_.clear();
  derived_nodes_ = n;
}

void SensedGraphPlanner::Impl::rebuild_shadows() {
  const Lattice& l = structure_->layout().lattice();
  // Behind the walls: unknown cells beside a wall and beside no free cell
  // (the first layer), then, layer by layer out to the network's cutoff,
  // unknown cells beside a shadow and beside no free cell: no neuron within
  // the cutoff of free space keeps an optimistic value behind a wall.
  // Rebuilt every time (their order is the order of their values); the
  // cells that turn shadow or stop being one are dirty for the nodes.
  old_shadows_.swap(shadows_);
  for (const std::uint32_t s : old_shadows_) {
    if (state_[s] == kShadow) state_[s] = kUnknown;
    shadow_at_[s] = kNone;
    was_shadow_[s] = 1;
  }
  shadows_.clear();
  auto shadow_beside = [&](std::uint32_t from) {
    const int i = static_cast<int>(from % l.nx), j = static_cast<int>(from / l.nx);
    for (int k = 0; k < 8; ++k) {
      const std::int64_t s = neighbour_of(i, j, k);
      if (s < 0 || state_[static_cast<std::size_t>(s)] != kUnknown) continue;
      const int si = static_cast<int>(s % l.nx), sj = static_cast<int>(s / l.nx);
      bool beside_free = false;
      for (int q = 0; q < 8 && !beside_free; ++q) beside_free = is_free(si + kDi[q], sj + kDj[q]);
      if (beside_free) continue;
      state_[static_cast<std::size_t>(s)] = kShadow;
      shadow_at_[static_cast<std::size_t>(s)] = static_cast<std::int32_t>(shadows_.size());
      shadows_.push_back(static_cast<std::uint32_t>(s));
    }
  };
  for (const std::uint32_t w : walls_) shadow_beside(w);
  for (int layer = 2, begin = 0; layer <= shadow_layers_; ++layer) {
    const int end = static_cast<int>(shadows_.size());
    for (int a = begin; a < end; ++a) shadow_beside(shadows_[static_cast<std::size_t>(a)]);
    begin = end;
  }
  for (const std::uint32_t s : shadows_)
    if (!was_shadow_[s]) dirty_.push_back(s);  // a new one
  for (const std::uint32_t s : old_shadows_) {
    if (state_[s] != kShadow) dirty_.push_back(s);  // no longer one
    was_shadow_[s] = 0;
  }
}

void SensedGraphPlanner::Impl::rederive_nodes(std::int64_t target_slot) {
  const Lattice& l = structure_->layout().lattice();
  const std::size_t n = node_slot_.size();
  edges_.resize(n, 0);
  frontier_.resize(n, 0);
  reward_.resize(n, 0.0f);
  sees_target_.resize(n, 0);
  node_stamp_.resize(n, 0);
  if (++stamp_ == 0) {  // wrapped: no node may look stamped
    std::fill(node_stamp_.begin(), node_stamp_.end(), 0);
    stamp_ = 1;
  }
  auto touch = [&](std::int64_t slot) {
    if (slot < 0) return;
    const std::int32_t a = node_of_[static_cast<std::size_t>(slot)];
    if (a == kNone || node_stamp_[static_cast<std::size_t>(a)] == stamp_) return;
    node_stamp_[static_cast<std::size_t>(a)] = stamp_;
    derive_node(static_cast<std::size_t>(a), target_slot);
  };
  const int nx = static_cast<int>(l.nx), ny = static_cast<int>(l.ny);
  bool near_target = false;
  const double sight = target_reach_ + l.spacing;  // a cell on the way to the target is within this of it
  for (const std::uint32_t d : dirty_) {
    const int i = static_cast<int>(d % l.nx), j = static_cast<int>(d / l.nx);
    for (int jj = std::max(0, j - 2); jj <= std::min(ny - 1, j + 2); ++jj)
      for (int ii = std::max(0, i - 2); ii <= std::min(nx - 1, i + 2); ++ii)
        touch(static_cast<std::int64_t>(jj) * nx + ii);
    near_target = near_target || distance(slot_centre(d), target_) <= sight;
  }
  for (std::size_t a = derived_nodes_; a < n; ++a) touch(node_slot_[a]);
  if (near_target && target_slot >= 0) {
    const int r = static_cast<int>(std::ceil(target_reach_ / l.spacing)) + 1;
    const int ti = static_cast<int>(target_slot % nx), tj = static_cast<int>(target_slot / nx);
    for (int jj = std::max(0, tj - r); jj <= std::min(ny - 1, tj + r); ++jj)
      for (int ii = std::max(0, ti - r); ii <= std::min(nx - 1, ti + r); ++ii)
        touch(static_cast<std::int64_t>(jj) * nx + ii);
  }
}

void SensedGraphPlanner::Impl::derive_node(std::size_t a, std::int64_t target_slot) {
  const Lattice& l = structure_->layout().lattice();
  const std::uint32_t slot = node_slot_[a];
  edges_[a] = 0;
  frontier_[a] = 0;
  reward_[a] = 0.0f;
  sees_target_[a] = 0;
  if (state_[slot] != kFree) return;  // dead: its cell became a wall
  const int i = static_cast<int>(slot % l.nx), j = static_cast<int>(slot / l.nx);
  reward_[a] = near_hit_[slot] ? static_cast<float>(reward_obstacle_) : 0.0f;
  std::uint16_t edges = 0;
  std::uint8_t frontier = 0;
  for (int k = 0; k < 16; ++k) {
    const std::int64_t s = neighbour_of(i, j, k);
    if (s < 0) continue;
    const std::uint8_t st = state_[static_cast<std::size_t>(s)];
    if (k < 8 && st == kUnknown && neuron_of(static_cast<std::uint32_t>(s)) != kNone)
      frontier |= static_cast<std::uint8_t>(1u << k);
    if (st != kFree) continue;
    // The cells the straight line crosses on the way must be free too.
    const int di = kDi[k], dj = kDj[k];
    bool clear = true;
    if (std::abs(di) == 1 && std::abs(dj) == 1) {
      clear = is_free(i + di, j) && is_free(i, j + dj);
    } else if (std::abs(di) == 2) {
      clear = is_free(i + sign(di), j) && is_free(i + sign(di), j + dj);
    } else if (std::abs(dj) == 2) {
      clear = is_free(i, j + sign(dj)) && is_free(i + di, j + sign(dj));
    }
    if (clear) edges |= static_cast<std::uint16_t>(1u << k);
  }
  edges_[a] = edges;
  frontier_[a] = frontier;
  // The target in sight: within reach, and every cell on the way free.
  const Vec2 c = slot_centre(slot);
  if (target_slot >= 0 && state_[static_cast<std::size_t>(target_slot)] == kFree &&
      distance(c, target_) <= target_reach_) {
    bool clear = true;
    cells_on_segment(c, target_, [&](int ii, int jj) { clear = clear && is_free(ii, jj); });
    sees_target_[a] = clear;
  }
}

std::size_t SensedGraphPlanner::Impl::plan(PrbfNetwork& net) {
  derive_graph();
  clock_ = Clock{0, changes_, walls_.size()};
  const std::size_t n = node_slot_.size();
  // No path returns less than circling near obstacles forever, r_n / (1 -
  // gamma): offers are clamped there, so the search ends even where the
  // network's frontier values are lower.
  const double floor = std::min(0.0, reward_obstacle_) / (1.0 - gamma_);
  // The target's value is the fixed point of the literal bootstrap there,
  // V_T = r_p + gamma V_T: a step into it offers r_p + gamma V_T = V_T, and
  // the target's neuron holds it, so V peaks at the target whatever the
  // initial values were.
  const double v_target = target_value();
  const double target_offer = reward_target_ + gamma_ * v_target;
  net.set_y(structure_->layout().target_index(), v_target);
  value_.assign(n, kNoValue);
  heap_->reset(value_);
  seed_own_offers(net, floor, target_offer);
  heap_->heapify();
  propagate_values(floor);
  return write(net);
}

void SensedGraphPlanner::Impl::seed_own_offers(const PrbfNetwork& net, double floor, double target_offer) {
  const std::size_t n = node_slot_.size();
  // What each node offers on its own: the target in sight, or a step onto
  // the frontier (the unknown cell keeps its network value).
  for (std::size_t a = 0; a < n; ++a) {
    if (!sees_target_[a] && (exploit_ || frontier_[a] == 0)) continue;
    const std::uint32_t slot = node_slot_[a];
    // The target in sight offers the straight step to its disk, discounted
    // by its length as an edge is: V falls off from the target, so its
    // peak is there, not wherever a flat plateau of V_T is farthest from
    // the walls the neurons around the target blend in.
    double best = kNoValue;
    if (sees_target_[a]) {
      const double to_disk = std::max(0.0, distance(slot_centre(slot), target_) - target_radius_);
      best = std::pow(gamma_, to_disk / step_) * target_offer;
    }
    for (std::uint32_t open_dirs = exploit_ ? 0u : frontier_[a]; open_dirs != 0; open_dirs &= open_dirs - 1) {
      const int k = std::countr_zero(open_dirs);
      const auto s = static_cast<std::uint32_t>(static_cast<std::int64_t>(slot) + slot_step_[k]);
      best = std::max(best, edge_factor_[k] * net.y(static_cast<std::size_t>(neuron_of(s))));
    }
    value_[a] = std::max(floor, reward_[a] + best);
    heap_->add_unordered(static_cast<std::int32_t>(a));
  }
}

void SensedGraphPlanner::Impl::propagate_values(double floor) {
  constexpr double kTolerance = 1e-12;  // relative: smaller gains are not improvements
  detail::IndexedMaxHeap& heap = *heap_;
  // Label-correcting best-first search: a node may improve after it was
  // expanded (values below zero can grow along an edge), so an improved
  // node goes back into the heap.
  while (!heap.empty()) {
    const std::int32_t b = heap.pop();
    const double v = value_[static_cast<std::size_t>(b)];
    const std::uint32_t slot = node_slot_[static_cast<std::size_t>(b)];
    for (std::uint32_t edges = edges_[static_cast<std::size_t>(b)]; edges != 0; edges &= edges - 1) {
      const int k = std::countr_zero(edges);
      const std::int32_t a = node_of_[static_cast<std::size_t>(static_cast<std::int64_t>(slot) + slot_step_[k])];
      const double offer = std::max(floor, reward_[static_cast<std::size_t>(a)] + edge_factor_[k] * v);
      if (offer > value_[static_cast<std::size_t>(a)] + kTolerance * std::abs(offer)) {
        value_[static_cast<std::size_t>(a)] = offer;
        heap.push_or_raise(a);
      }
    }
  }
}

std::size_t SensedGraphPlanner::Impl::plan_to_exploit(PrbfNetwork& net) {
  exploit_ = true;
  const std::size_t valued = plan(net);
  exploit_ = false;
  write_pessimistic_fringe(net);
  return valued;
}

void SensedGraphPlanner::Impl::write_pessimistic_fringe(PrbfNetwork& net) {
  const Lattice& l = structure_->layout().lattice();
  const std::size_t slots = state_.size();
  // Per slot: its value once set (the valued nodes and the walls first),
  // and the layer that set it (v is read only where layer_of >= 0).
  std::vector<double> v(slots, 0.0);
  std::vector<std::int32_t> layer_of(slots, -1);
  std::vector<std::uint32_t> layer;
  for (std::size_t a = 0; a < value_.size(); ++a) {
    if (value_[a] == kNoValue) continue;
    v[node_slot_[a]] = value_[a];
    layer_of[node_slot_[a]] = 0;
    layer.push_back(node_slot_[a]);
  }
  for (const std::uint32_t w : walls_) {
    v[w] = wall_value(w);
    layer_of[w] = 0;
    layer.push_back(w);
  }
  double* const y = net.ys_for_writing().data();
  std::vector<std::uint32_t> next;
  for (int k = 1; k <= shadow_layers_ && !layer.empty(); ++k) {
    next.clear();
    for (const std::uint32_t s : layer) {
      const int i = static_cast<int>(s % l.nx), j = static_cast<int>(s / l.nx);
      for (int d = 0; d < 8; ++d) {
        const std::int64_t t = neighbour_of(i, j, d);
        if (t < 0 || layer_of[static_cast<std::size_t>(t)] != -1) continue;
        layer_of[static_cast<std::size_t>(t)] = k;
        next.push_back(static_cast<std::uint32_t>(t));
      }
    }
    // Each from the layers before it only: the result does not depend on
    // the order the cells were found in.
    for (const std::uint32_t t : next) {
      const int i = static_cast<int>(t % l.nx), j = static_cast<int>(t / l.nx);
      double low = std::numeric_limits<double>::infinity();
      for (int d = 0; d < 8; ++d) {
        const std::int64_t u = neighbour_of(i, j, d);
        if (u >= 0 && layer_of[static_cast<std::size_t>(u)] >= 0 && layer_of[static_cast<std::size_t>(u)] < k)
          low = std::min(low, v[static_cast<std::size_t>(u)]);
      }
      v[t] = low;
      if (const std::int32_t p = neuron_of(t); p != kNone) y[p] = low;
    }
    layer.swap(next);
  }
}

std::size_t SensedGraphPlanner::Impl::write(PrbfNetwork& net) {
  double* const y = net.ys_for_writing().data();
  std::size_t valued = 0;
  for (std::size_t a = 0; a < value_.size(); ++a) {
    if (value_[a] == kNoValue) continue;
    const std::int32_t p = neuron_of(node_slot_[a]);
    if (p == kNone) continue;
    y[p] = value_[a];
    ++valued;
  }
  for (const std::uint32_t s : walls_)
    if (const std::int32_t p = neuron_of(s); p != kNone) y[p] = wall_value(s);
  shadow_y_.resize(shadows_.size());
  for (std::size_t a = 0; a < shadows_.size(); ++a) {
    shadow_y_[a] = shadow_value(shadows_[a]);
    if (const std::int32_t p = neuron_of(shadows_[a]); p != kNone) y[p] = shadow_y_[a];
  }
  return valued;
}

double SensedGraphPlanner::Impl::shadow_value(std::uint32_t slot) const {
  // The lowest of the walls beside it and of the shadows valued before it
  // (the layers nearer the walls).
  double low = std::numeric_limits<double>::infinity();
  const Lattice& l = structure_->layout().lattice();
  const int i = static_cast<int>(slot % l.nx), j = static_cast<int>(slot / l.nx);
  const std::int32_t own = shadow_at_[slot];
  for (int k = 0; k < 8; ++k) {
    const std::int64_t s = neighbour_of(i, j, k);
    if (s < 0) continue;
    const auto n = static_cast<std::size_t>(s);
    if (state_[n] == kWall) low = std::min(low, wall_value(static_cast<std::uint32_t>(s)));
    else if (state_[n] == kShadow && shadow_at_[n] < own) low = std::min(low, shadow_y_[static_cast<std::size_t>(shadow_at_[n])]);
  }
  return low == std::numeric_limits<double>::infinity() ? 0.0 : low;
}

double SensedGraphPlanner::Impl::wall_value(std::uint32_t slot) const {
  double low = std::numeric_limits<double>::infinity();
  const Lattice& l = structure_->layout().lattice();
  const int i = static_cast<int>(slot % l.nx), j = static_cast<int>(slot / l.nx);
  for (int k = 0; k < 8; ++k) {
    const std::int64_t s = neighbour_of(i, j, k);
    if (s < 0) continue;
    const std::int32_t a = node_of_[static_cast<std::size_t>(s)];
    if (a == kNone || static_cast<std::size_t>(a) >= value_.size()) continue;
    if (value_[static_cast<std::size_t>(a)] != kNoValue) low = std::min(low, value_[static_cast<std::size_t>(a)]);
  }
  return low == std::numeric_limits<double>::infinity() ? 0.0 : low;
}

inline void SensedGraphPlanner::Impl::restore_slot(std::size_t s, std::int32_t p, double* y) const {
  if (state_[s] == kWall) {
    y[p] = wall_value(static_cast<std::uint32_t>(s));
    return;
  }
  if (state_[s] == kShadow) {
    const auto a = static_cast<std::size_t>(shadow_at_[s]);
    if (a < shadow_y_.size()) y[p] = shadow_y_[a];
    return;
  }
  const auto a = static_cast<std::size_t>(node_of_[s]);
  if (a < value_.size() && value_[a] != kNoValue) y[p] = value_[a];
}

void SensedGraphPlanner::Impl::write_new_walls(PrbfNetwork& net) {
  if (clock_.walls_at_plan >= walls_.size() || value_.empty()) return;
  double* const y = net.ys_for_writing().data();
  for (std::size_t w = clock_.walls_at_plan; w < walls_.size(); ++w)
    if (const std::int32_t p = neuron_of(walls_[w]); p != kNone) y[p] = wall_value(walls_[w]);
}

void SensedGraphPlanner::Impl::write_near(const std::vector<Vec2>& positions, PrbfNetwork& net) {
  if (value_.empty()) return;  // no plan yet: nothing to set back
  // The online updates changed only neurons within the cutoff of the
  // epoch's positions: the windows around their (distinct) cells, visited
  // row by row as the union of the windows' spans, each slot once.
  const Lattice& l = structure_->layout().lattice();
  cells_.clear();
  for (const Vec2& p : positions)
    if (const std::int64_t s = slot_of(p); s >= 0) cells_.push_back(static_cast<std::uint32_t>(s));
  std::sort(cells_.begin(), cells_.end());  // by row, then column
  cells_.erase(std::unique(cells_.begin(), cells_.end()), cells_.end());
  if (cells_.empty()) return;
  // A neuron within the cutoff of p is within cutoff + spacing / 2 of the
  // centre of p's cell along each axis.
  const int r = static_cast<int>(std::ceil(structure_->cutoff() / l.spacing + 0.5));
  const int nx = static_cast<int>(l.nx), ny = static_cast<int>(l.ny);
  auto row = [&](std::uint32_t c) { return static_cast<int>(c / l.nx); };
  double* const y = net.ys_for_writing().data();
  std::size_t lo = 0, hi = 0;  // cells_[lo, hi): the cells within r rows of jj
  for (int jj = std::max(0, row(cells_.front()) - r); jj <= std::min(ny - 1, row(cells_.back()) + r); ++jj) {
    while (hi < cells_.size() && row(cells_[hi]) <= jj + r) ++hi;
    while (lo < hi && row(cells_[lo]) < jj - r) ++lo;
    spans_.clear();
    for (std::size_t c = lo; c < hi; ++c) {
      const int i = static_cast<int>(cells_[c] % l.nx);
      spans_.emplace_back(std::max(0, i - r), std::min(nx - 1, i + r));
    }
    std::sort(spans_.begin(), spans_.end());
    int next = 0;  // the first column of this row not yet visited
    for (const auto& [from, to] : spans_) {
      for (int ii = std::max(from, next); ii <= to; ++ii) {
        const std::size_t s = static_cast<std::size_t>(jj) * l.nx + static_cast<std::size_t>(ii);
        if (state_[s] == kUnknown) continue;
        const std::int32_t p = neuron_of(static_cast<std::uint32_t>(s));
        if (p != kNone) restore_slot(s, p, y);
      }
      next = std::max(next, to + 1);
    }
  }
}

void SensedGraphPlanner::Impl::write_moved(const std::vector<std::uint32_t>& moved, PrbfNetwork& net) {
  if (value_.empty()) return;
  // Every neuron the online updates moved is passed (the nearest rule's, or
  // a support cut at trace_threshold); outside them the network still holds
  // the planned values.
  const NeuronLayout& layout = structure_->layout();
  const std::uint32_t target = layout.target_index();
  double* const y = net.ys_for_writing().data();
  for (const std::uint32_t p : moved) {
    if (p == target) continue;
    const std::int64_t s = layout.complete() ? static_cast<std::int64_t>(p) : slot_of(layout.centre(p));
    if (s < 0 || state_[static_cast<std::size_t>(s)] == kUnknown) continue;
    restore_slot(static_cast<std::size_t>(s), static_cast<std::int32_t>(p), y);
  }
}

// The public class: an Impl, forwarded to.
SensedGraphPlanner::SensedGraphPlanner(const RangeSensor& sensor, Vec2 target,
                                       std::shared_ptr<const NetworkStructure> structure,
                                       const GraphPlannerOptions& options)
    : impl_(std::make_unique<Impl>(sensor, target, std::move(structure), options)) {}
SensedGraphPlanner::~SensedGraphPlanner() = default;
SensedGraphPlanner::SensedGraphPlanner(SensedGraphPlanner&&) noexcept = default;
SensedGraphPlanner& SensedGraphPlanner::operator=(SensedGraphPlanner&&) noexcept = default;
void SensedGraphPlanner::sense(const std::vector<Vec2>& positions) { impl_->sense(positions); }
std::size_t SensedGraphPlanner::plan(PrbfNetwork& net) { return impl_->plan(net); }
std::size_t SensedGraphPlanner::plan_to_exploit(PrbfNetwork& net) { return impl_->plan_to_exploit(net); }
std::size_t SensedGraphPlanner::sense_and_plan(const std::vector<Vec2>& positions, long learning_steps,
                                               PrbfNetwork& net, const std::vector<std::uint32_t>* moved) {
  return impl_->sense_and_plan(positions, learning_steps, net, moved);
}
SensedGraphPlanner::Clock SensedGraphPlanner::clock() const { return impl_->clock(); }
const std::vector<double>& SensedGraphPlanner::last_plan() const { return impl_->last_plan(); }
const std::vector<Vec2>& SensedGraphPlanner::memory() const { return impl_->memory(); }
void SensedGraphPlanner::restore(const std::vector<Vec2>& memory, const Clock& clock, std::vector<double> plan) {
  impl_->restore(memory, clock, std::move(plan));
}
SensedGraphPlanner::Cell SensedGraphPlanner::cell(std::size_t s) const { return impl_->cell(s); }
SensedGraphPlanner::Cell SensedGraphPlanner::cell_at(Vec2 p) const { return impl_->cell_at(p); }
std::size_t SensedGraphPlanner::behind_walls() const { return impl_->behind_walls(); }
std::size_t SensedGraphPlanner::nodes() const { return impl_->nodes(); }
std::size_t SensedGraphPlanner::sensed() const { return impl_->sensed(); }
std::size_t SensedGraphPlanner::walls() const { return impl_->walls(); }
std::size_t SensedGraphPlanner::changes() const { return impl_->changes(); }
std::size_t SensedGraphPlanner::rays() const { return impl_->rays(); }

}  // namespace rbfnav
