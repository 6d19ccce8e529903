#include "rbfnav/sensed_graph_planner.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "indexed_max_heap.hpp"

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
      replan_steps_per_node_(options.learner.replan_steps_per_node),
      full_writes_(options.learner.planning_sweeps > 0) {
  const double h = structure_->layout().lattice().spacing;
  // An edge joins two nodes' positions, each within h / sqrt(2) of its cell's
  // centre, the centres at most sqrt(5) h apart.
  line_reach_ = std::max((std::sqrt(5.0) + std::sqrt(2.0)) * h, target_reach_) * (1.0 + 1e-9);
  const auto nx = static_cast<std::int64_t>(structure_->layout().lattice().nx);
  for (int k = 0; k < 16; ++k) {
    edge_factor_[k] = std::pow(gamma_, h * std::hypot(kDi[k], kDj[k]) / step_);
    slot_step_[k] = kDj[k] * nx + kDi[k];
  }
  const std::size_t slots = structure_->layout().lattice_size();
  g_ = Graph(slots);
  heap_ = std::make_unique<detail::IndexedMaxHeap>();
}

SensedGraphPlanner::~SensedGraphPlanner() = default;

std::int64_t SensedGraphPlanner::slot_of(Vec2 p) const {
  const Lattice& l = structure_->layout().lattice();
  const double u = std::round((p.x - l.origin.x) / l.spacing), v = std::round((p.y - l.origin.y) / l.spacing);
  if (!(u >= 0 && v >= 0 && u < l.nx && v < l.ny)) return -1;
  return static_cast<std::int64_t>(v) * l.nx + static_cast<std::int64_t>(u);
}

inline std::int32_t SensedGraphPlanner::node_across(std::uint32_t slot, int k) const {
  return g_.node_of[static_cast<std::size_t>(static_cast<std::int64_t>(slot) + slot_step_[k])];
}

inline std::int64_t SensedGraphPlanner::neighbour_of(int i, int j, int k) const {
  const Lattice& l = structure_->layout().lattice();
  i += kDi[k];
  j += kDj[k];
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
  // Within its clearance every straight line from p is free: no segment
  // test there (kFreeSlack keeps rounding out of that). The exact
  // clearance only where it can matter: a lower bound past every line this
  // tests (line_reach_) and the reward radius gives the same reward and the
  // same answers.
  const double bound = world.clearance_lower_bound(p);
  const double clearance = bound - kFreeSlack > line_reach_ && bound >= reward_radius_ ? bound : world.clearance(p);
  const double free_radius = clearance - kFreeSlack;
  auto line_free = [&](Vec2 q) { return distance(p, q) < free_radius || world.segment_free(p, q); };
  g_.node_reward.push_back(clearance < reward_radius_ ? static_cast<float>(reward_obstacle_) : 0.0f);
  g_.node_sees_target.push_back(distance(p, map_.target) <= target_reach_ && line_free(map_.target));
  g_.node_edges.push_back(0);
  g_.node_frontier.push_back(0);
  const Lattice& l = structure_->layout().lattice();
  const int i = static_cast<int>(slot % l.nx), j = static_cast<int>(slot / l.nx);
  for (int k = 0; k < 8; ++k) {
    const std::int64_t s = neighbour_of(i, j, k);
    if (s >= 0 && g_.state[static_cast<std::size_t>(s)] == kUnknown && neuron_of(static_cast<std::uint32_t>(s)) != kNone)
      g_.node_frontier.back() |= static_cast<std::uint8_t>(1u << k);
  }
  if (g_.node_frontier.back() != 0 || g_.node_sees_target.back())
    g_.seed_nodes.push_back(static_cast<std::uint32_t>(id));  // it may offer something on its own
  mark_known(i, j);
  // Past line_reach_ of clearance every edge is free: no need to read the
  // other node's position (a cache miss at 10^7 slots).
  const bool all_free = free_radius > line_reach_;
  for (int k = 0; k < 16; ++k) {
    const std::int64_t s = neighbour_of(i, j, k);
    if (s < 0) continue;
    const std::int32_t other = g_.node_of[static_cast<std::size_t>(s)];
    if (other == kNone || !(all_free || line_free(g_.node_pos[static_cast<std::size_t>(other)]))) continue;
    g_.node_edges[static_cast<std::size_t>(id)] |= static_cast<std::uint16_t>(1u << k);
    g_.node_edges[static_cast<std::size_t>(other)] |= static_cast<std::uint16_t>(1u << kOpposite[k]);
  }
}

void SensedGraphPlanner::mark_known(int i, int j) {
  for (int k = 0; k < 8; ++k) {  // the node in direction k sees this slot in direction opposite k
    const std::int64_t s = neighbour_of(i, j, k);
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
  // Inside x's clearance a centre is free and in sight: no tests there
  // (the clearance is found at the first unknown centre in reach).
  double free_radius = 0.0;
  bool have_clearance = false;
  const int nx = static_cast<int>(l.nx);
  for (int jj = std::max(0, j - r); jj <= std::min(static_cast<int>(l.ny) - 1, j + r); ++jj) {
    // The row's unknown slots (most of a window is known once the robot
    // has been near: memchr skips those).
    const std::uint8_t* row = g_.state.data() + static_cast<std::size_t>(jj) * l.nx;
    const int last = std::min(nx - 1, i + r);
    for (int ii = std::max(0, i - r); ii <= last; ++ii) {
      const void* u = std::memchr(row + ii, kUnknown, static_cast<std::size_t>(last + 1 - ii));
      if (u == nullptr) break;
      ii = static_cast<int>(static_cast<const std::uint8_t*>(u) - row);
      const std::size_t s = static_cast<std::size_t>(jj) * l.nx + static_cast<std::size_t>(ii);
      const Vec2 c{l.origin.x + ii * l.spacing, l.origin.y + jj * l.spacing};
      const double d = distance(c, x);
      if (d > sensing_radius_) continue;
      if (!have_clearance) {
        free_radius = world.clearance(x) - kFreeSlack;
        have_clearance = true;
      }
      if (d < free_radius) {
        add_node(static_cast<std::uint32_t>(s), c);
      } else if (world.blocked(c)) {
        g_.state[s] = kWall;
        g_.walls.push_back(static_cast<std::uint32_t>(s));
        g_.unwritten.push_back(static_cast<std::uint32_t>(s));
        mark_known(ii, jj);
      } else if (world.segment_free(x, c)) {
        add_node(static_cast<std::uint32_t>(s), c);
      }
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
  restore(memory, clock, Plan{});
}

void SensedGraphPlanner::restore(const std::vector<Vec2>& memory, const Clock& clock, Plan plan) {
  const std::vector<Vec2> from = memory;  // may be memory() itself
  Graph g(g_.state.size());
  std::swap(g, g_);
  sense(from);
  const std::size_t n = plan.value.size();
  bool fits = plan.root.size() == n && plan.seed.size() == n && n <= nodes() && plan.walls <= walls();
  // Values and seeds finite or -inf (none); a node valued iff it has a
  // root; a root offers something on its own; a seed only where the node
  // can offer one (a frontier or the target in sight, as seed_nodes holds).
  auto finite_or_none = [](double v) { return std::isfinite(v) || v == kNoValue; };
  for (std::size_t a = 0; fits && a < n; ++a) {
    const std::int32_t r = plan.root[a];
    fits = finite_or_none(plan.value[a]) && finite_or_none(plan.seed[a]) && r >= kNone &&
           r < static_cast<std::int32_t>(n) && (r == kNone) == (plan.value[a] == kNoValue) &&
           (r == kNone || plan.seed[static_cast<std::size_t>(r)] != kNoValue) &&
           (plan.seed[a] == kNoValue ||
            std::binary_search(g_.seed_nodes.begin(), g_.seed_nodes.end(), static_cast<std::uint32_t>(a)));
  }
  if (!fits) {
    const std::string message = "a graph plan of " + std::to_string(n) + " nodes and " + std::to_string(plan.walls) +
                                " walls does not fit the " + std::to_string(nodes()) + " nodes and " +
                                std::to_string(walls()) +
                                " walls sensed from the memory (or holds a value, root or seed that cannot be)";
    std::swap(g, g_);  // unchanged
    throw std::invalid_argument(message);
  }
  g_.value = std::move(plan.value);
  g_.root = std::move(plan.root);
  g_.seed = std::move(plan.seed);
  g_.walls_at_plan = plan.walls;
  g_.unwritten.assign(g_.walls.begin() + static_cast<std::ptrdiff_t>(plan.walls), g_.walls.end());
  g_.valued = 0;
  for (std::size_t a = 0; a < n; ++a)
    g_.valued += g_.value[a] != kNoValue && neuron_of(g_.node_slot[a]) != kNone;
  // (seed_nodes, from sense(): every node that had a frontier or the target
  // in sight, a superset of the run's list, which drops what offers nothing.)
  clock_ = clock;
}

std::size_t SensedGraphPlanner::sense_and_plan(const std::vector<Vec2>& positions, long learning_steps,
                                               PrbfNetwork& net, const std::vector<std::uint32_t>* moved) {
  sense(positions);
  clock_.steps_since_plan += learning_steps;
  const bool news = sensed() > clock_.sensed_at_plan;
  const bool paid = static_cast<double>(clock_.steps_since_plan) >=
                    replan_steps_per_node_ * static_cast<double>(nodes());
  // Undo the epoch's online updates of the planned values (a plan writes
  // only what it changes).
  if (moved && !full_writes_)
    write_moved(positions, *moved, net);
  else
    write_near(positions, net);
  if (!news || !paid) return 0;
  clock_ = Clock{0, sensed()};
  return plan(net);
}

std::size_t SensedGraphPlanner::plan(PrbfNetwork& net) {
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
  constexpr double kTolerance = 1e-12;  // relative: smaller gains are not improvements
  // What a node offers on its own: the target in sight, or a step onto the
  // frontier (the unseen cell keeps its network value).
  auto seed_of = [&](std::size_t a) {
    double best = g_.node_sees_target[a] ? target_offer : kNoValue;
    const std::uint32_t slot = g_.node_slot[a];
    for (std::uint32_t open_dirs = g_.node_frontier[a]; open_dirs != 0; open_dirs &= open_dirs - 1) {
      const int k = std::countr_zero(open_dirs);
      const auto s = static_cast<std::uint32_t>(static_cast<std::int64_t>(slot) + slot_step_[k]);
      best = std::max(best, edge_factor_[k] * net.y(static_cast<std::size_t>(neuron_of(s))));
    }
    return best == kNoValue ? kNoValue : std::max(floor, g_.node_reward[a] + best);
  };
  // Re-planning starts from the last plan (value, root: the seed node its
  // best path starts from; seed: what each node offered on its own then).
  // Nodes whose root now offers less lose their values; the others keep
  // them (their paths are still there: edges and rewards never change, only
  // new ones come), and the search below raises what the new nodes, the
  // seeds that grew and the nodes that lost their values can improve. Only
  // nodes that can offer anything on their own are read (seed_nodes), and
  // only what changed is written.
  const std::size_t before = g_.value.size();
  g_.value.resize(n, kNoValue);
  g_.root.resize(n, kNone);
  g_.seed.resize(n, kNoValue);
  dead_.resize(n, 0);
  changed_flag_.resize(n, 0);
  dead_list_.clear();
  todo_.clear();
  std::size_t kept = 0;
  for (const std::uint32_t a : g_.seed_nodes) {
    const double seed = seed_of(a);
    if (seed != g_.seed[a]) {
      if (seed < g_.seed[a]) {
        dead_[a] = 1;
        dead_list_.push_back(a);
      } else if (a < before) {
        todo_.push_back(a);  // a seed that grew
      }
      g_.seed[a] = seed;
    }
    // A node that offers nothing now never will again (frontier cells only
    // become known; sight of the target is fixed).
    if (seed != kNoValue || g_.node_frontier[a] != 0 || g_.node_sees_target[a]) g_.seed_nodes[kept++] = a;
  }
  g_.seed_nodes.resize(kept);
  lost_.clear();
  if (!dead_list_.empty()) {
    for (std::size_t a = 0; a < before; ++a)
      if (g_.root[a] != kNone && dead_[static_cast<std::size_t>(g_.root[a])]) {
        mark_changed(a);
        g_.value[a] = kNoValue;
        g_.root[a] = kNone;
        lost_.push_back(static_cast<std::uint32_t>(a));
      }
    for (const std::uint32_t a : dead_list_) dead_[a] = 0;
  }
  for (std::size_t a = before; a < n; ++a) lost_.push_back(static_cast<std::uint32_t>(a));  // new: no value yet
  detail::IndexedMaxHeap& heap = *heap_;
  heap.reset(g_.value);
  // Nodes without a value (lost, or new; by id): the best of their own
  // seed and their neighbours' offers.
  for (const std::uint32_t a : lost_) {
    double best = g_.seed[a];
    std::int32_t root = best == kNoValue ? kNone : static_cast<std::int32_t>(a);
    const std::uint32_t slot = g_.node_slot[a];
    for (std::uint32_t edges = g_.node_edges[a]; edges != 0; edges &= edges - 1) {
      const int k = std::countr_zero(edges);
      const auto b = static_cast<std::size_t>(node_across(slot, k));
      if (g_.value[b] == kNoValue) continue;
      const double offer = std::max(floor, g_.node_reward[a] + edge_factor_[k] * g_.value[b]);
      if (best == kNoValue || offer > best + kTolerance * std::abs(offer)) {
        best = offer;
        root = g_.root[b];
      }
    }
    if (best == kNoValue) continue;
    mark_changed(a);
    g_.value[a] = best;
    g_.root[a] = root;
    heap.add_unordered(static_cast<std::int32_t>(a));
  }
  for (const std::uint32_t a : todo_) {  // grown seeds
    if (g_.seed[a] > g_.value[a] + kTolerance * std::abs(g_.seed[a])) {
      mark_changed(a);
      g_.value[a] = g_.seed[a];
      g_.root[a] = static_cast<std::int32_t>(a);
      heap.add_unordered(static_cast<std::int32_t>(a));  // (or takes its new value)
    }
  }
  heap.heapify();
  // Label-correcting best-first search: a node may improve after it was
  // expanded (values below zero can grow along an edge), so an improved
  // node goes back into the heap.
  while (!heap.empty()) {
    const std::int32_t b = heap.pop();
    const double v = g_.value[static_cast<std::size_t>(b)];
    const std::int32_t root = g_.root[static_cast<std::size_t>(b)];
    const std::uint32_t slot = g_.node_slot[static_cast<std::size_t>(b)];
    for (std::uint32_t edges = g_.node_edges[static_cast<std::size_t>(b)]; edges != 0; edges &= edges - 1) {
      const int k = std::countr_zero(edges);
      const std::int32_t a = node_across(slot, k);
      const double offer = std::max(floor, g_.node_reward[static_cast<std::size_t>(a)] + edge_factor_[k] * v);
      if (offer > g_.value[static_cast<std::size_t>(a)] + kTolerance * std::abs(offer)) {
        mark_changed(static_cast<std::size_t>(a));
        g_.value[static_cast<std::size_t>(a)] = offer;
        g_.root[static_cast<std::size_t>(a)] = root;
        heap.push_or_raise(a);
      }
    }
  }
  return write(net);
}

void SensedGraphPlanner::epoch_cells(const std::vector<Vec2>& positions) {
  cells_.clear();
  for (const Vec2& p : positions)
    if (const std::int64_t s = slot_of(p); s >= 0) cells_.push_back(static_cast<std::uint32_t>(s));
  std::sort(cells_.begin(), cells_.end());  // by row, then column
  cells_.erase(std::unique(cells_.begin(), cells_.end()), cells_.end());
}

int SensedGraphPlanner::window_radius() const {
  // A neuron within the cutoff of p is within cutoff + spacing / 2 of the
  // centre of p's cell along each axis.
  return static_cast<int>(std::ceil(structure_->cutoff() / structure_->layout().lattice().spacing + 0.5));
}

inline void SensedGraphPlanner::restore_slot(std::size_t s, std::int32_t p, double* y) const {
  if (g_.state[s] == kWall) {
    y[p] = wall_value(static_cast<std::uint32_t>(s));
    return;
  }
  const auto a = static_cast<std::size_t>(g_.node_of[s]);
  if (a < g_.value.size() && g_.value[a] != kNoValue) y[p] = g_.value[a];
}

void SensedGraphPlanner::write_near(const std::vector<Vec2>& positions, PrbfNetwork& net) {
  // The online updates changed only neurons within the cutoff of the
  // epoch's positions: the windows around their (distinct) cells, visited
  // row by row as the union of the windows' spans, each slot once.
  const Lattice& l = structure_->layout().lattice();
  epoch_cells(positions);
  if (cells_.empty()) return;
  const int r = window_radius();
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
        if (g_.state[s] == kUnknown) continue;
        const std::int32_t p = neuron_of(static_cast<std::uint32_t>(s));
        if (p != kNone) restore_slot(s, p, y);
      }
      next = std::max(next, to + 1);
    }
  }
  // (g_.unwritten is left as it is: write_moved() writing one of these
  // walls again later writes the same value, the plan being the same.)
}

bool SensedGraphPlanner::near_epoch_cells(std::uint32_t slot, int r) const {
  const std::uint32_t nx = structure_->layout().lattice().nx;
  const int i = static_cast<int>(slot % nx), j = static_cast<int>(slot / nx);
  // cells_ is sorted by slot: the cells of rows j - r .. j + r are one range.
  const auto from = static_cast<std::uint32_t>(std::max(0, j - r)) * nx;
  const auto to = static_cast<std::uint32_t>(j + r + 1) * nx;  // past the last row (may pass the lattice)
  for (auto c = std::lower_bound(cells_.begin(), cells_.end(), from); c != cells_.end() && *c < to; ++c)
    if (std::abs(static_cast<int>(*c % nx) - i) <= r) return true;
  return false;
}

void SensedGraphPlanner::write_moved(const std::vector<Vec2>& positions, const std::vector<std::uint32_t>& moved,
                                     PrbfNetwork& net) {
  // What write_near() writes: the known slots of the windows around the
  // positions. Outside the moved neurons, the network still holds those
  // values (a plan wrote them, or an earlier epoch set them back), except
  // walls sensed since the last plan that no window has reached yet. Every
  // neuron moved is in a window where the caller passes them: the nearest
  // rule's, or a support cut at trace_threshold, which puts each within the
  // cutoff of an update's position (truncation.hpp: beyond it phi < 1e-6).
  const NeuronLayout& layout = structure_->layout();
  const std::uint32_t target = layout.target_index();
  double* const y = net.ys_for_writing().data();
  for (const std::uint32_t p : moved) {
    if (p == target) continue;
    const std::int64_t s = layout.complete() ? static_cast<std::int64_t>(p) : slot_of(layout.centre(p));
    if (s < 0 || g_.state[static_cast<std::size_t>(s)] == kUnknown) continue;
    restore_slot(static_cast<std::size_t>(s), static_cast<std::int32_t>(p), y);
  }
  if (g_.unwritten.empty()) return;
  epoch_cells(positions);
  const int r = window_radius();
  std::size_t kept = 0;
  for (const std::uint32_t s : g_.unwritten) {
    if (!near_epoch_cells(s, r)) {
      g_.unwritten[kept++] = s;
    } else if (g_.state[s] == kWall) {  // (else since stood in: a node without a value yet)
      if (const std::int32_t p = neuron_of(s); p != kNone) y[p] = wall_value(s);
    }
  }
  g_.unwritten.resize(kept);
}

void SensedGraphPlanner::mark_changed(std::size_t a) {
  if (changed_flag_[a]) return;
  changed_flag_[a] = 1;
  changed_.push_back(static_cast<std::uint32_t>(a));
  if (g_.value[a] != kNoValue && neuron_of(g_.node_slot[a]) != kNone) --g_.valued;
}

std::size_t SensedGraphPlanner::write(PrbfNetwork& net) {
  // The network holds the last plan's values (and the walls' beside them):
  // what changed, the walls beside it and the walls sensed since. Unless
  // Dyna sweeps also move values anywhere in the run's memory: then all.
  const Lattice& l = structure_->layout().lattice();
  if (full_writes_) {
    for (std::size_t a = 0; a < g_.value.size(); ++a) mark_changed(a);
    g_.walls_at_plan = 0;
  }
  double* const y = net.ys_for_writing().data();
  auto write_wall = [&](std::uint32_t s) {
    if (g_.state[s] != kWall) return;  // since stood in
    const std::int32_t p = neuron_of(s);
    if (p != kNone) y[p] = wall_value(s);
  };
  for (const std::uint32_t a : changed_) {
    changed_flag_[a] = 0;
    const std::uint32_t slot = g_.node_slot[a];
    const std::int32_t p = neuron_of(slot);
    if (g_.value[a] != kNoValue && p != kNone) {
      y[p] = g_.value[a];
      ++g_.valued;
    }
    const int i = static_cast<int>(slot % l.nx), j = static_cast<int>(slot / l.nx);
    for (int k = 0; k < 8; ++k)
      if (const std::int64_t s = neighbour_of(i, j, k); s >= 0) write_wall(static_cast<std::uint32_t>(s));
  }
  changed_.clear();
  for (std::size_t w = g_.walls_at_plan; w < g_.walls.size(); ++w) write_wall(g_.walls[w]);
  g_.walls_at_plan = g_.walls.size();
  g_.unwritten.clear();
  return g_.valued;
}

double SensedGraphPlanner::wall_value(std::uint32_t slot) const {
  double low = std::numeric_limits<double>::infinity();
  const Lattice& l = structure_->layout().lattice();
  const int i = static_cast<int>(slot % l.nx), j = static_cast<int>(slot / l.nx);
  for (int k = 0; k < 8; ++k) {
    const std::int64_t s = neighbour_of(i, j, k);
    if (s < 0) continue;
    const std::int32_t a = g_.node_of[static_cast<std::size_t>(s)];
    if (a == kNone || static_cast<std::size_t>(a) >= g_.value.size()) continue;
    if (g_.value[static_cast<std::size_t>(a)] != kNoValue)
      low = std::min(low, g_.value[static_cast<std::size_t>(a)]);
  }
  return low == std::numeric_limits<double>::infinity() ? 0.0 : low;
}

}  // namespace rbfnav
